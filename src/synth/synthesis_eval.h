// Evaluation of control → motion (issue 4; DESIGN.md "Metrics"): replay
// each held-out clip's own control through a synthesizer and score the
// motion against the clip.
//   motion     MPJPE, MSD, MAC, acceleration, foot skating (synth/metrics.h),
//              over whole clips, world joints integrated from the clip's start
//   control    RMSE of achieved vs requested sideways and forward speed
//              (cm/s) and turn rate (deg/s); "achieved" re-derives the root
//              from the synthesized joints (hips projection, smoothed facing)
//              exactly as features are computed from mocap, so it measures
//              whether the body goes where the root is told to
//   seams      mean root-local joint acceleration (and squared displacement)
//              over the frames where decoder windows mix, divided by the same
//              frames synthesized with the window grid shifted by half a hop
//              (so they lie inside windows), both ways round, on one long
//              synthesis from all the clips' controls in a row (most held-out
//              clips are shorter than one window); 1 means no seam shows
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "synth/metrics.h"
#include "synth/synthesizer.h"

namespace strider {

struct ControlFollowing {
  double sideways_cm_s = 0, forward_cm_s = 0, turn_deg_s = 0;
};

// Achieved vs requested control of synthesized features (start pose placed).
ControlFollowing control_following(const Features& synthesized, const MatrixF& requested);
// The control the synthesized body achieves (N, 3) in feature units.
MatrixF achieved_control(const Features& synthesized);

struct SeamRatio {
  double accel = 0, msd = 0;  // boundary / interior
  long boundary_frames = 0;
};
// Root-local smoothness at the frames where windows mix in `seamed`, against
// the same frames of `reference`: the same control synthesized with the
// window grid shifted by half a hop, so those frames lie inside its windows.
// Same frames, same content: only the seam differs. Sums accumulate.
struct SeamSums {
  double accel[2] = {0, 0}, msd[2] = {0, 0};  // [0] reference, [1] seamed
  long frames = 0;
  void add(const Features& seamed, const std::vector<std::pair<int, int>>& blends, const Features& reference,
           const std::vector<std::pair<int, int>>& reference_blends);
  SeamRatio ratio() const;
};

// One clip's scores (the per-clip CSV and the worst clips of eval.md).
struct ClipScore {
  std::string clip;
  MotionMetrics motion;
  ControlFollowing control;
  std::string content;  // its kind of motion (synth/motion_content.h)
};

struct SynthesisEval {
  std::string name, label;        // "tae", "TransformerAE" ("tae+lock", "TransformerAE + foot locking"); "truth"
  MotionMetrics motion;
  ControlFollowing control;
  SeamRatio seams;
  bool has_seams = false;
  double ms_per_10s = 0;          // synthesis time per 600 frames
  std::vector<Features> clips;    // synthesized features per clip (start placed)
  std::vector<ClipScore> per_clip;  // in the order of the evaluation clips
};

// `truth`: the evaluation clips; `data.windows` is not used. One row for
// `options` (foot locking as options.lock_feet says).
SynthesisEval evaluate_synthesizer(const Synthesizer& synth, const std::vector<DatasetClip>& truth,
                                   const Normalization& norm, const SynthesisOptions& options = {});
// Two rows from one set of syntheses: `options` without foot locking, then
// the same motion with its feet locked. Locking only post-processes what
// the synthesizer made, so this equals two evaluate_synthesizer calls byte
// for byte at the cost of one (the refinement is most of an evaluation).
// The locked row's time is the synthesis's plus the locking's.
std::pair<SynthesisEval, SynthesisEval> evaluate_synthesizer_and_locked(const Synthesizer& synth,
                                                                        const std::vector<DatasetClip>& truth,
                                                                        const Normalization& norm, const SynthesisOptions& options);
// Ground truth's own smoothness and skating (control errors are zero by
// construction, and it has no seams).
SynthesisEval evaluate_truth(const std::vector<DatasetClip>& truth);

// The rows of `e` over some of its clips (`which`, indices into `truth` and
// e.per_clip): the motion metrics re-scored on those clips' stored
// syntheses, the control RMSE pooled over their frames, no seams or time.
// Ground truth's row (e.name "truth") gets its own smoothness and skating.
SynthesisEval subset_of(const SynthesisEval& e, const std::vector<DatasetClip>& truth, const std::vector<int>& which,
                        const Normalization& norm);

// One window per clip (length = the longest clip, shorter ones padded):
// how whole clips go through the window-based motion metrics.
WindowSet whole_clip_windows(const std::vector<Features>& clips, int length);

}  // namespace strider
