// Shot files: the demo's keys, defaults, every control script as a shot,
// and errors that name the file, line and key.
#include <gtest/gtest.h>

#include "core/error.h"
#include "shot/shot_file.h"
#include "test_support.h"

using namespace strider;

namespace {

const std::filesystem::path kScenes = std::filesystem::path(STRIDER_TEST_DIR) / ".." / "scenes";

std::string shot_error_of(const std::filesystem::path& path) {
  try {
    read_shot(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kWalk = "[[segment]]\nduration = 1.0\nforward = 1.0\n";

}  // namespace

TEST(ShotFile, ReadsTheDemo) {
  ShotSpec s = read_shot(kScenes / "demo.toml");
  EXPECT_EQ(s.name, "demo");
  ASSERT_EQ(s.subjects.size(), 3u);
  EXPECT_EQ(s.subjects[0].kind, "tae");
  EXPECT_EQ(s.subjects[1].kind, "convae");
  EXPECT_EQ(s.subjects[2].kind, "nn");
  EXPECT_EQ(s.subjects[2].label, "motion matching");
  EXPECT_EQ(s.quality.width, 640);
  EXPECT_EQ(s.quality.height, 360);
  EXPECT_EQ(s.output.video, std::vector<std::string>{"mp4"});
  EXPECT_NEAR(s.control.seconds(), 10.0, 1e-9);
  EXPECT_EQ(s.layout.mode, LayoutMode::Columns);
}

TEST(ShotFile, EveryControlScriptIsAShotWithTheThreeSynthesizers) {
  test::ScratchDir dir;
  ShotSpec s = read_shot(dir.write("walk.toml", kWalk));
  EXPECT_EQ(s.name, "walk");
  ASSERT_EQ(s.subjects.size(), 3u);
  EXPECT_EQ(s.subjects[0].kind, "tae");
  EXPECT_TRUE(s.replay_clip.empty());
}

// A kind added to the model registry is a subject kind with its label and
// colour, and the error for an unknown kind lists the registered ones.
TEST(ShotFile, EveryRegisteredModelKindIsASubjectKind) {
  test::ScratchDir dir;
  ShotSpec s = read_shot(dir.write("ff.toml", std::string(kWalk) + "[[subject]]\nkind = \"ffae\"\n"));
  ASSERT_EQ(s.subjects.size(), 1u);
  EXPECT_EQ(s.subjects[0].kind, "ffae");
  EXPECT_EQ(s.subjects[0].label, "FF-encoder TAE");
  const std::string e = shot_error_of(dir.write("bad.toml", std::string(kWalk) + "[[subject]]\nkind = \"rnn\"\n"));
  EXPECT_NE(e.find("bad.toml:5: subject[0].kind: expected one of: truth, tae, convae, ffae, nn, motion, found 'rnn'"), std::string::npos)
      << e;
}

TEST(ShotFile, AReplayedClipIsTheDefaultGroundTruth) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "no ../shared/mocap/cmu";
  ShotSpec s = read_shot(kScenes / "replay_16_15.toml");
  ASSERT_EQ(s.subjects.size(), 4u);
  EXPECT_EQ(s.subjects[0].kind, "truth");
  EXPECT_EQ(s.subjects[0].file.filename(), "16_15.amc");
  EXPECT_EQ(s.subjects[0].file, s.replay_clip);
  ShotSpec d = read_shot(kScenes / "control_replay.toml");  // a bare control script: truth comes first
  ASSERT_EQ(d.subjects.size(), 4u);
  EXPECT_EQ(d.subjects[0].kind, "truth");
}

TEST(ShotFile, OverridesWinOverTheFileAndPresets) {
  test::ScratchDir dir;
  auto path = dir.write("s.toml", std::string(kWalk) + "[shot]\nquality = \"final\"\nspp = 3\n");
  ShotSpec f = read_shot(path);
  EXPECT_EQ(f.quality.width, 1280);
  EXPECT_EQ(f.quality.spp, 3);
  ShotOverrides ov;
  ov.quality = "preview";
  ov.width = 100, ov.height = 50, ov.seconds = 0.5;
  ShotSpec o = read_shot(path, ov);
  EXPECT_EQ(o.quality.width, 100);
  EXPECT_EQ(o.quality.spp, 3);  // the file's spp still applies over the preset
  EXPECT_NEAR(o.end_s, 0.5, 1e-12);
}

TEST(ShotFile, ControlFromAnotherScriptIsAnInput) {
  test::ScratchDir dir;
  dir.write("walk.toml", kWalk);
  auto path = dir.write("s.toml", "control = \"walk.toml\"\n[[subject]]\nkind = \"tae\"\ncolour = [0.5, 0.2, 0.1]\n");
  ShotSpec s = read_shot(path);
  EXPECT_NEAR(s.control.seconds(), 1.0, 1e-9);
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[1].filename(), "walk.toml");
  EXPECT_FLOAT_EQ(s.subjects[0].colour.y, 0.2f);
}

TEST(ShotFile, ErrorsNameFileLineAndKey) {
  test::ScratchDir dir;
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {std::string(kWalk) + "[shot]\nfsp = 30\n", "s.toml:5: shot.fsp: unknown key"},
      {std::string(kWalk) + "[shot]\nfps = 300\n", "s.toml:5: shot.fps: expected a value in [1, 60]"},
      {std::string(kWalk) + "[shot]\nquality = \"best\"\n", "shot.quality: expected preview or final"},
      {std::string(kWalk) + "[[subject]]\nlabel = \"x\"\n", "s.toml:4: subject[0].kind: missing"},
      {std::string(kWalk) + "[[subject]]\nkind = \"gan\"\n", "subject[0].kind: expected one of: truth, tae"},
      {std::string(kWalk) + "[[subject]]\nkind = \"tae\"\ncolour = \"red\"\n", "s.toml:6: subject[0].colour: expected \"#rrggbb\""},
      {std::string(kWalk) + "[[subject]]\nkind = \"truth\"\n", "subject[0].file: ground truth needs a clip"},
      {std::string(kWalk) + "[[subject]]\nkind = \"motion\"\n", "subject[0].file: missing"},
      {std::string(kWalk) + "[output]\nvideo = [\"avi\"]\n", "s.toml:5: output.video: expected \"mp4\" or \"gif\""},
      {std::string(kWalk) + "[layout]\nmode = \"grid\"\n", "layout.mode: expected one of: columns, rows, world"},
      {"control = \"walk.toml\"\n" + std::string(kWalk), "s.toml:2: segment: the control is given twice"},
      {std::string(kWalk) + "[shot]\nstart = 2.0\nend = 1.0\n", "shot.end: expected an end after shot.start"},
      {"[shot]\nname = \"x\"\n", "empty script"},
      {std::string(kWalk) + "[[subject]]\nkind = \"motion\"\nfile = \"m.npy\"\nlayout = \"h36m99\"\n",
       "s.toml:7: subject[0].layout: unknown joint layout 'h36m99' (expected cmu21 (21), smpl22 (22)"},
      {std::string(kWalk) + "[[subject]]\nkind = \"motion\"\nfile = \"m.npy\"\nlayout = \"none.toml\"\n",
       "s.toml:7: subject[0].layout: no such layout file: "},
      {std::string(kWalk) + "[[subject]]\nkind = \"motion\"\nfile = \"m.npy\"\nup = \"x\"\n", "s.toml:7: subject[0].up: expected \"y\" or \"z\""},
      {std::string(kWalk) + "[[subject]]\nkind = \"tae\"\narray_fps = 20\n", "s.toml:6: subject[0].array_fps: only truth and motion subjects"},
  };
  dir.write("m.npy", "");  // exists: the layout keys are checked before any array is read
  for (const Case& c : cases) {
    std::string e = shot_error_of(dir.write("s.toml", c.text));
    EXPECT_NE(e.find(c.expect), std::string::npos) << "for:\n" << c.text << "got: " << e;
  }
}

