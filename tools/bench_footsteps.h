// strider-bench footsteps: how well the square waves of the footstep
// parameters regenerate the detected contacts of real clips, per split, and
// which toe shift fits the training subjects best.
#pragma once
#include <string>

namespace strider::bench {

int bench_footsteps(const std::string& data_dir);

}  // namespace strider::bench
