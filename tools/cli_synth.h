// The `synth` subcommand: control script → motion (.npz or .bvh).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "synth/synthesize.h"

namespace strider::cli {

std::function<bool()> add_synth_command(CLI::App& app);
// --no-constrain and --constrain-iterations, shared by synth and eval.
void add_constrain_options(CLI::App* command, ConstrainOptions& options);
void add_latent_pace_options(CLI::App* command, PaceScaledSigma& options);
void add_gait_phase_option(CLI::App* command, bool& from_control);
// One line: the refinement's time and each constraint cost before → after.
std::string describe_refinement(const Synthesis& synthesis, const ConstrainOptions& options);

}  // namespace strider::cli
