// The control signal of a mocap clip: its features' root velocities per frame
// (DESIGN.md features [66:69]) in m/s and deg/s, and its start pose, so a
// synthesized motion can be compared with the clip it came from.
#pragma once
#include <filesystem>

#include "control/control_signal.h"
#include "motion/features.h"
#include "motion/load.h"

namespace strider {

ControlSignal control_of_features(const Features& features);
// Loads any clip the readers take (60 fps) and returns its control.
ControlSignal replay_control(const std::filesystem::path& clip, const LoadOptions& options = {});

}  // namespace strider