// A joint array's reading in a shot: the CLI's --layout, --array-fps, --up
// and --units as subject keys; a TOML layout resolves beside the shot and is
// one of its inputs (hashed in shot.json).
TEST(ShotFile, MotionSubjectsSayHowTheirArraysRead) {
  test::ScratchDir dir;
  dir.write("m.npy", "");
  dir.write("mine.toml", "");
  ShotSpec s = read_shot(dir.write("s.toml", std::string(kWalk) +
                                                 "[[subject]]\nkind = \"motion\"\nfile = \"m.npy\"\nlayout = \"mine.toml\"\narray_fps = 25\n"
                                                 "up = \"z\"\nunits = 0.001\n[[subject]]\nkind = \"motion\"\nfile = \"m.npy\"\nlayout = \"h36m17\"\n"));
  ASSERT_EQ(s.subjects.size(), 2u);
  EXPECT_EQ(std::filesystem::path(s.subjects[0].layout), dir.path() / "mine.toml");
  EXPECT_EQ(s.subjects[0].array_fps, 25);
  EXPECT_EQ(s.subjects[0].up, "z");
  EXPECT_EQ(s.subjects[0].metres_per_unit, 0.001);
  EXPECT_EQ(s.subjects[1].layout, "h36m17");
  EXPECT_NE(std::find(s.inputs.begin(), s.inputs.end(), dir.path() / "mine.toml"), s.inputs.end());
}
