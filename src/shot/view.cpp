#include "shot/view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "body/fit.h"
#include "compose/picture.h"
#include "compose/strip.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "motion/contacts.h"
#include "motion/foot_lock.h"
#include "shot/body_scene.h"
#include "shot/skeleton_scene.h"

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

ViewResult render_view(const JointMotion& m, const ViewOptions& o) {
  auto start = std::chrono::steady_clock::now();
  std::vector<int> frames = view_frames(m, o);
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    fail({"", 0, "view.size"}, "expected a size between 16x16 and 8192x8192");
  if (o.spp < 1 || o.spp > 4096) fail({"", 0, "view.spp"}, "expected 1 to 4096 samples per pixel");
  std::filesystem::path dir = o.out_dir.empty() ? std::filesystem::path("renders") / m.name : o.out_dir;

  RenderSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.spp = o.spp;
  auto contacts = detect_contacts(m);
  std::vector<glm::vec3> path = ground_path(m);

  std::vector<Camera> cameras;
  if (o.camera == CameraMode::Follow) {
    std::vector<glm::vec3> targets;
    for (int f = 0; f < m.frames(); ++f) targets.emplace_back(float(m.at(f, kHips).x), 0.9f, float(m.at(f, kHips).z));
    cameras = follow_cameras(targets, m.fps);
  } else {
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (int f : frames)
      for (int j = 0; j < kJoints; ++j) {
        glm::vec3 p(float(m.at(f, j).x), float(m.at(f, j).y), float(m.at(f, j).z));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    lo.y = 0;
    cameras.assign(size_t(m.frames()), frame_box(lo, hi, float(o.width) / float(o.height)));
  }

  // With a body: lock the feet, fit shape and poses once, skin per frame.
  BodyModel body;
  BodyFit fit;
  BodyShape shape;
  ViewResult result;
  if (!o.body.empty()) {
    body = read_body_npz(o.body);
    JointMotion targets = m;
    if (o.lock_feet) lock_feet(targets, contacts);
    fit = fit_body(body, targets);
    shape = shape_body(body, fit.betas);
    result.fit_mean_m = fit.mean_error_m;
    result.fit_max_m = fit.max_error_m;
  }

  ensure_directory(dir);  // after every input has been read: bad input leaves nothing behind
  std::vector<int> strip_index = evenly_spaced(0, int(frames.size()) - 1, o.strip_frames);
  std::vector<StripPanel> panels;
  auto in_strip = [&](size_t i) { return std::find(strip_index.begin(), strip_index.end(), int(i)) != strip_index.end(); };
  std::unique_ptr<EmbreeScene> scene;
  Progress progress("rendering " + m.name, int64_t(o.write_frames ? frames.size() : strip_index.size()), "frames");
  for (size_t i = 0; i < frames.size(); ++i) {
    if (!o.write_frames && !in_strip(i)) continue;  // --strip-only renders just the strip's frames
    int f = frames[i];
    SceneDesc desc = skeleton_frame_scene(m, f, contacts[size_t(f)], path);
    if (!o.body.empty()) {
      desc.spheres.clear();
      desc.capsules.clear();
      PosedBody posed;
      pose_body(body, shape, fit.poses[size_t(f)], posed);
      desc.meshes.push_back(body_mesh(body, posed, Colour(0.62f, 0.5f, 0.42f)));
    }
    // One scene for the whole clip: a body is refitted frame to frame, not rebuilt.
    if (scene)
      scene->update(std::move(desc));
    else
      scene = std::make_unique<EmbreeScene>(desc);
    Picture pic = to_picture(render_image(*scene, cameras[size_t(f)], settings, uint32_t(f)));
    if (o.write_frames) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", i);
      write_picture(dir / name, pic);
      ++result.frames_written;
    }
    if (in_strip(i)) {
      char caption[32];
      std::snprintf(caption, sizeof caption, "t = %.2f s", f / m.fps);
      panels.push_back({std::move(pic), caption});
    }
    progress.advance();
  }
  progress.finish();
  result.strip = dir / "strip.png";
  write_picture(result.strip,
                make_strip(panels, m.name + "  (" + std::to_string(m.frames()) + " frames at " + std::to_string(int(m.fps)) + " fps)",
                           std::min(o.height, 240)));
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace strider
