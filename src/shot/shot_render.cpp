#include "shot/shot_render.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>

#include "compose/picture.h"
#include "compose/video.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/text.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/shot_cameras.h"
#include "shot/shot_outputs.h"
#include "shot/shot_panels.h"
#include "shot/shot_scene.h"
#include "shot/shot_sidecar.h"

namespace strider {
namespace {

using Clock = std::chrono::steady_clock;

// Where frames go when only the videos want them; removed after encoding and
// at the start of the next run (a killed run's leftovers).
constexpr const char* kScratchFrames = ".frames-tmp";

// An earlier run into the same folder may have written more frames, or
// outputs this run does not: they go, so the folder holds this run alone.
void remove_stale_outputs(const std::filesystem::path& dir, const ShotSpec& shot, const ShotResult& r) {
  auto written = [&](const std::string& name) { return std::find(r.outputs.begin(), r.outputs.end(), name) != r.outputs.end(); };
  std::error_code ec;
  for (const std::string& name : std::vector<std::string>{"strip.png", "sequence.png", shot.name + ".mp4", shot.name + ".gif"})
    if (!written(name)) std::filesystem::remove(dir / name, ec);
  // Numbered files past this run's count, in frames/ and every exr/ panel folder.
  auto prune = [&](const std::filesystem::path& folder, const char* ext) {
    for (auto it = std::filesystem::directory_iterator(folder, ec); !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
      const std::string n = it->path().filename().string();
      int index = -1;
      if (n.rfind("frame_", 0) == 0 && it->path().extension() == ext) index = std::atoi(n.c_str() + 6);
      if (index >= r.frames) std::filesystem::remove(it->path(), ec);
    }
  };
  if (!written("frames"))
    std::filesystem::remove_all(dir / "frames", ec);
  else
    prune(dir / "frames", ".png");
  if (!written("exr")) {
    std::filesystem::remove_all(dir / "exr", ec);
  } else {
    for (auto it = std::filesystem::directory_iterator(dir / "exr", ec); !ec && it != std::filesystem::directory_iterator();
         it.increment(ec))
      if (it->is_directory(ec)) prune(it->path(), ".exr");
  }
}
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

std::vector<int> shot_frames(const ShotSpec& shot, int timeline_frames) {
  const int step = std::max(1, int(std::lround(60.0 / shot.quality.fps)));
  const double start_frame = std::round(shot.start_s * 60);
  if (start_frame > timeline_frames - 1)
    fail(Where{shot.file.string(), 0, "shot.start"},
         "starts after the motion ends (" + format_number(timeline_frames / 60.0, "%.2f") + " s)");
  const int first = int(start_frame);
  // In doubles until clamped: an end of 1e9 s is past the motion, not an int that wrapped around.
  int last = shot.end_s < 0 ? timeline_frames - 1 : int(std::min(double(timeline_frames - 1), std::round(shot.end_s * 60) - 1));
  if (first > last)
    fail(Where{shot.file.string(), 0, "shot.start"}, "starts after the motion ends (" + std::to_string(timeline_frames / 60.0) + " s)");
  std::vector<int> out;
  for (int f = first; f <= last; f += step) out.push_back(f);
  return out;
}

ShotResult render_shot(const ShotSpec& shot, const RenderShotOptions& o) {
  const auto start = Clock::now();
  ShotResult r;
  r.dir = o.dir.empty() ? o.out_root / shot.name : o.dir;
  if (!shot.output.video.empty() && find_ffmpeg().empty())
    fail(Where{shot.file.string(), 0, "output.video"},
         "ffmpeg is not on PATH (Debian: apt-get install ffmpeg); install it or set video = []");
  r.input_hash = shot_input_hash(shot, o.paths);
  ShotTimings& t = r.timings;

  auto t0 = Clock::now();
  PreparedSubjects prepared = prepare_subjects(shot, o.paths);
  ShotGeometry geometry = shot_geometry(shot, prepared);
  const std::vector<int> frames = shot_frames(shot, prepared.frames);
  std::vector<Panel> panels = make_panels(shot, prepared, frames.front(), frames.back());
  t.prepare = since(t0);
  r.frames = int(frames.size());
  for (const SubjectMotion& s : prepared.subjects) r.fits.push_back({s.fit.mean_error_m, s.fit.max_error_m, s.posed_from_parameters});
  r.panels = int(panels.size());
  for (const Panel& p : panels) {
    ShotResult::PanelCameras c{p.label, p.slug, {}};
    for (int f : frames) c.frames.push_back(p.cameras[size_t(f)]);
    r.cameras.push_back(std::move(c));
  }

  RenderSettings settings;
  settings.width = shot.quality.width;
  settings.height = shot.quality.height;
  settings.spp = shot.quality.spp;
  settings.ao_rays = shot.quality.ao_rays;
  const bool rows = shot.layout.mode == LayoutMode::Rows;
  const int W = settings.width, H = settings.height, P = int(panels.size());

  ensure_directory(r.dir);  // after every input has been read: bad input leaves nothing behind
  // A folder with shot.json is finished: not while this run writes into it.
  // A killed run's scratch frames go now.
  std::filesystem::remove(r.dir / "shot.json");
  std::filesystem::remove_all(r.dir / kScratchFrames);
  remove_stale_temporaries(r.dir);  // a killed run's half-written files (".name.tmp-PID-N.ext")
  std::vector<std::unique_ptr<ShotWriter>> writers = make_shot_writers(shot);
  std::vector<std::unique_ptr<EmbreeScene>> scenes(panels.size());
  // Video without kept frames: the frames go to a scratch folder, removed afterwards.
  ShotCanvas canvas{
      shot, prepared, geometry, panels, scenes, frames, settings, r.dir, shot.output.frames ? r.dir / "frames" : r.dir / kScratchFrames};
  if (shot.output.frames || !shot.output.video.empty()) ensure_directory(canvas.frame_dir);
  const bool aovs_wanted = std::any_of(writers.begin(), writers.end(), [](auto& w) { return w->wants_aovs(); });
  // Only stills wanted (a strip, a sequence): they trace their own frames.
  const bool trace_frames = std::any_of(writers.begin(), writers.end(), [](auto& w) { return w->wants_frames(); });

  std::optional<Progress> progress;
  if (trace_frames) progress.emplace("shot " + shot.name, int64_t(frames.size()) * P, "panels");
  for (size_t k = 0; trace_frames && k < frames.size(); ++k) {
    const int f = frames[k];
    Picture frame_pic(rows ? W : W * P, rows ? H * P : H, 0);
    for (int p = 0; p < P; ++p) {
      const Panel& panel = panels[size_t(p)];
      auto ts = Clock::now();
      double skin = 0;
      SceneDesc desc = panel_scene(prepared, geometry, panel.subjects, panel.offsets, f, &skin);
      // One Embree scene per panel for the whole shot: bodies are refitted, not rebuilt.
      if (scenes[size_t(p)])
        scenes[size_t(p)]->update(std::move(desc));
      else
        scenes[size_t(p)] = std::make_unique<EmbreeScene>(desc);
      const EmbreeScene& scene = *scenes[size_t(p)];
      t.skin += skin;
      t.scene += since(ts) - skin;
      auto tr = Clock::now();
      AovImage aovs;
      Image image = render_image(scene, panel.cameras[size_t(f)], settings, uint32_t(f), nullptr, nullptr, aovs_wanted ? &aovs : nullptr);
      t.trace += since(tr);
      auto tw = Clock::now();
      for (auto& w : writers) w->panel(canvas, k, p, image, aovs_wanted ? &aovs : nullptr);
      Picture pic = to_picture(image, settings.exposure);
      draw_labels(pic, prepared, panel.subjects);
      paste(frame_pic, pic, rows ? 0 : p * W, rows ? p * H : 0);
      t.write += since(tw);
      progress->advance();
    }
    auto tw = Clock::now();
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "t = %.2f s", f / 60.0);
    const uint8_t white[3] = {240, 240, 240}, bg[3] = {30, 30, 34};
    fill_rect(frame_pic, 6, frame_pic.height - 28, 92, 22, bg);
    draw_text(frame_pic, 12, frame_pic.height - 12, time_text, 13, white);
    for (auto& w : writers) w->frame(canvas, k, frame_pic);
    t.write += since(tw);
  }
  if (progress) progress->finish();
  for (auto& w : writers) {
    auto tw = Clock::now();
    for (auto& out : w->finish(canvas)) r.outputs.push_back(out);
    (w->stage() == WriterStage::Stills ? t.stills : w->stage() == WriterStage::Video ? t.video : t.write) += since(tw);
  }
  remove_stale_outputs(r.dir, shot, r);
  t.total = since(start);
  r.outputs.push_back("shot.json");
  write_shot_json(r.dir / "shot.json", shot, o.paths, r);
  return r;
}

}  // namespace strider
