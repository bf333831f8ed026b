// One front door to the ways strider turns control into motion, so the CLI,
// the evaluation and the shots treat them alike:
//   a model kind (synth/model_registry.h: "tae", "convae", "ffae")
//            FootstepNet → ControlMapper → that kind's frozen decoder
//   "nn"     motion matching over the training clips (the games baseline),
//            fed the same FootstepNet contacts
// Files, in `models` (docs/models.md): footsteps.safetensors and
// KIND_mapper.safetensors (each mapper names its autoencoder). "nn" reads
// the training subjects' clips from `data`.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "synth/motion_matching.h"
#include "synth/synthesize.h"

namespace strider {

struct SynthesizerPaths {
  std::filesystem::path models = "models", data = "../shared/mocap/cmu";
  DatasetOptions data_options;  // for "nn"
  Split split;                  // "nn" searches the "train" subjects (a dataset description as `data` brings its own)
};

// Every synthesizer kind: the registry's model kinds in its order, then "nn".
std::vector<std::string> synthesizer_kinds();
// "TransformerAE", "ConvAE", ..., "motion matching"; fails naming `where` for an unknown kind.
std::string synthesizer_label(const std::string& kind, const Where& where = {"", 0, "synthesizer.kind"});
// models/KIND_mapper.safetensors: the file a model kind's pipeline starts from.
std::filesystem::path mapper_path(const std::filesystem::path& models, const std::string& kind);

// Foot locking (motion/foot_lock.h) on synthesized features: in world
// space with their own contact channels, then back to root-local, so the
// root stays the request. What SynthesisOptions::lock_feet does last.
void lock_synthesized_feet(Features& features);

class Synthesizer {
 public:
  Synthesizer(const std::string& kind, const SynthesizerPaths& paths);
  const std::string& kind() const { return kind_; }
  std::string label() const { return synthesizer_label(kind_); }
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
