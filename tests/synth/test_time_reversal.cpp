// Backward walking from forward walks (synth/time_reversal.h).
#include <gtest/gtest.h>

#include <cmath>

#include "synth/time_reversal.h"
#include "synthetic_clips.h"

namespace strider {
namespace {

TEST(TimeReversal, AForwardWalkBecomesABackwardWalkAtTheSameSpeed) {
  DatasetClip walk = test::walking_clip("40_01", 240, 1.2, 0.0);
  Features back = time_reversed(walk.features);
  ASSERT_EQ(back.frames(), walk.features.frames());
  EXPECT_NEAR(median_forward_speed(walk.features), 1.2, 0.05);
  EXPECT_NEAR(median_forward_speed(back), -1.2, 0.05);
  // Same facing, so the root-local pose of frame f is the source's frame T-1-f.
  const int last = back.frames() - 1;
  for (int f : {10, 120, 200})
    for (int k = 3; k < 66; ++k) EXPECT_NEAR(back.row(f)[k], walk.features.row(last - f)[k], 1e-3) << "frame " << f << " value " << k;
  // The contacts come from the reversed motion, and a foot that is planted is planted either way round.
  int same = 0;
  for (int f = 2; f < last - 2; ++f)
    for (int j = 0; j < 4; ++j) same += back.row(f)[kFeatContacts + j] == walk.features.row(last - f)[kFeatContacts + j];
  EXPECT_GT(same, int(0.9 * 4 * (last - 4)));
}

TEST(TimeReversal, ATurnReversedTurnsTheOtherWay) {
  DatasetClip walk = test::walking_clip("40_02", 240, 1.0, 0.6);  // rad/s to the left
  Features back = time_reversed(walk.features);
  const double yaw = walk.features.row(120)[kFeatYaw], yaw_back = back.row(120)[kFeatYaw];
  EXPECT_GT(std::abs(yaw), 0.005);
  EXPECT_NEAR(yaw_back, -yaw, 0.002);
}

TEST(TimeReversal, ReversesOnlyWalksAndNamesThem) {
  std::vector<DatasetClip> clips = {test::walking_clip("40_01", 240, 1.2, 0.0), test::walking_clip("40_02", 240, 3.3, 0.0),
                                    test::walking_clip("41_01", 240, 0.05, 0.0)};
  std::vector<DatasetClip> back = reversed_walks(clips);
  ASSERT_EQ(back.size(), 1u);  // the run and the near-standstill are left out
  EXPECT_EQ(back[0].name, "40_01~reversed");
  EXPECT_EQ(back[0].subject, "40");  // a split by subject keeps it with its source
  EXPECT_LT(median_forward_speed(back[0].features), -kWalkMinSpeed);
}

}  // namespace
}  // namespace strider
