// One front door to the three ways strider turns control into motion, so the
// CLI, the evaluation and the shots treat them alike:
//   "tae"    FootstepNet → ControlMapper → frozen TransformerAE decoder
//   "convae" the same with the ConvAE decoder (Holden 2016's baseline)
//   "nn"     motion matching over the training clips (the games baseline),
//            fed the same FootstepNet contacts
// Files, in `models` (docs/models.md): footsteps.safetensors,
// tae_mapper.safetensors, convae_mapper.safetensors (each names its
// autoencoder). "nn" reads the training subjects' clips from `data`.
#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "synth/motion_matching.h"
#include "synth/synthesize.h"

namespace strider {

struct SynthesizerPaths {
  std::filesystem::path models = "models", data = "../shared/mocap/cmu";
  DatasetOptions data_options;  // for "nn"
  Split split;                  // "nn" searches the "train" subjects
};

class Synthesizer {
 public:
  Synthesizer(const std::string& kind, const SynthesizerPaths& paths);
  const std::string& kind() const { return kind_; }
  std::string label() const;  // "TransformerAE", "ConvAE", "motion matching"
  // control (N, 3) in feature units; contacts: FootstepNet's unless given.
  // Only reads the loaded networks and database (each call keeps its own
  // workspaces), so one synthesizer serves many threads at once.
  Synthesis synthesize(const MatrixF& control, const SynthesisOptions& options = {}, const Contacts* contacts = nullptr) const;

 private:
  std::string kind_;
  std::unique_ptr<Pipeline> pipeline_;
  std::unique_ptr<MotionMatcher> matcher_;
  FootstepNet footsteps_{FootstepNetConfig{}};
};

}  // namespace strider
