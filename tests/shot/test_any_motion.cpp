// Any motion a user can name goes everywhere a CMU clip goes: an AMASS
// .npz in a dataset folder is read as a clip (training, evaluation, the
// motion-matching database) through the reader the CLI and shots pass in.
#include <gtest/gtest.h>

#include "body/amass_fixture.h"
#include "motion/features.h"
#include "motion/motion_npz.h"
#include "motion/synthetic.h"
#include "shot/any_motion.h"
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
}
