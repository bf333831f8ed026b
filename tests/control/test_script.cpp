// Control scripts: every form, their mixing in file order, and the errors.
#include <gtest/gtest.h>

#include <cmath>

#include "control/script.h"
#include "core/error.h"
#include "motion/features.h"
#include "motion/replay_control.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {
ControlSignal parse(const std::string& toml, const ReplayLoader& replay = nullptr) {
  return parse_control_script(toml, "script.toml", ".", replay);
}
std::string parse_error_of(const std::string& toml) {
  try {
    parse(toml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ControlScript, SegmentsLastTheirDurationAndEaseSmoothly) {
  ControlSignal s = parse("[[segment]]\nduration = 2\nforward = 1.5\nease = 0.5\n[[segment]]\nduration = 1\nturn = 90\n");
  ASSERT_EQ(s.size(), 180);
  EXPECT_DOUBLE_EQ(s.frames[0].forward, 0) << "starts from rest";
  EXPECT_DOUBLE_EQ(s.frames[60].forward, 1.5) << "reached after the ease";
  for (int i = 1; i < 30; ++i) EXPECT_GE(s.frames[size_t(i)].forward, s.frames[size_t(i - 1)].forward) << "no overshoot";
  EXPECT_GT(s.frames[3].forward - s.frames[2].forward, 2 * (s.frames[1].forward - s.frames[0].forward))
      << "starts with zero slope and accelerates: smooth, not linear";
  EXPECT_DOUBLE_EQ(s.frames[179].turn, 90);
  EXPECT_DOUBLE_EQ(s.frames[179].forward, 0);
  EXPECT_DOUBLE_EQ(s.frames[120].forward, 1.5) << "the next segment eases from where the last one ended";
}

TEST(ControlScript, KeyframesHitTheirValuesAndInterpolateBetween) {
  ControlSignal s = parse(
      "[[keyframes]]\npoints = [{time = 0, forward = 1.0}, {time = 1, forward = 2.0, turn = 30}, "
      "{time = 2, forward = 0.5}]\n");
  ASSERT_EQ(s.size(), 120);
  EXPECT_DOUBLE_EQ(s.frames[0].forward, 1.0);
  EXPECT_NEAR(s.frames[60].forward, 2.0, 1e-12);
  EXPECT_NEAR(s.frames[60].turn, 30, 1e-12);
  EXPECT_NEAR(s.frames[119].turn, 30, 1e-12) << "an omitted value keeps the previous key's";
  for (auto& f : s.frames) EXPECT_TRUE(f.forward >= 0.5 - 1e-12 && f.forward <= 2.0 + 1e-12);
}

TEST(ControlScript, PathIsFollowedToItsEndAndStops) {
  ControlSignal s = parse("[[path]]\npoints = [[0, 0], [0, 4], [3, 6]]\nspeed = 1.2\n");
  EXPECT_DOUBLE_EQ(s.start_x, 0);
  EXPECT_DOUBLE_EQ(s.start_heading, 0) << "facing the second point (+z)";
  auto path = integrate_path(s);
  EXPECT_LT(std::hypot(path.back()[0] - 3, path.back()[1] - 6), 0.15) << "arrives at the last point";
  double near_corner = 1e9;
  for (auto& p : path) near_corner = std::min(near_corner, std::hypot(p[0], p[1] - 4));
  EXPECT_LT(near_corner, 0.5) << "passes by the middle waypoint";
  EXPECT_LT(std::abs(s.frames.back().forward), 0.1) << "stops at the end";
  for (auto& f : s.frames) EXPECT_LE(std::abs(f.turn), 120 + 1e-9) << "turn rate limited by max_turn";
  EXPECT_GT(s.frames[120].turn, -1e-9) << "[0,4] → [3,6] is a turn toward +x, i.e. left";
}

TEST(ControlScript, GamepadAndTouchTracesMapTheStick) {
  test::ScratchDir dir;
  dir.write("pad.csv", "time,stick_x,stick_y,turn\n0,0,1,0\n1,0,1,0\n1.5,1,0,0\n2,0.05,0,-1\n");
  dir.write("touch.csv", "0,0,50,0\n1,0,50,0\n");
  std::string script =
      "[[trace]]\nfile = \"pad.csv\"\nmax_forward = 2.5\nmax_sideways = 0.8\nmax_turn = 60\n"
      "[[trace]]\nfile = \"touch.csv\"\nmode = \"touch\"\nradius = 100\nmax_forward = 2.0\ndeadzone = 0\n";
  ControlSignal s = parse_control_script(script, "s.toml", dir.path(), nullptr);
  ASSERT_EQ(s.size(), 120 + 60);
  EXPECT_NEAR(s.frames[30].forward, 2.5, 1e-9) << "full stick forward = max_forward";
  EXPECT_NEAR(s.frames[90].sideways, -0.8, 1e-9) << "stick right = the character's right (local -x)";
  EXPECT_NEAR(s.frames[119].turn, -60 * (119.0 / 120 * 2 - 1.5) / 0.5, 2.0) << "turn stick interpolated";
  EXPECT_NEAR(s.frames[150].forward, 1.0, 1e-9) << "touch: half the radius, half the speed";
  dir.write("bad.csv", "0,0,1,0\n1,0,x,0\n");
  try {
    parse_control_script("[[trace]]\nfile = \"bad.csv\"\n", "s.toml", dir.path(), nullptr);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stick_y"), std::string::npos) << e.what();
  }
}

TEST(ControlScript, ReplayGivesTheClipsOwnControl) {
  JointMotion m = test::walking_motion(240, 1.3, 0.6);
  Features f = compute_features(m);
  ControlSignal c = control_of_features(f);
  ASSERT_EQ(c.size(), f.frames());
  EXPECT_NEAR(c.frames[100].forward, 1.3, 0.1);
  EXPECT_NEAR(c.frames[100].turn, 0.6 * 180 / 3.14159265358979, 2.0);
  // Integrating the control retraces the clip's root (the ground-projected hips).
  JointMotion back = integrate_features(f);
  auto path = integrate_path(c);
  for (int t = 0; t < c.size(); t += 30)
    EXPECT_LT(std::hypot(path[size_t(t)][0] - back.at(t, kHips).x, path[size_t(t)][1] - back.at(t, kHips).z), 1e-6) << t;
  int calls = 0;
  ReplayLoader loader = [&](const std::filesystem::path& p, int) {
    ++calls;
    EXPECT_EQ(p.filename(), "clip.amc");
    return c;
  };
  // The script checks that the clip is a file (a located error otherwise);
  // reading it is the loader's.
  test::ScratchDir dir;
  dir.write("clip.amc", "");
  auto parse_here = [&](const std::string& toml) { return parse_control_script(toml, "script.toml", dir.path(), loader); };
  EXPECT_EQ(parse_here("replay = \"clip.amc\"\n").size(), c.size());
  EXPECT_EQ(parse_here("[[segment]]\nduration = 1\n[[replay]]\nclip = \"clip.amc\"\n").size(), 60 + c.size());
  EXPECT_EQ(calls, 2);
  try {
    parse("replay = \"nothere.amc\"\n", loader);
    ADD_FAILURE() << "a missing clip was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "script.toml:1: replay: no such file: ./nothere.amc");
  }
}

TEST(ControlScript, PartsOfDifferentKindsPlayInFileOrder) {
  ControlSignal s = parse(
      "[[keyframes]]\npoints = [{time = 1, forward = 2}]\n"
      "[[segment]]\nduration = 1\nforward = 0.5\nease = 0\n"
      "[[keyframes]]\npoints = [{time = 0.5, turn = 20}]\n");
  ASSERT_EQ(s.size(), 60 + 60 + 30);
  EXPECT_NEAR(s.frames[59].forward, 2.0, 0.01);
  EXPECT_DOUBLE_EQ(s.frames[60].forward, 0.5);
  EXPECT_NEAR(s.frames[149].turn, 20, 0.1);
}

TEST(ControlScript, BadScriptsNameTheLineAndKey) {
  auto expect = [](const std::string& toml, const std::string& where, const std::string& what) {
    std::string e = parse_error_of(toml);
    EXPECT_NE(e.find(where), std::string::npos) << "want '" << where << "' in: " << e;
    EXPECT_NE(e.find(what), std::string::npos) << "want '" << what << "' in: " << e;
  };
  expect("", "script.toml", "empty script");
  expect("[[segment]]\nduration = 1\nspeed = 2\n", "script.toml:3: segment[0].speed", "unknown key");
  expect("[[segment]]\nduration = -1\n", "script.toml:2: segment[0].duration", "expected a value in");
  expect("[[segment]]\nforward = 1\n", "segment[0].duration", "missing");
  expect("[[segment]]\nduration = \"long\"\n", "script.toml:2: segment[0].duration", "expected a number");
  expect("[[keyframes]]\npoints = [{time = 2, forward = 1}, {time = 1}]\n", "keyframes[0].points[1].time", "must increase");
  expect("[[path]]\npoints = [[0, 0]]\nspeed = 1\n", "path[0].points", "at least two");
  expect("[[trace]]\nfile = \"missing.csv\"\n", "missing.csv", "no such file");
  expect("tempo = 3\n", "script.toml:1: script.tempo", "unknown key");
  expect("segment = 3\n", "script.toml:1: segment", "expected [[segment]]");
  expect("[[segment]\n", "script.toml:1", "");
}

TEST(ControlScript, RangeWarningsNameThePartAndTheRange) {
  ControlSignal s = parse("[[segment]]\nduration = 1\nforward = 1\n[[segment]]\nduration = 1\nforward = 5\nease = 0\n");
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[1].first, 60);
  EXPECT_EQ(s.parts[1].line, 4);
  ControlRange r;
  r.lo = {-0.5, -0.4, -180};
  r.hi = {0.5, 3.8, 180};
  auto w = range_warnings(s, r, "walk.toml", "models/tae.safetensors");
  ASSERT_EQ(w.size(), 1u);
  // At the key's line (6: forward = 5), not the table's (4).
  EXPECT_NE(w[0].find("walk.toml:6: segment[1].forward: reaches 5.00 m/s, beyond the trained range -0.40..3.80 m/s"), std::string::npos)
      << w[0];
  EXPECT_TRUE(range_warnings(parse("[[segment]]\nduration = 1\nforward = 1\n"), r, "a", "b").empty());
  // Issue 17: easing out of a fast segment into a standing one leaves the
  // first frames of the standing one fast too; that is the fast one's doing.
  ControlSignal eased = parse("[[segment]]\nduration = 1\nforward = 4.5\n[[segment]]\nduration = 1\nforward = 0\n");
  ASSERT_GT(eased.frames[61].forward, 3.8) << "the second segment starts above the range";
  auto e = range_warnings(eased, r, "walk.toml", "m");
  ASSERT_EQ(e.size(), 1u) << (e.size() > 1 ? e[1] : "");
  EXPECT_EQ(e[0].rfind("walk.toml:3: segment[0].forward: reaches 4.50 m/s", 0), 0u) << e[0];
  // Keyframes: the point that sets the extreme value.
  ControlSignal keys =
      parse("[[keyframes]]\npoints = [\n  {time = 0, turn = 0},\n  {time = 1, turn = 300},\n  {time = 2, turn = 30},\n]\n");
  auto k = range_warnings(keys, r, "k.toml", "m");
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].rfind("k.toml:4: keyframes[0].turn: reaches 300.00 deg/s", 0), 0u) << k[0];
}
