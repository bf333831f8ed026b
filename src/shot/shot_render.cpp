#include "shot/shot_render.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>
#include <unistd.h>

#include "compose/exr_aovs.h"
#include "compose/picture.h"
#include "compose/strip.h"
#include "compose/video.h"
#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/shot_cameras.h"
#include "shot/shot_scene.h"
#include "shot/shot_sidecar.h"

namespace strider {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A panel: which subjects it shows, where each stands, and its cameras.
struct Panel {
  std::string label;
  std::vector<int> subjects;
  std::vector<glm::vec3> offsets;
  std::vector<Camera> cameras;
  std::string slug;  // folder name for its EXRs
};

std::string slug_of(int index, const std::string& label) {
  char prefix[16];  // room for any int
  std::snprintf(prefix, sizeof prefix, "%02d_", index + 1);
  std::string s = prefix;
  for (char c : label) s += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '_';
  return s;
}

void srgb8_of(const Colour& c, uint8_t out[3]) {
  for (int i = 0; i < 3; ++i) {
    float x = std::clamp(c[i], 0.0f, 1.0f);
    x = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1 / 2.4f) - 0.055f;
    out[i] = uint8_t(std::lround(255 * x));
  }
}

// A label box in the panel's top-left corner: colour swatch and name, one line per subject.
void draw_labels(Picture& pic, const PreparedSubjects& prepared, const std::vector<int>& subjects) {
  const int line = 20, pad = 6;
  int w = 0;
  for (int i : subjects) w = std::max(w, int(prepared.subjects[size_t(i)].spec.label.size()) * 8 + 28);
  const uint8_t bg[3] = {30, 30, 34}, white[3] = {240, 240, 240};
  fill_rect(pic, pad, pad, w, line * int(subjects.size()) + 6, bg);
  for (size_t k = 0; k < subjects.size(); ++k) {
    const SubjectSpec& s = prepared.subjects[size_t(subjects[k])].spec;
    uint8_t sw[3];
    srgb8_of(s.colour, sw);
    int y = pad + 3 + int(k) * line;
    fill_rect(pic, pad + 5, y + 4, 11, 11, sw);
    draw_text(pic, pad + 22, y + 14, s.label, 13, white);
  }
}

std::vector<Panel> make_panels(const ShotSpec& shot, const PreparedSubjects& prepared, int first, int last) {
  std::vector<Panel> panels;
  const float aspect = float(shot.quality.width) / float(shot.quality.height);
  const int n = int(prepared.subjects.size());
  if (shot.layout.mode == LayoutMode::World) {
    // Everyone in one world, side by side to the left of the first subject's starting heading.
    Panel p;
    p.label = "all subjects";
    const float h = float(shot.control.start_heading);
    const glm::vec3 left(std::cos(h), 0, -std::sin(h));
    for (int i = 0; i < n; ++i) {
      p.subjects.push_back(i);
      p.offsets.push_back(left * float(shot.layout.spacing * (i - (n - 1) / 2.0)));
    }
    p.cameras = panel_cameras(prepared, p.subjects, p.offsets, shot.layout.camera, first, last, aspect, shot.layout.orbit_speed);
    p.slug = "00_world";
    panels.push_back(std::move(p));
    return panels;
  }
  for (int i = 0; i < n; ++i) {
    const SubjectSpec& s = prepared.subjects[size_t(i)].spec;
    Panel p;
    p.label = s.label;
    p.subjects = {i};
    p.offsets = {glm::vec3(0.0f)};
    p.cameras = panel_cameras(prepared, p.subjects, p.offsets, s.camera.value_or(shot.layout.camera), first, last, aspect,
                              shot.layout.orbit_speed);
    p.slug = slug_of(i, s.label);
    panels.push_back(std::move(p));
  }
  return panels;
}

}  // namespace

std::vector<int> shot_frames(const ShotSpec& shot, int timeline_frames) {
  const int step = std::max(1, int(std::lround(60.0 / shot.quality.fps)));
  const int first = int(std::lround(shot.start_s * 60));
  int last = shot.end_s < 0 ? timeline_frames - 1 : std::min(timeline_frames - 1, int(std::lround(shot.end_s * 60)) - 1);
  if (first > last)
    fail(Where{shot.file.string(), 0, "shot.start"},
         "starts after the motion ends (" + std::to_string(timeline_frames / 60.0) + " s)");
  std::vector<int> out;
  for (int f = first; f <= last; f += step) out.push_back(f);
  return out;
}

