#include "shot/view.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "body/amass.h"
#include "core/error.h"
#include "motion/features.h"
#include "motion/replay_control.h"
#include "shot/shot_render.h"

namespace strider {

std::vector<int> view_frames(const JointMotion& m, const ViewOptions& o) {
  int last = o.last < 0 ? m.frames() - 1 : o.last;
  if (last < o.first && o.first < m.frames() && last >= 0)
    fail({m.source, 0, "view.frames"},
         "range " + std::to_string(o.first) + ":" + std::to_string(last) + " is reversed (expected A:B with A <= B)");
  if (o.first < 0 || o.first >= m.frames() || last >= m.frames() || last < o.first)
    fail({m.source, 0, "view.frames"}, "range " + std::to_string(o.first) + ":" + std::to_string(last) +
                                           " is outside the clip's frames 0:" + std::to_string(m.frames() - 1));
  if (!(o.fps > 0 && o.fps <= m.fps)) fail({"", 0, "view.fps"}, "expected a rate in (0, " + std::to_string(int(m.fps)) + "]");
  int step = std::max(1, int(std::lround(m.fps / o.fps)));
  std::vector<int> out;
  for (int f = o.first; f <= last; f += step) out.push_back(f);
  return out;
}

ShotSpec view_shot(const JointMotion& m, const ViewOptions& o) {
  const std::vector<int> frames = view_frames(m, o);
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    fail({"", 0, "view.size"}, "expected a size between 16x16 and 8192x8192");
  if (o.spp < 1 || o.spp > 4096) fail({"", 0, "view.spp"}, "expected 1 to 4096 samples per pixel");
  ShotSpec shot;
  shot.file = m.source;
  shot.name = m.name;
  // The clip's own control, as a shot replaying it has: its path is drawn light on the ground.
  if (m.frames() >= 2) shot.control = control_of_features(compute_features(m));
  SubjectSpec s;
  s.kind = "motion";
  s.label = m.name;
  s.colour = {0.62f, 0.5f, 0.42f};
  s.file = m.source;
  // With a body, SMPL parameters pose it themselves (their own pose, and
  // shape on their own family's body), so the shot reads the file again;
  // anything else is the clip's joints, fitted.
  if (o.body.empty() || !is_amass_npz(m.source)) s.motion = std::make_shared<const JointMotion>(m);
  s.array_fps = o.array_fps;
  s.show = o.body.empty() ? ShowMode::Skeleton : ShowMode::Mesh;
  if (!o.body.empty()) s.body = o.body;
  s.lock_feet = !o.body.empty() && o.lock_feet;  // feet are locked for the body fit; a skeleton shows the joints as they are
  shot.subjects = {s};
  shot.quality.preset = "view";
  shot.quality.width = o.width;
  shot.quality.height = o.height;
  shot.quality.spp = o.spp;
  shot.quality.ao_rays = 1;
  shot.quality.fps = o.fps;
  shot.layout.mode = LayoutMode::Columns;
  shot.layout.camera = o.camera == CameraMode::Fixed ? PanelCamera::Fixed : PanelCamera::Follow;
  shot.start_s = frames.front() / m.fps;
  shot.end_s = o.last < 0 ? -1 : (o.last + 1) / m.fps;  // -1: to the clip's end, as a shot says it
  shot.output.frames = o.write_frames;
  shot.output.exr = false;
  shot.output.strip = o.strip_frames;
  shot.output.sequence = 0;
  shot.output.video.clear();
  std::error_code ec;
  if (std::filesystem::is_regular_file(m.source, ec)) shot.inputs.push_back(m.source);
  return shot;
}

ViewResult render_view(const JointMotion& m, const ViewOptions& o) {
  auto start = std::chrono::steady_clock::now();
  ShotSpec shot = view_shot(m, o);
  RenderShotOptions ro;
  ro.dir = o.out_dir.empty() ? std::filesystem::path("renders") / m.name : o.out_dir;
  ShotResult r = render_shot(shot, ro);
  ViewResult result;
  result.frames_written = o.write_frames ? r.frames : 0;
  result.fit_mean_m = r.fits.at(0).mean_m;
  result.fit_max_m = r.fits.at(0).max_m;
  result.posed_from_parameters = r.fits.at(0).posed_from_parameters;
  result.strip = o.strip_frames > 0 ? r.dir / "strip.png" : std::filesystem::path();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace strider
