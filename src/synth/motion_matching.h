// The classic baseline: motion matching (Clavet 2016; Holden et al. 2020's
// "Learned Motion Matching" starts from it), a nearest-neighbour search over
// every training frame and its mirror, on the same control and contact
// inputs the learned pipelines get.
//   query at frame t: control at t, t+10, …, t+40 (3 × 5), contacts at t,
//     t+10, t+20 (4 × 3), and the pose now playing (heel and toe positions
//     and heel velocities, root-local: 18) for continuity
//   each value standardized by the database's std, then weighted per group
//   (control 1, contacts 0.5, pose 0.75; no pose term for the first search)
//   every `search_every` frames, jump to the nearest frame if it is not the
//   current playhead's own continuation; the pose jump is hidden by an
//   offset that decays over `blend` frames (smoothstep), as games do
// The root follows the requested control exactly, as for the networks.
#pragma once
#include <vector>

#include "synth/dataset.h"
#include "synth/footsteps.h"

namespace strider {

struct MatchingOptions {
  int search_every = 10, blend = 10;
  double control_weight = 1.0, contact_weight = 0.5, pose_weight = 0.75;
};

class MotionMatcher {
 public:
  // The database: the clips with the given indices (and their mirrors).
  MotionMatcher(const std::vector<DatasetClip>& clips, const std::vector<int>& which, MatchingOptions options = {});
  int frames() const { return int(db_.rows()); }

  // control (N, 3) in feature units; contacts as fed to the networks.
  Features synthesize(const MatrixF& control, const Contacts& contacts, int* searches = nullptr) const;

 private:
  static constexpr int kControlTaps = 5, kContactTaps = 3, kTapStep = 10, kPoseDims = 18;
  static constexpr int kQueryDims = 3 * kControlTaps + 4 * kContactTaps + kPoseDims;
  MatchingOptions o_;
  MatrixF db_;                 // raw features of every database frame (mirrors after originals)
  MatrixF keys_;               // standardized, weighted query vectors per database frame
  std::vector<int> next_ok_;   // frames left in its clip after this one
  std::vector<float> scale_;   // per query dimension: weight / std
  Eigen::VectorXf norm_all_, norm_no_pose_;  // ‖key‖² with and without the pose part
  void pose_part(const float* row, const float* prev, float* out) const;
  int nearest(const std::vector<float>& query, bool with_pose) const;
};

}  // namespace strider
