// `strider view`: a clip as a one-subject shot (shot/shot_render.h), drawn as
// a ray-traced skeleton or, with a body, the fitted body:
//   DIR/frames/frame_NNNNN.png, DIR/strip.png, DIR/shot.json
// with progress on stderr. The same render path, cameras and writers as
// `strider render`, so what view shows is what a shot of the clip shows.
#pragma once
#include <filesystem>
#include <string>

#include "motion/load.h"
#include "render/renderer.h"
#include "shot/shot_file.h"

namespace strider {

enum class CameraMode { Follow, Fixed };

struct ViewOptions {
  std::filesystem::path out_dir;  // default: renders/<clip name>
  double fps = 30;                // rendered frame rate (the motion is 60 fps)
  int width = 640, height = 360;
  int spp = 4;
  CameraMode camera = CameraMode::Follow;
  int first = 0, last = -1;  // motion frames (60 fps), inclusive; -1: to the end
  int strip_frames = 8;      // 0: no strip
  bool write_frames = true;
  std::filesystem::path body;  // a body .npz: render the fitted body instead of the skeleton
  bool lock_feet = true;       // with a body: lock planted feet before fitting
  double array_fps = 0;        // the rate of an SMPL parameter file that stores none (load.array_fps)
};

struct ViewResult {
  int frames_written = 0;
  double fit_mean_m = 0, fit_max_m = 0;  // with a body: fitted joints vs the motion's
  bool posed_from_parameters = false;     // with a body and SMPL parameters: no fit
  std::filesystem::path strip;
  double seconds = 0;
};

ViewResult render_view(const JointMotion& motion, const ViewOptions& options);

// The shot view renders (checks the options, naming them as view.*).
ShotSpec view_shot(const JointMotion& motion, const ViewOptions& options);

// The frames view renders: every round(60 / fps)-th motion frame of [first, last].
std::vector<int> view_frames(const JointMotion& motion, const ViewOptions& options);

}  // namespace strider
