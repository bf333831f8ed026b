// Any motion a user can name goes everywhere a CMU clip goes: an AMASS
// .npz in a dataset folder is read as a clip (training, evaluation, the
// motion-matching database) through the reader the CLI and shots pass in.
#include <gtest/gtest.h>

#include "body/amass.h"
#include "body/amass_fixture.h"
#include "body/body_model.h"
#include "motion/features.h"
#include "motion/joint_arrays.h"
#include "motion/motion_npz.h"
#include "motion/synthetic.h"
#include "shot/any_motion.h"
#include "shot/shot_file.h"
#include "shot/shot_subjects.h"
#include "synth/dataset.h"
#include "test_support.h"

using namespace strider;

TEST(AnyMotion, AmassClipsJoinADatasetFolder) {
  test::ScratchDir dir;
  test::write_amass(dir / "07_01_poses.npz", 241);  // 2 s at 120 fps, subject 07
  JointMotion walk = test::walking_motion(90);
  write_motion_npz(dir / "08_01.npz", walk, compute_features(walk));
  DatasetOptions plain;
  plain.skip_unreadable = true;
  EXPECT_EQ(load_clips(dir.path(), plain).size(), 1u) << "motion/ alone cannot read AMASS";
  DatasetOptions any = plain;
  any.read_clip = [](const std::filesystem::path& p, const LoadOptions& lo) { return load_any_motion(p, lo); };
  std::vector<DatasetClip> clips = load_clips(dir.path(), any);
  ASSERT_EQ(clips.size(), 2u);
  EXPECT_EQ(clips[0].subject, "07");
  EXPECT_EQ(clips[0].features.frames(), 121);  // 60 fps
  EXPECT_EQ(clips[1].subject, "08");
  // A joint array from a research model joins the folder too (eval --data DIR).
  write_joint_array(dir / "09_02.npy", walk, *find_joint_layout("smpl22"));
  clips = load_clips(dir.path(), any);
  ASSERT_EQ(clips.size(), 3u);
  EXPECT_EQ(clips[2].subject, "09");
  EXPECT_EQ(clips[2].features.frames(), 88);  // 90 frames at 60 fps, as 30 at 20 fps and back
}

// A shot subject whose file holds SMPL parameters shows the file's own pose
// (no refit), unless the shot asks for foot locking; the example shot
// scenes/examples/amass_compare.toml is one.
TEST(AnyMotion, AmassSubjectsArePosedFromTheirOwnParameters) {
  const std::filesystem::path shot_file = std::filesystem::path(STRIDER_SOURCE_DIR) / "scenes" / "examples" / "amass_compare.toml";
  ShotSpec shot = read_shot(shot_file);
  ASSERT_EQ(shot.subjects.size(), 2u);
  ASSERT_EQ(shot.subjects[0].kind, "truth");
  shot.subjects.resize(1);
  shot.end_s = 0.5;
  const BodyModel body = read_body_npz(default_body_path());
  const AmassMotion own = read_amass(shot.subjects[0].file, body);
  auto first_difference = [&](const SubjectMotion& s) {
    double worst = 0;
    for (size_t f = 0; f < 30; ++f)
      for (int j = 0; j < kSmplJoints; ++j) worst = std::max(worst, (s.fit.poses[f].rotations[size_t(j)] - own.poses[f].rotations[size_t(j)]).norm());
    return worst;
  };
  const PreparedSubjects kept = prepare_subjects(shot, default_shot_paths());
  EXPECT_EQ(kept.subjects[0].fit.poses.size(), own.poses.size());
  EXPECT_EQ(first_difference(kept.subjects[0]), 0.0) << "posed from the file";
  EXPECT_EQ(kept.subjects[0].fit.betas, own.betas) << "a file strider wrote for this body keeps its shape";
  shot.subjects[0].lock_feet = true, shot.subjects[0].lock_feet_given = true;
  const PreparedSubjects refit = prepare_subjects(shot, default_shot_paths());
  EXPECT_GT(first_difference(refit.subjects[0]), 1e-3) << "lock_feet = true refits the body to the locked joints";
}
