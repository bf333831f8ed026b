// The 73-value frame features of DESIGN.md (thesis §3.2.1):
//   [0:3]   ground-projected root in its own frame: always (0, 0, 0)
//   [3:66]  the 21 joints in the root-local frame (x left, y up, z forward)
//   [66]    sideways velocity (local x, m/frame)
//   [67]    forward velocity (local z, m/frame)
//   [68]    yaw rate (rad/frame, positive = turning left)
//   [69:73] contacts l_heel, l_toe, r_heel, r_toe in {0,1}
// Velocities of frame t take the root from t to t+1, expressed in frame t+1's
// facing; the last frame repeats the one before it.
#pragma once
#include <vector>

#include "motion/contacts.h"
#include "motion/joints.h"

namespace strider {

constexpr int kFeatures = 73;
constexpr double kFeatureFps = 60;  // every feature clip's rate (DESIGN.md)
constexpr int kFeatVelX = 66, kFeatVelZ = 67, kFeatYaw = 68, kFeatContacts = 69;

struct Features {
  double fps = 60;
  std::vector<double> values;  // frames × 73
  // Where the root starts in the world, so integration lands on the source.
  Vec3 start_position{0.0};
  double start_heading = 0;

  int frames() const { return int(values.size() / kFeatures); }
  double* row(int f) { return values.data() + size_t(f) * kFeatures; }
  const double* row(int f) const { return values.data() + size_t(f) * kFeatures; }
};

// Facing heading per frame (radians, atan2(x, z)), from
// across = (l_shoulder − r_shoulder) + (l_hip − r_hip) smoothed with a
// Gaussian (sigma in frames at 60 fps, scaled to the motion's rate) and
// facing = across × up, which points +Z for a character whose left is +X.
std::vector<double> facing_headings(const JointMotion& motion, double sigma_frames_60fps = 20);

Features compute_features(const JointMotion& motion, const ContactParams& contacts = {});

// Root integration back to world space: place frame t with the current
// heading and translation, then rotate by the yaw rate, then advance the
// translation by the rotated (vx, 0, vz).
JointMotion integrate_features(const Features& features);

// The root placement (ground position, heading) of every frame that
// integration uses.
struct RootFrame {
  Vec3 position{0.0};
  double heading = 0;
};
std::vector<RootFrame> integrate_root(const Features& features);

// The inverse: rewrites the root-local joints [3:66] from world joints,
// keeping the root channels (e.g. after foot locking moved the legs).
void set_local_joints(Features& features, const JointMotion& world);

}  // namespace strider
