#include "motion/replay_control.h"

namespace strider {

ControlSignal control_of_features(const Features& f) {
  ControlSignal s;
  s.fps = f.fps;
  s.start_x = f.start_position.x;
  s.start_z = f.start_position.z;
  s.start_heading = f.start_heading;
  for (int t = 0; t < f.frames(); ++t) {
    const double* r = f.row(t);
    s.frames.push_back(from_feature_units(r[kFeatVelX], r[kFeatVelZ], r[kFeatYaw], f.fps));
  }
  return s;
}

ControlSignal replay_control(const std::filesystem::path& clip, const LoadOptions& options) {
  return control_of_features(compute_features(load_motion(clip, options)));
}

}  // namespace strider
