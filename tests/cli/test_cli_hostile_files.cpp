// Files that are not files: a FIFO would block a reader forever and
// /dev/zero never ends. Every reader refuses them by name, at once, with
// exit status 2 and nothing written (issue 13).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/files.h"
#include "core/npz.h"
#include "motion/bvh.h"
#include "motion/pose_fit.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {
// strider under `timeout`, so a reader that blocks fails the test instead of hanging it.
int run_with_timeout(const std::string& args, std::string* output) {
  return test::run_shell("timeout 20 " + test::strider_binary() + " " + args, output);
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
    std::filesystem::remove_all(dir / "out");
  }
}

// Numbers no motion has, and flags that are not what they look like: each a
// located error with exit status 2, never a crash, and nothing written.
TEST(CliHostileFiles, AbsurdValuesAreLocatedErrors) {
  test::ScratchDir dir;
  JointMotion walk = test::walking_motion(30, 1.2, 0.0);
  std::vector<double> joints;
  for (const Vec3& p : walk.positions) joints.insert(joints.end(), {p.x, p.y, p.z});
  auto motion_npz = [&](const std::string& name, const NpyArray& fps, double scale) {
    NpzArchive z;
    std::vector<double> j = joints;
    for (double& v : j) v *= scale;
    z["joints"] = npy_float64(j, {30, 21, 3});
    z["fps"] = fps;
    write_npz(dir / name, z);
    return (dir / name).string();
  };
  const std::string nan_fps = motion_npz("nan_fps.npz", npy_float64({std::nan("")}, {1}), 1);
  const std::string no_fps = motion_npz("no_fps.npz", npy_float64({}, {0}), 1);
  const std::string far = motion_npz("far.npz", npy_scalar(60), 1e30);
  NpzArchive amass;
  std::vector<double> trans(40 * 3, 0.0);
  trans[15] = std::nan("");
  amass["trans"] = npy_float64(trans, {40, 3});
  amass["poses"] = npy_float64(std::vector<double>(40 * 156, 0.0), {40, 156});
  amass["mocap_framerate"] = npy_scalar(120);
  amass["betas"] = npy_float64(std::vector<double>(16, 0.0), {16});
  write_npz(dir / "amass_nan.npz", amass);
  write_bvh(dir / "far.bvh", joints_to_clip(walk));
  std::string bvh = read_file(dir / "far.bvh");
  const size_t motion = bvh.find("Frame Time:");
  const size_t first = bvh.find('\n', motion) + 1;
  bvh.replace(first, bvh.find(' ', first) - first, "1e300");
  write_file_atomic(dir / "far.bvh", bvh);

  // Tiny scripts asking for days of control.
  dir.write("long.csv", "time,x,y,turn\n0,0,1,0\n100000,0,1,0\n");
  const std::string long_trace = dir.write("long.toml", "[[trace]]\nfile = \"long.csv\"\n").string();
  std::string hours;
  for (int i = 0; i < 100; ++i) hours += "[[segment]]\nduration = 3000\nforward = 1\n";
  const std::string many = dir.write("hours.toml", hours).string();
  // A NUL byte and an escape sequence inside a number: quoted in the message, escaped, not cut off.
  dir.write("nul.csv", std::string("time,x,y,turn\n0,0,1\0x\x1b[2J,0\n1,0,1,0\n", 36));
  const std::string nul_trace = dir.write("nul.toml", "[[trace]]\nfile = \"nul.csv\"\n").string();

  // A flat BVH of 5,000 joints: refused at the limit, at once (a million used to take hours).
  std::string flat = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int i = 0; i < 5000; ++i) flat += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\n";
  flat += "}\nMOTION\nFrames: 1\nFrame Time: 0.0166667\n0 0 0 0 0 0\n";
  const std::string many_joints = dir.write("many.bvh", flat).string();

  // An object array whose pickle would call os.system: refused at the global, nothing runs.
  NpyArray evil;
  evil.dtype = "|O";
  const std::string call = "cposix\nsystem\n(S'touch " + (dir / "ran").string() + "'\ntR.";
  evil.bytes.assign(call.begin(), call.end());
  write_file_atomic(dir / "evil.npy", encode_npy(evil));

  struct Case {
    std::string args, expect;
  };
  const std::string out = (dir / "out").string(), clip = (dir / "far.bvh").string();
  const std::vector<Case> cases = {
      {"features " + nan_fps + " -o " + out + "/f.npz", "nan_fps.npz: fps: expected one frame rate in [1, 1000] fps"},
      {"features " + no_fps + " -o " + out + "/f.npz", "no_fps.npz: fps: expected one frame rate"},
      {"view " + far + " -o " + out, "far.npz: joints: hips at frame 0 lies more than 10 km from the origin"},
      {"view " + (dir / "amass_nan.npz").string() + " -o " + out, "amass_nan.npz: trans: holds a value that is not finite"},
      {"view " + clip + " -o " + out, "far.bvh: hips at frame 0 lies more than 10 km from the origin"},
      {"view " + nan_fps + " --frames 3x:5 -o " + out, "--frames: expected A:B"},
      {"view " + nan_fps + " --strip -5 -o " + out, "--strip"},
      {"features " + clip + " --units nan -o " + out + "/f.npz", "--units: expected a finite number > 0, found 'nan'"},
      {"features " + clip + " --units 0 -o " + out + "/f.npz", "--units: expected a finite number > 0"},
      {"control " + long_trace + " -o " + out + "/c.csv",
       "long.toml:1: trace[0]: the control reaches 100000 s here, beyond the limit of 3600 s (--max-seconds raises it)"},
      {"synth " + many + " -o " + out + "/s.npz", "hours.toml:4: segment[1]: the control reaches 6000 s here"},
      {"control " + nul_trace + " -o " + out + "/c.csv", "nul.csv:2: stick_y: expected a number, found '1\\x00x\\x1b[2J'"},
      {"features " + many_joints + " -o " + out + "/f.npz", "many.bvh:32768: JOINT: more than 4096 joints"},
      {"synth " + long_trace + " --hop 0 -o " + out + "/s.npz", "--hop: expected a finite number > 0, found '0'"},
      {"features " + (dir / "evil.npy").string() + " -o " + out + "/f.npz",
       "evil.npy: pickle byte 0: refers to 'posix system': only numpy's array reconstructors are read, nothing that could run code"},
      {"--max-seconds 0 control " + long_trace + " -o " + out + "/c.csv", "--max-seconds: expected a finite number > 0"},
  };
  for (const Case& c : cases) {
    std::string output;
    EXPECT_EQ(run_with_timeout(c.args, &output), 2) << c.args << "\n" << output;
    EXPECT_NE(output.find(c.expect), std::string::npos) << c.args << "\n" << output;
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), output.find("Run with --help") == std::string::npos ? 1 : 2)
        << "one line: " << output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.args << " wrote something";
    std::filesystem::remove_all(dir / "out");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "ran")) << "a pickle ran code";
}
