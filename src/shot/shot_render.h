// `strider render SHOT.toml`: a shot's subjects synthesized or read, fitted
// with bodies, ray-traced panel by panel, and written as
//   DIR/frames/frame_NNNNN.png     every rendered frame, all panels side by side (or stacked)
//   DIR/exr/NN_label/frame_NNNNN.exr  per panel, linear beauty + AOVs (output.exr)
//   DIR/strip.png                  rows = subjects, columns = evenly spaced times
//   DIR/sequence.png               one subject's poses along its path, fading with time
//   DIR/NAME.mp4, DIR/NAME.gif     through ffmpeg
//   DIR/shot.json                  inputs with hashes, versions, settings, timings (written last)
// where DIR is OUT_ROOT/NAME. Progress with an ETA on stderr.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "render/camera.h"
#include "shot/shot_file.h"
#include "shot/shot_subjects.h"

namespace strider {

struct RenderShotOptions {
  std::filesystem::path out_root = "renders";
  std::filesystem::path dir;  // the shot's folder; default OUT_ROOT/NAME
  ShotPaths paths = default_shot_paths();
};

// Seconds per stage, for shot.json, the batch index and the benchmark.
struct ShotTimings {
  double prepare = 0;  // synthesis, clip reading and body fitting
  double skin = 0;     // skinning and normals, every panel of every frame
  double scene = 0;    // Embree scene builds
  double trace = 0;    // ray tracing
  double write = 0;    // compositing and image files
  double stills = 0;   // strip and sequence still
  double video = 0;    // ffmpeg
  double total = 0;
};

struct ShotResult {
  std::filesystem::path dir;
  std::string input_hash;
  int frames = 0, panels = 0;
  ShotTimings timings;
  std::vector<std::filesystem::path> outputs;  // relative to dir
  struct Fit {
    double mean_m = 0, max_m = 0;  // fitted body joints against the motion's (0 without a body)
    bool posed_from_parameters = false;  // no fit: the file's SMPL parameters
  };
  std::vector<Fit> fits;  // per subject
  struct PanelCameras {
    std::string label, slug;     // the panel's label and its EXR folder
    std::vector<Camera> frames;  // the camera of each rendered frame
  };
  std::vector<PanelCameras> cameras;  // per panel, for shot.json
};

ShotResult render_shot(const ShotSpec& shot, const RenderShotOptions& options = {});

// The timeline frames a shot renders: every round(60 / fps)-th frame of its range.
std::vector<int> shot_frames(const ShotSpec& shot, int timeline_frames);

}  // namespace strider
