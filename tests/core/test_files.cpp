// core/files.h: what a killed run leaves is recognised by its writer's PID; where the cache lives.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "core/files.h"
#include "test_support.h"

using namespace strider;

namespace {
// The PID of a process that has exited (and been reaped): a writer that died.
pid_t dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}
}  // namespace

TEST(Files, StaleTemporariesOfDeadWritersGoAndLiveOnesStay) {
  test::ScratchDir dir;
  const std::string dead = std::to_string(dead_pid()), live = std::to_string(getpid());
  std::filesystem::create_directories(dir / "frames");
  dir.write(".strip.tmp-" + dead + "-0.png", "half");
  dir.write(".shot.tmp-" + dead + "-3.mp4.log", "ffmpeg's log");  // a writer's own suffix
  dir.write("frames/.frame_00007.tmp-" + dead + "-1.png", "half");
  dir.write(".strip.tmp-" + live + "-0.png", "being written");
  dir.write("strip.png", "finished");
  dir.write(".hidden.png", "not a temporary");
  EXPECT_EQ(remove_stale_temporaries(dir.path()), 3);
  EXPECT_FALSE(std::filesystem::exists(dir / (".strip.tmp-" + dead + "-0.png")));
  EXPECT_FALSE(std::filesystem::exists(dir / (".shot.tmp-" + dead + "-3.mp4.log")));
  EXPECT_FALSE(std::filesystem::exists(dir / ("frames/.frame_00007.tmp-" + dead + "-1.png")));
  EXPECT_TRUE(std::filesystem::exists(dir / (".strip.tmp-" + live + "-0.png")));
  EXPECT_TRUE(std::filesystem::exists(dir / "strip.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / ".hidden.png"));
  EXPECT_EQ(remove_stale_temporaries(dir / "no such folder"), 0);
}

TEST(Files, TemporariesKeepTheirExtensionAndNameTheirWriter) {
  const std::filesystem::path t = temp_path_for("out/strip.png");
  EXPECT_EQ(t.extension(), ".png");  // image writers choose the format by it
  EXPECT_EQ(t.parent_path(), "out");
  EXPECT_EQ(t.filename().string().rfind(".strip.tmp-" + std::to_string(getpid()) + "-", 0), 0u) << t;
}

TEST(Files, AnEmptyPathIsTheWorkingFolder) {
  // The parent_path() of a bare file name: inside the working folder, not outside everything.
  EXPECT_TRUE(path_inside("", std::filesystem::current_path()));
  EXPECT_TRUE(path_inside("shot.toml", std::filesystem::current_path()));
  EXPECT_FALSE(path_inside("/etc", std::filesystem::current_path()));
}

// The cache folder follows the XDG base directory rule, and STRIDER_CACHE
// overrides it or turns it off.
TEST(Files, CacheDirectoryFollowsStriderCacheThenXdgThenHome) {
  using Env = test::ScopedEnv;
  {
    Env own("STRIDER_CACHE", "/scratch/c"), xdg("XDG_CACHE_HOME", "/x"), home("HOME", "/h");
    EXPECT_EQ(cache_directory(), fs::path("/scratch/c"));
  }
  for (const char* off : {"", "off"}) {
    Env own("STRIDER_CACHE", off), home("HOME", "/h");
    EXPECT_TRUE(cache_directory().empty()) << "STRIDER_CACHE='" << off << "'";
  }
  Env own("STRIDER_CACHE", nullptr), home("HOME", "/h");
  {
    Env xdg("XDG_CACHE_HOME", "/x");
    EXPECT_EQ(cache_directory(), fs::path("/x/strider"));
  }
  {
    Env xdg("XDG_CACHE_HOME", "relative/dir");
    EXPECT_EQ(cache_directory(), fs::path("/h/.cache/strider")) << "a relative XDG_CACHE_HOME is ignored";
  }
  Env xdg("XDG_CACHE_HOME", nullptr), no_home("HOME", nullptr);
  EXPECT_TRUE(cache_directory().empty());
}
