// strider-bench footsteps: how well the square waves of the footstep
// parameters regenerate the detected contacts of real clips, per split, and
// which toe shift fits the training subjects best; then where FootstepNet's
// waves start on each clip's replayed control (synth/gait_phase.h): the lag
// measured on the training walks, and the agreement at ω_0 = 0, at the
// control's phase and at the best one, per split.
#pragma once
#include <string>

namespace strider::bench {

int bench_footsteps(const std::string& data_dir, const std::string& footstep_net);

}  // namespace strider::bench
