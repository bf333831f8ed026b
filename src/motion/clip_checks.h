// What a reader drops or reports because it is not motion (DESIGN.md "Data"):
//   bind pose   many BVH exports (every cgspeed MotionBuilder-friendly file,
//               iClone, Li et al.) start with a T-pose frame. Frame 0 is a
//               bind pose when both arms are straight and horizontal and point
//               away from each other (a T-pose), or when the jump from frame 0
//               to 1 is far larger than any other jump of the clip (a
//               teleport into the first real frame). Readers drop it by
//               default and say so in one line.
//   teleports   a root (hips) jump between two frames faster than
//               kTeleportSpeed, which no person makes; reported with its frame
//               number, never smoothed.
// Both run on world joints at the file's own rate, before resampling blends
// the bind frame into the motion.
#pragma once
#include <string>
#include <vector>

#include "motion/joints.h"

namespace strider {

constexpr double kTeleportSpeed = 12.0;  // m/s, a sprinter's peak

struct BindPoseCheck {
  bool bind_pose = false;
  int frames = 0;      // how many leading frames are not motion (1, or up to kMaxBindFrames)
  std::string reason;  // "T-pose (arms straight out)" | "jumps 2.61 m into frame 1 (the clip's other jumps ≤ 0.04 m)"
};
// A bind pose may last a few frames: CMU 16_15 holds its left arm out for
// two 120 fps frames before the take starts.
constexpr int kMaxBindFrames = 3;
// The first frames of `motion` (any rate, at least 3 frames; fewer: never a
// bind pose): a T-pose at frame 0 that frame 1 does not continue, or frame k
// < kMaxBindFrames far from frame k + 1 while the rest is continuous.
BindPoseCheck check_first_frame(const JointMotion& motion);
// True when frame f's arms are straight, horizontal and opposite.
bool is_t_pose(const JointMotion& motion, int frame);

struct Teleport {
  int frame = 0;      // the jump lands on this frame (0-based, at the motion's rate)
  double metres = 0;  // hips displacement
};
std::vector<Teleport> find_teleports(const JointMotion& motion, double max_speed = kTeleportSpeed);

// Every joint finite and within kMaxCoordinate metres of the origin; fails
// naming `where`, the frame and the joint. Values past that are a unit error
// or garbage, and would overflow the renderer's and the networks' floats.
constexpr double kMaxCoordinate = 10000.0;  // 10 km
void check_positions(const JointMotion& motion, const std::string& where);

// Frame rates a file may declare: a mocap or model rate, not a typo. Below
// 1 fps a three-frame file would ask for minutes of resampled motion (a
// fuzzed AMASS file at 0.0018 fps made 65,000 frames from 3).
constexpr double kMinFrameRate = 1, kMaxFrameRate = 1000;
inline bool is_frame_rate(double fps) { return fps >= kMinFrameRate && fps <= kMaxFrameRate; }
#define STRIDER_FRAME_RATE_RANGE "[1, 1000] fps"

// Removes frame 0 in place (positions only).
void drop_first_frame(JointMotion& motion, int frames = 1);

// The one line readers print: "FILE: 3 root jumps faster than 12 m/s at
// frames 120 (2.10 m), 340 (0.55 m), ... (kept; check the file)". Empty if none.
std::string describe_teleports(const std::string& file, const std::vector<Teleport>& teleports, double fps);

}  // namespace strider