ShotResult render_shot(const ShotSpec& shot, const RenderShotOptions& o) {
  const auto start = Clock::now();
  ShotResult r;
  r.dir = o.out_root / shot.name;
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
  r.panels = int(panels.size());

  RenderSettings settings;
  settings.width = shot.quality.width;
  settings.height = shot.quality.height;
  settings.spp = shot.quality.spp;
  settings.ao_rays = shot.quality.ao_rays;
  const bool rows = shot.layout.mode == LayoutMode::Rows;
  const int W = settings.width, H = settings.height, P = int(panels.size());

  ensure_directory(r.dir);  // after every input has been read: bad input leaves nothing behind
  const bool want_video = !shot.output.video.empty();
  // Video without kept frames: the frames go to a scratch folder, removed afterwards.
  const std::filesystem::path frame_dir =
      shot.output.frames ? r.dir / "frames" : r.dir / (".frames-tmp-" + std::to_string(::getpid()));
  if (shot.output.frames || want_video) ensure_directory(frame_dir);
  std::vector<int> strip_index = evenly_spaced(0, int(frames.size()) - 1, shot.output.strip);

  Progress progress("shot " + shot.name, int64_t(frames.size()) * P, "panels");
  std::future<void> pending;
  std::vector<std::unique_ptr<EmbreeScene>> scenes(panels.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    const int f = frames[k];
    Picture frame_pic(rows ? W : W * P, rows ? H * P : H, 0);
    for (int p = 0; p < P; ++p) {
      const Panel& panel = panels[size_t(p)];
      auto ts = Clock::now();
      double skin = 0;
      SceneDesc desc = panel_scene(prepared, geometry, panel.subjects, panel.offsets, f, &skin);
      // One Embree scene per panel for the whole shot: bodies are refitted, not rebuilt.
      if (scenes[size_t(p)]) scenes[size_t(p)]->update(std::move(desc));
      else scenes[size_t(p)] = std::make_unique<EmbreeScene>(desc);
      const EmbreeScene& scene = *scenes[size_t(p)];
      t.skin += skin;
      t.scene += since(ts) - skin;
      auto tr = Clock::now();
      AovImage aovs;
      Image image = render_image(scene, panel.cameras[size_t(f)], settings, uint32_t(f), nullptr, nullptr,
                                 shot.output.exr ? &aovs : nullptr);
      t.trace += since(tr);
      auto tw = Clock::now();
      char name[48];
      if (shot.output.exr) {
        std::snprintf(name, sizeof name, "frame_%05zu.exr", k);
        ensure_directory(r.dir / "exr" / panel.slug);
        write_exr_aovs(r.dir / "exr" / panel.slug / name, image, aovs);
      }
      Picture pic = to_picture(image, settings.exposure);
      draw_labels(pic, prepared, panel.subjects);
      paste(frame_pic, pic, rows ? 0 : p * W, rows ? p * H : 0);
      t.write += since(tw);
      progress.advance();
    }
    auto tw = Clock::now();
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "t = %.2f s", f / 60.0);
    const uint8_t white[3] = {240, 240, 240}, bg[3] = {30, 30, 34};
    fill_rect(frame_pic, 6, frame_pic.height - 28, 92, 22, bg);
    draw_text(frame_pic, 12, frame_pic.height - 12, time_text, 13, white);
    if (shot.output.frames || want_video) {
      // PNG compression is single-threaded: overlap it with the next frame's tracing.
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05zu.png", k);
      if (pending.valid()) pending.get();
      pending = std::async(std::launch::async, [path = frame_dir / name, pic = std::move(frame_pic)] { write_picture(path, pic); });
    }
    t.write += since(tw);
  }
  if (pending.valid()) pending.get();
  progress.finish();
  if (shot.output.frames) r.outputs.push_back("frames");
  if (shot.output.exr) r.outputs.push_back("exr");

  auto tst = Clock::now();
  // Stills are looked at closely: they get more samples than the frames.
  RenderSettings still = settings;
  still.spp = std::max(8, 4 * settings.spp);
  if (shot.output.strip > 0) {
    std::vector<StripRow> strip_rows;
    for (int p = 0; p < P; ++p) {
      StripRow row;
      row.label = panels[size_t(p)].label;
      const Panel& panel = panels[size_t(p)];
      for (int i : strip_index) {
        const int f = frames[size_t(i)];
        scenes[size_t(p)]->update(panel_scene(prepared, geometry, panel.subjects, panel.offsets, f));
        row.pictures.push_back(to_picture(render_image(*scenes[size_t(p)], panel.cameras[size_t(f)], still, uint32_t(f)),
                                          settings.exposure));
      }
      if (panels[size_t(p)].subjects.size() == 1) srgb8_of(prepared.subjects[size_t(panels[size_t(p)].subjects[0])].spec.colour, row.swatch);
      strip_rows.push_back(std::move(row));
    }
    std::vector<std::string> captions;
    for (int i : strip_index) {
      char c[32];
      std::snprintf(c, sizeof c, "t = %.2f s", frames[size_t(i)] / 60.0);
      captions.push_back(c);
    }
    write_picture(r.dir / "strip.png", make_grid_strip(strip_rows, captions, shot.name + ": " + shot.file.filename().string(),
                                                       std::min(H, 180)));
    r.outputs.push_back("strip.png");
  }
  if (shot.output.sequence > 0) {
    const int s = shot.output.sequence_subject;
    SceneDesc desc = sequence_scene(prepared, geometry, s, frames.front(), frames.back(), shot.output.sequence);
    RenderSettings wide = still;
    wide.width = 2 * W;
    wide.height = W;
    Camera cam = framing_camera(prepared, {s}, {glm::vec3(0.0f)}, frames.front(), frames.back(), 2.0f, 0.0f);
    EmbreeScene scene(desc);
    Picture pic = to_picture(render_image(scene, cam, wide, 7u), settings.exposure);
    draw_labels(pic, prepared, {s});
    write_picture(r.dir / "sequence.png", pic);
    r.outputs.push_back("sequence.png");
  }
  t.stills = since(tst);

  auto tv = Clock::now();
  for (const std::string& format : shot.output.video) {
    std::filesystem::path out = r.dir / (shot.name + "." + format);
    VideoOptions vo;
    vo.fps = 60.0 / std::max(1, int(std::lround(60.0 / shot.quality.fps)));
    vo.gif_width = std::min(shot.output.gif_width, rows ? W : W * P);
    log_info("encoding " + out.string());
    encode_video((frame_dir / "frame_%05d.png").string(), out, vo);
    r.outputs.push_back(out.filename());
  }
  if (!shot.output.frames && want_video) std::filesystem::remove_all(frame_dir);
  t.video = since(tv);
  t.total = since(start);
  r.outputs.push_back("shot.json");
  write_shot_json(r.dir / "shot.json", shot, o.paths, r);
  return r;
}

}  // namespace strider
