#include <gtest/gtest.h>

#include "core/error.h"
#include "motion/features.h"
#include "motion/motion_npz.h"
#include "motion/synthetic.h"
#include "synth/dataset.h"
#include "synth/dataset_sources.h"
#include "synth/training_run.h"
#include "test_support.h"

using namespace strider;

namespace {

void write_clip(const std::filesystem::path& path, int frames = 120) {
  std::filesystem::create_directories(path.parent_path());
  JointMotion m = test::walking_motion(frames);
  write_motion_npz(path, m, compute_features(m));
}

// Two sources as the shipped description has them: CMU-style names split by
// subject, Bandai-style names split by style with their content.
test::ScratchDir two_sources() {
  test::ScratchDir dir;
  for (const char* n : {"01_01", "02_01", "03_02"}) write_clip(dir / "cmu" / (std::string(n) + ".npz"));
  for (const char* n : {"dataset-1_walk-left_sad_001", "dataset-1_walk_angry_002", "dataset-2_walk-turn-left_normal_003"})
    write_clip(dir / "bandai" / "sub" / (std::string(n) + ".npz"));
  dir.write("data.toml",
            "[[source]]\nname = \"cmu\"\nfolder = \"cmu\"\nvalidation = [\"02\"]\ntest = [\"03\"]\n\n"
            "[[source]]\nname = \"bandai\"\nfolder = \"bandai\"\ngroup_field = 2\ncontent_field = 1\ntest = [\"sad\"]\n");
  return dir;
}

}  // namespace

TEST(DatasetSources, NameFieldsSplitTheStemAtUnderscores) {
  EXPECT_EQ(name_field("x/16_15.amc", 0), "16");
  EXPECT_EQ(name_field("dataset-1_walk-left_sad_001.bvh", 1), "walk-left");
  EXPECT_EQ(name_field("dataset-1_walk-left_sad_001.bvh", 2), "sad");
  EXPECT_EQ(name_field("dataset-1_walk-left_sad_001.bvh", 3), "001");
  EXPECT_EQ(name_field("dataset-1_walk-left_sad_001.bvh", 4), "");
  EXPECT_EQ(name_field("single.bvh", 0), "single");
}

// Every source's clips, in source order; each subject qualified by its
// source, the content read from the name where the source says where it is.
TEST(DatasetSources, ADescriptionReadsEverySourceWithItsGroupsAndSplit) {
  test::ScratchDir dir = two_sources();
  std::vector<DatasetClip> clips = load_clips(dir / "data.toml");
  ASSERT_EQ(clips.size(), 6u);
  EXPECT_EQ(clips[0].subject, "cmu:01");
  EXPECT_EQ(clips[0].source, "cmu");
  EXPECT_EQ(clips[0].content, "");
  EXPECT_EQ(clips[3].name, "dataset-1_walk-left_sad_001");
  EXPECT_EQ(clips[3].subject, "bandai:sad");
  EXPECT_EQ(clips[3].content, "walk-left");
  EXPECT_EQ(clips[5].subject, "bandai:normal");
  EXPECT_EQ(clips[5].content, "walk-turn-left");

  const Split split = split_of(read_dataset_description(dir / "data.toml"));
  EXPECT_EQ(split.validation, (std::set<std::string>{"cmu:02"}));
  EXPECT_EQ(split.test, (std::set<std::string>{"bandai:sad", "cmu:03"}));
  EXPECT_EQ(clips_with_role(clips, split, "train"), (std::vector<int>{0, 4, 5}));
  EXPECT_EQ(clips_with_role(clips, split, "validation"), (std::vector<int>{1}));
  EXPECT_EQ(clips_with_role(clips, split, "test"), (std::vector<int>{2, 3}));
  EXPECT_EQ(dataset_root(dir / "data.toml"), dir.path());
  EXPECT_EQ(dataset_root(dir / "cmu"), dir / "cmu");
}

// A folder is read as before: subjects unqualified, no source, no content.
TEST(DatasetSources, AFolderIsStillAFolder) {
  test::ScratchDir dir = two_sources();
  std::vector<DatasetClip> clips = load_clips(dir / "cmu");
  ASSERT_EQ(clips.size(), 3u);
  EXPECT_EQ(clips[1].subject, "02");
  EXPECT_EQ(clips[1].source, "");
}

TEST(DatasetSources, BadDescriptionsNameTheFileTheLineAndTheKey) {
  test::ScratchDir dir = two_sources();
  auto message = [&](const std::string& text) {
    const auto p = dir.write("bad.toml", text);
    return test::input_error_of([&] { read_dataset_description(p); });
  };
  const std::string good = "[[source]]\nname = \"cmu\"\nfolder = \"cmu\"\n";
  EXPECT_EQ(message(good), "(no error)");
  auto has = [](const std::string& m, const std::string& part) { return m.find(part) != std::string::npos; };
  EXPECT_TRUE(has(message("jobs = 2\n"), "bad.toml:1: jobs: unknown key")) << message("jobs = 2\n");
  EXPECT_TRUE(has(message("# nothing\n"), "expected one or more [[source]] tables"));
  EXPECT_TRUE(has(message(good + "seed = 1\n"), "bad.toml:4: source[0].seed: unknown key"));
  EXPECT_TRUE(has(message("[[source]]\nname = \"a b\"\nfolder = \"cmu\"\n"), "source[0].name: expected a name of letters"));
  EXPECT_TRUE(has(message("[[source]]\nname = \"cmu\"\nfolder = \"nope\"\n"), "bad.toml:3: source[0].folder: no such folder"));
  EXPECT_TRUE(has(message("[[source]]\nname = \"cmu\"\n"), "source[0].folder: expected the folder"));
  EXPECT_TRUE(has(message(good + good), "source[1].name: 'cmu' names two sources"));
  EXPECT_TRUE(has(message(good + "validation = [\"01\"]\ntest = [\"01\"]\n"), "source[0].test: '01' is in both validation and test"));
  EXPECT_TRUE(has(message(good + "test = \"01\"\n"), "bad.toml:4: source[0].test: expected an array of group names"));
  EXPECT_TRUE(has(message(good + "test = [1]\n"), "source[0].test: expected a group name"));
  EXPECT_TRUE(has(message(good + "group_field = -1\n"), "source[0].group_field: expected a value in [0, 16]"));
  EXPECT_TRUE(has(message(good + "skeleton_for = { \"35\" = 9 }\n"), "source[0].skeleton_for.35: expected the name of an .asf"));
  EXPECT_TRUE(has(message("[[source]\n"), "bad.toml:1:")) << "a TOML syntax error is located too";
  EXPECT_TRUE(has(test::input_error_of([&] { read_dataset_description(dir / "missing.toml"); }), "missing.toml: no such dataset description"));
  // A name without the field the source groups by names the clip and the source's line.
  const auto p = dir.write("short.toml", "[[source]]\nname = \"cmu\"\nfolder = \"cmu\"\ngroup_field = 3\n");
  const std::string m = test::input_error_of([&] { load_clips(p); });
  EXPECT_TRUE(has(m, "01_01.npz: its name has no field 3 (group_field of source 'cmu', ")) << m;
  EXPECT_TRUE(has(m, "short.toml:1)")) << m;
}
