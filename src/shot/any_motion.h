// Any motion a user can name: what the clip readers take (.amc, .bvh,
// strider's motion .npz) or an AMASS .npz, whose joints come from posing
// strider's default body (docs/body.md). Shots and the CLI share it.
#pragma once
#include <filesystem>

#include "motion/load.h"

namespace strider {

JointMotion load_any_motion(const std::filesystem::path& path, const LoadOptions& options = {});

}  // namespace strider
