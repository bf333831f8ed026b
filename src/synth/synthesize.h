// Long synthesis (thesis §3.3): control in, motion out, any length.
//   1. FootstepNet: control (N, 3) → Γ per frame → square-wave contacts (ω₀ = 0)
//   2. ControlMapper over the whole sequence at once (it is local in time)
//      → latent (N / stride, latent); its low-pass narrows where the request
//      runs (latent_lowpass.h)
//   3. the frozen decoder, in 240-frame windows `hop` frames apart (the last
//      ones spread evenly so the final window ends on the last frame),
//      decoded as one batch
//   4. blend: each window's weight ramps in and out (smoothstep) over
//      `overlap` frames at its inner edges; frames take the weighted mean
//   5. constrained synthesis (synth/constraints.h, on by default): Adam on
//      the latent sequence (an offset smoothed by the mapper's own
//      low-pass) through the frozen decoder, `iterations` steps,
//      each decoding every window, blending, and taking the gradient of
//      the constraint costs of the blended sequence back to the latent,
//      plus a prior `prior`·mean|z − z_mapper|² that keeps it near the
//      mapper's (Holden 2016 §7 on the whole sequence at once, so windows
//      that share frames agree)
//   6. the hips' horizontal offset passes a low-pass (kHipsJitterSigma);
//      the root channels [66:69] are the requested control exactly and the
//      contacts [69:73] the square waves; integration places the root.
// Deterministic: inference mode throughout. The pipeline is only read (each
// call keeps its own workspaces), so one pipeline serves many threads.
#pragma once
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/control_signal.h"
#include "motion/features.h"
#include "synth/constraints.h"
#include "synth/control_mapper_file.h"
#include "synth/footstep_net.h"
#include "synth/footsteps.h"
#include "synth/gait_phase.h"
#include "synth/latent_lowpass.h"
#include "synth/model_file.h"

namespace strider {

// The working buffers of one synthesis call (the networks hold only weights).
struct SynthesisWork {
  ControlMapper::Work mapper;
  std::vector<std::unique_ptr<Autoencoder::Workspace>> decoders;  // one per decoder window
};

// Buffers a pipeline lends to its calls: a call takes one (or makes one) and
// gives it back, so repeated calls reuse memory the first one touched (a
// 10 s TAE synthesis keeps about 15 MB of caches; touched afresh each call,
// the page faults cost more than the blending). Concurrent calls each get
// their own; the lock guards only the hand-over.
class SynthesisWorkPool {
 public:
  std::unique_ptr<SynthesisWork> take(const Autoencoder& model);
  void give_back(std::unique_ptr<SynthesisWork> work);

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<SynthesisWork>> free_;
};

struct Pipeline {
  std::string name;              // the autoencoder's registry kind ("tae", "convae", ...)
  std::filesystem::path source;  // the mapper file it was loaded from (errors name it); empty when built in memory
  ModelFile autoencoder;
  MapperFile mapper;
  FootstepNet footsteps{FootstepNetConfig{}};
  std::unique_ptr<SynthesisWorkPool> work = std::make_unique<SynthesisWorkPool>();
};

// The mapper's file names its autoencoder; FootstepNet is separate.
Pipeline load_pipeline(const std::filesystem::path& mapper, const std::filesystem::path& footsteps);

// The hips' horizontal offset from the root is 0 in every training frame
// (features put the root at the hips' ground projection), so that channel
// has no variance: normalization leaves it in metres and the loss never
// teaches the decoder to hold it still. What the decoder writes there is a
// slow drift of the whole body (which the refinement's hips terms correct)
// plus ~1.5 mm of frame-to-frame noise, which differentiating the root
// turns into ~11 cm/s of velocity error. A Gaussian of 2 frames removes the
// noise and keeps the gait (2 Hz passes at 0.91). docs/synthesis.md.
constexpr double kHipsJitterSigma = 2;

struct ConstrainOptions {
  bool enabled = true;  // --no-constrain: the raw pipeline
  int iterations = 40;  // --constrain-iterations
  double step = 0.015;  // Adam learning rate on the (normalized) latent
  std::optional<double> prior;  // weight of mean |z − z_mapper|² per latent step; unset: the kind's refinement_prior
  bool smooth = true;   // the update passes the mapper's low-pass (σ latent_sigma)
  ConstraintWeights weights;
};

// The latent prior a refinement of `kind` uses: the option when set, else the
// kind's registry default (ModelKind::refinement_prior).
double refinement_prior(const std::string& kind, const ConstrainOptions& options);

struct SynthesisOptions {
  int window = 240, hop = 180, overlap = 60;  // frames; overlap 0: hard cuts (ablation)
  double extra_latent_sigma = 0;              // frames of Gaussian smoothing on top of the mapper's own (ablation)
  int phase = 0;                              // the window grid starts this many frames before the first frame (seam measurement)
  bool lock_feet = false;                     // motion/foot_lock.h on the result, with its contact channels
  double hips_sigma = kHipsJitterSigma;       // frames of low-pass on the decoded hips offset (step 6; 0: off)
  bool phase_from_control = false;            // gait_phase.h: the control is a replayed capture, so the waves start where its gait says
  GaitPhaseOptions gait_phase;
  PaceScaledSigma latent_pace;                // the mapper's low-pass narrows on runs (latent_lowpass.h; walk_speed 0: off)
  ConstrainOptions constrain;                 // the autoencoder pipelines only (motion matching has no latent)
};

struct Synthesis {
  Features features;                        // 73 per frame; root = the control, pose = the decoder
  FootstepParams footsteps;                 // Γ from FootstepNet
  Contacts contacts;                        // the square waves fed to the mapper
  std::vector<std::pair<int, int>> blends;  // [first, last) frames where two windows mix
  std::vector<int> window_starts;           // in the padded timeline (frame 0 = `phase` frames before the first)
  ConstraintTerms before, after;            // constraint costs of the raw and the refined pose (refinement on)
  double decode_ms = 0, refine_ms = 0;      // one decode of all windows; the whole refinement
};

// control: (N, 3) sideways m/frame, forward m/frame, yaw rad/frame at 60 fps.
// `contacts` (optional, N frames) replaces FootstepNet's square waves.
// FootstepNet's square waves for `control`, starting at the gait phase a
// replayed capture's sway says (options.phase_from_control; gait_phase.h),
// else at 0. Callers set it from where the control came from: eval replays
// captures, `synth` and shots when the script has a replay part.
Contacts footstep_contacts(const FootstepParams& footsteps, const MatrixF& control, const SynthesisOptions& options);

Synthesis synthesize(const Pipeline& pipeline, const MatrixF& control, const SynthesisOptions& options = {},
                     const Contacts* contacts = nullptr);

// A script's signal in feature units (N, 3), and its start pose onto `f`.
MatrixF control_matrix(const ControlSignal& signal);
void place_start(Features& f, const ControlSignal& signal);

// Window starts for `frames` frames (a multiple of `stride`, ≥ window).
std::vector<int> window_starts(int frames, int window, int hop, int stride);

}  // namespace strider
