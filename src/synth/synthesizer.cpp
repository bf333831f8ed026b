#include "synth/synthesizer.h"

#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "motion/foot_lock.h"
#include "synth/dataset_sources.h"
#include "synth/model_registry.h"
#include "synth/training_run.h"

namespace strider {

std::vector<std::string> synthesizer_kinds() {
  std::vector<std::string> kinds = model_kind_names();
  kinds.push_back("nn");
  return kinds;
}

std::string synthesizer_label(const std::string& kind, const Where& where) {
  if (kind == "nn") return "motion matching";
  if (const ModelKind* k = find_model_kind(kind)) return k->label;
  std::string names;
  for (const std::string& k : synthesizer_kinds()) names += (names.empty() ? "" : ", ") + k;
  fail(where, "expected one of " + names + ", found '" + kind + "'");
}

std::filesystem::path mapper_path(const std::filesystem::path& models, const std::string& kind) {
  return models / (kind + "_mapper.safetensors");
}

Synthesizer::Synthesizer(const std::string& kind, const SynthesizerPaths& paths) : kind_(kind) {
  synthesizer_label(kind);  // an unknown kind fails here, naming the kinds there are
  const std::filesystem::path steps = paths.models / "footsteps.safetensors";
  if (kind == "nn") {
    footsteps_ = load_footstep_net(steps);
    std::vector<DatasetClip> clips = load_clips(paths.data, paths.data_options);
    // A dataset description names its own split; a folder takes the caller's.
    const Split split = is_dataset_description(paths.data) ? split_of(read_dataset_description(paths.data)) : paths.split;
    std::vector<int> train = clips_with_role(clips, split, "train");
    if (train.empty()) fail(Where{paths.data.string(), 0, "synthesizer.data"}, "no training clips for the motion-matching database");
    matcher_ = std::make_unique<MotionMatcher>(clips, train);
    log_info("motion matching over " + std::to_string(matcher_->frames()) + " frames (" + std::to_string(train.size()) +
             " training clips and their mirrors)");
    return;
  }
  const std::filesystem::path mapper = mapper_path(paths.models, kind);
  pipeline_ = std::make_unique<Pipeline>(load_pipeline(mapper, steps));
  if (pipeline_->name != kind)
    fail(Where{mapper.string(), 0, "__metadata__.autoencoder"}, "names a " + pipeline_->name + " autoencoder, expected " + kind);
}

Synthesis Synthesizer::synthesize(const MatrixF& requested, const SynthesisOptions& options, const Contacts* contacts) const {
  // A non-finite request cannot place a root: it becomes standing still, said once.
  MatrixF control = requested;
  long bad = 0;
  for (Eigen::Index i = 0; i < control.size(); ++i)
    if (!std::isfinite(control.data()[i])) control.data()[i] = 0.f, ++bad;
  if (bad) log_warn("control has " + std::to_string(bad) + " non-finite values; synthesized as 0 (standing still)");
  Synthesis out;
  if (pipeline_) {
    out = strider::synthesize(*pipeline_, control, options, contacts);
  } else {
    out.footsteps = footsteps_.predict(control);
    out.contacts = contacts ? *contacts : footstep_contacts(out.footsteps, control, options);
    out.features = matcher_->synthesize(control, out.contacts);
  }
  if (options.lock_feet) lock_synthesized_feet(out.features);
  return out;
}

void lock_synthesized_feet(Features& features) {
  JointMotion world = integrate_features(features);
  lock_feet(world, feature_contacts(features));
  set_local_joints(features, world);
}

}  // namespace strider
