#include "synth/synthesizer.h"

#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "motion/foot_lock.h"
#include "synth/training_run.h"

namespace strider {

Synthesizer::Synthesizer(const std::string& kind, const SynthesizerPaths& paths) : kind_(kind) {
  const std::filesystem::path steps = paths.models / "footsteps.safetensors";
  if (kind == "tae" || kind == "convae") {
    pipeline_ = std::make_unique<Pipeline>(load_pipeline(paths.models / (kind + "_mapper.safetensors"), steps));
    if (pipeline_->name != kind)
      fail(Where{(paths.models / (kind + "_mapper.safetensors")).string(), 0, "__metadata__.autoencoder"},
           "names a " + pipeline_->name + " autoencoder, expected " + kind);
  } else if (kind == "nn") {
    footsteps_ = load_footstep_net(steps);
    std::vector<DatasetClip> clips = load_clips(paths.data, paths.data_options);
    std::vector<int> train = clips_with_role(clips, paths.split, "train");
    if (train.empty()) fail(Where{paths.data.string(), 0, "synthesizer.data"}, "no training clips for the motion-matching database");
    matcher_ = std::make_unique<MotionMatcher>(clips, train);
    log_info("motion matching over " + std::to_string(matcher_->frames()) + " frames (" + std::to_string(train.size()) +
             " training clips and their mirrors)");
  } else {
    fail(Where{"", 0, "synthesizer.kind"}, "expected tae, convae or nn, found '" + kind + "'");
  }
}

std::string Synthesizer::label() const { return kind_ == "tae" ? "TransformerAE" : kind_ == "convae" ? "ConvAE" : "motion matching"; }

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
    out.contacts = contacts ? *contacts : square_wave_contacts(out.footsteps, 0.0);
    out.features = matcher_->synthesize(control, out.contacts);
  }
  if (options.lock_feet) {
    // In world space, then back to root-local: the root stays the request.
    JointMotion world = integrate_features(out.features);
    lock_feet(world, feature_contacts(out.features));
    set_local_joints(out.features, world);
  }
  return out;
}

}  // namespace strider
