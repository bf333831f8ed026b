// strider-bench synth: control script → motion, per synthesizer, median of
// repeated runs, with the stages of the learned pipelines timed apart
// (FootstepNet, ControlMapper, decoder windows, blending) and the ratio to
// the 50 ms target for a 10 s script; the constrained refinement against its
// 1 s target; and the TransformerAE's forward beside ONNX Runtime's on the same
// model (skipped without python3-torch and onnxruntime-node).
#pragma once
#include <string>

namespace strider::bench {

int bench_synth(const std::string& script, const std::string& models, const std::string& data, int repeat, bool with_nn);

}  // namespace strider::bench
