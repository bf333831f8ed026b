// Foot locking: a planted foot stays where it landed, legs keep their bone
// lengths, the hips and the upper body are untouched, free frames are
// unchanged, and targets out of reach stay finite.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "motion/contacts.h"
#include "motion/foot_lock.h"
#include "motion/synthetic.h"

using namespace strider;

namespace {
double horizontal(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }
}  // namespace

TEST(FootLock, PlantedFeetStayAndLegsKeepTheirLengths) {
  // The synthetic walk's feet skate: its stride does not match its speed.
  JointMotion m = test::walking_motion(300, 1.0);
  auto contacts = detect_contacts(m);
  JointMotion locked = m;
  FootLockReport r = lock_feet(locked, contacts);
  EXPECT_GT(r.runs, 4);
  double worst_slide = 0, before_slide = 0;
  int checked = 0;
  for (int j = 0; j < 4; ++j) {
    const int joint = j < 2 ? 3 + j : 7 + (j - 2);
    for (int t = 1; t < m.frames(); ++t)
      if (contacts[size_t(t)][size_t(j)] && contacts[size_t(t - 1)][size_t(j)]) {
        worst_slide = std::max(worst_slide, horizontal(locked.at(t, joint), locked.at(t - 1, joint)));
        before_slide = std::max(before_slide, horizontal(m.at(t, joint), m.at(t - 1, joint)));
        ++checked;
      }
  }
  ASSERT_GT(checked, 50);
  EXPECT_GT(before_slide, 0.005) << "the input does slide";
  EXPECT_LT(worst_slide, 1e-3) << "a planted heel or toe moves less than 1 mm per frame";
  for (int t = 0; t < m.frames(); ++t) {
    for (int j : {0, 9, 10, 11, 12, 13, 17, 1, 5}) ASSERT_EQ(locked.at(t, j), m.at(t, j)) << "hips, hip joints and upper body stay";
    for (int hip : {1, 5}) {
      EXPECT_NEAR(glm::length(locked.at(t, hip + 1) - locked.at(t, hip)), glm::length(m.at(t, hip + 1) - m.at(t, hip)), 1e-6);
      EXPECT_NEAR(glm::length(locked.at(t, hip + 2) - locked.at(t, hip + 1)), glm::length(m.at(t, hip + 2) - m.at(t, hip + 1)), 1e-6);
      EXPECT_NEAR(glm::length(locked.at(t, hip + 3) - locked.at(t, hip + 2)), glm::length(m.at(t, hip + 3) - m.at(t, hip + 2)), 1e-6);
    }
  }
}

TEST(FootLock, FreeFramesAreUnchangedAndFarTargetsStayFinite) {
  JointMotion m = test::walking_motion(200, 1.2);
  std::vector<std::array<uint8_t, 4>> contacts(size_t(m.frames()), {0, 0, 0, 0});
  // Lock the left heel for frames 20-150 while the body walks on: the
  // target falls out of reach and the leg stretches toward it.
  for (int t = 20; t < 150; ++t) contacts[size_t(t)][0] = 1;
  JointMotion locked = m;
  lock_feet(locked, contacts, {6});
  for (int t = 0; t < m.frames(); ++t)
    for (int j = 0; j < kJoints; ++j) {
      ASSERT_TRUE(std::isfinite(locked.at(t, j).x) && std::isfinite(locked.at(t, j).z));
      if (t < 14 || t >= 156 || (j >= 5 && j <= 8)) {
        ASSERT_EQ(locked.at(t, j), m.at(t, j)) << t << " " << j;
      }
    }
  // Out of reach the leg is straight: hip-to-heel distance is thigh + shin.
  const int t = 140;
  double thigh = glm::length(m.at(t, 2) - m.at(t, 1)), shin = glm::length(m.at(t, 3) - m.at(t, 2));
  EXPECT_NEAR(glm::length(locked.at(t, 3) - locked.at(t, 1)), thigh + shin, 1e-3);
  EXPECT_THROW(lock_feet(locked, std::vector<std::array<uint8_t, 4>>(3)), InputError);
}
