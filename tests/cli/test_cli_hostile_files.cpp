// Files that are not files: a FIFO would block a reader forever and
// /dev/zero never ends. Every reader refuses them by name, at once, with
// exit status 2 and nothing written (issue 13).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "test_support.h"

using namespace strider;

namespace {
// strider under `timeout`, so a reader that blocks fails the test instead of hanging it.
int run_with_timeout(const std::string& args, std::string* output) {
  std::string cmd = "timeout 20 " + std::string(STRIDER_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  size_t n;
  output->clear();
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) output->append(buf, n);
  int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(CliHostileFiles, FifosDevicesAndFoldersAreRefusedByName) {
  test::ScratchDir dir;
  const std::filesystem::path fifo = dir / "pipe.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::string args, named;
  };
  const std::string f = fifo.string(), out = (dir / "out").string();
  const std::vector<Case> cases = {
      {"render " + f + " -o " + out, "pipe.toml: is a FIFO (named pipe), expected a regular file"},
      {"control " + f + " -o " + out + "/c.csv", "pipe.toml: is a FIFO"},
      {"synth " + f + " -o " + out + "/s.npz", "pipe.toml: is a FIFO"},
      {"features " + f + " -o " + out + "/f.npz", "pipe.toml"},
      {"view /dev/zero -o " + out, "/dev/zero"},
      {"features " + dir.path().string() + "/pipe.bvh -o " + out + "/f.npz", "pipe.bvh"},
      {"model info /dev/null", "/dev/null: is a character device"},
      {"body info " + dir.path().string(), "is a folder"},
  };
  // A FIFO named .bvh and one named .npz: the motion readers' two paths.
  ASSERT_EQ(mkfifo((dir / "pipe.bvh").c_str(), 0600), 0);
  for (const Case& c : cases) {
    std::string output;
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(run_with_timeout(c.args, &output), 2) << c.args << "\n" << output;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 15) << c.args << ": it waited on the pipe";
    EXPECT_NE(output.find(c.named), std::string::npos) << c.args << "\n" << output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.args << " wrote something";
  }
}
