// shot.json, the sidecar of every rendered shot: the inputs with their
// SHA-256, the versions of strider and its libraries, the effective
// settings, the outputs and the timings. Its `input_hash` (one SHA-256 over
// the version, the settings and every input's hash) is what `strider batch`
// compares to skip shots that are up to date. The motion-matching baseline's
// clip folder enters by its listing (names and sizes), not its bytes.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "shot/shot_render.h"

namespace strider {

// Model files the shot's subjects read (footsteps, mappers, autoencoders).
std::vector<std::filesystem::path> shot_model_files(const ShotSpec& shot, const ShotPaths& paths);

std::string shot_input_hash(const ShotSpec& shot, const ShotPaths& paths);

void write_shot_json(const std::filesystem::path& path, const ShotSpec& shot, const ShotPaths& paths,
                     const ShotResult& result);

// The input_hash recorded in DIR/shot.json, or empty when there is none (or it does not parse).
std::string recorded_input_hash(const std::filesystem::path& shot_json);

}  // namespace strider
