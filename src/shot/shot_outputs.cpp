#include "shot/shot_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>

#include "compose/strip.h"
#include "compose/video.h"
#include "core/files.h"
#include "core/log.h"
#include "shot/metrics_table.h"
#include "shot/shot_cameras.h"

namespace strider {
namespace {

std::string numbered(const char* pattern, size_t index) {
  char name[48];
  std::snprintf(name, sizeof name, pattern, index);
  return name;
}

// Stills are looked at closely: they get more samples than the frames.
RenderSettings still_settings(const RenderSettings& frames) {
  RenderSettings still = frames;
  still.spp = std::max(8, 4 * frames.spp);
  return still;
}

// Every composed frame as a PNG. PNG compression is single-threaded, so each
// file is written while the next frame traces.
class FramesWriter : public ShotWriter {
 public:
  bool wants_frames() const override { return true; }
  void frame(const ShotCanvas& c, size_t index, Picture& picture) override {
    if (pending_.valid()) pending_.get();
    pending_ = std::async(std::launch::async, [path = c.frame_dir / numbered("frame_%05zu.png", index), pic = std::move(picture)] {
      write_picture(path, pic);
    });
  }
  std::vector<std::filesystem::path> finish(ShotCanvas& c) override {
    if (pending_.valid()) pending_.get();
    if (!c.shot.output.frames) return {};  // a scratch folder for the videos, not an output
    return {"frames"};
  }

 private:
  std::future<void> pending_;
};

// Per panel, the linear beauty and the AOVs as multi-layer EXR.
class ExrWriter : public ShotWriter {
 public:
  bool wants_aovs() const override { return true; }
  bool wants_frames() const override { return true; }
  void panel(const ShotCanvas& c, size_t index, int panel, const Image& image, const AovImage* aovs) override {
    const Panel& p = c.panels[size_t(panel)];
    const std::filesystem::path folder = c.dir / "exr" / p.slug;
    ensure_directory(folder);
    write_exr_aovs(folder / numbered("frame_%05zu.exr", index), image, *aovs, p.cameras[size_t(c.frames[index])]);
  }
  std::vector<std::filesystem::path> finish(ShotCanvas&) override { return {"exr"}; }
};

// Rows = panels, columns = evenly spaced times, re-traced at still quality.
class StripWriter : public ShotWriter {
 public:
  WriterStage stage() const override { return WriterStage::Stills; }
  std::vector<std::filesystem::path> finish(ShotCanvas& c) override {
    const RenderSettings still = still_settings(c.settings);
    const std::vector<int> strip_index = evenly_spaced(0, int(c.frames.size()) - 1, c.shot.output.strip);
    std::vector<StripRow> rows;
    for (size_t p = 0; p < c.panels.size(); ++p) {
      const Panel& panel = c.panels[p];
      StripRow row;
      row.label = panel.label;
      for (int i : strip_index) {
        const int f = c.frames[size_t(i)];
        SceneDesc desc = panel_scene(c.prepared, c.geometry, panel.subjects, panel.offsets, f);
        if (c.scenes[p])
          c.scenes[p]->update(std::move(desc));
        else
          c.scenes[p] = std::make_unique<EmbreeScene>(desc);
        row.pictures.push_back(to_picture(render_image(*c.scenes[p], panel.cameras[size_t(f)], still, uint32_t(f)), c.settings.exposure));
      }
      if (panel.subjects.size() == 1) srgb8_of(c.prepared.subjects[size_t(panel.subjects[0])].spec.colour, row.swatch);
      rows.push_back(std::move(row));
    }
    std::vector<std::string> captions;
    for (int i : strip_index) {
      char caption[32];
      std::snprintf(caption, sizeof caption, "t = %.2f s", c.frames[size_t(i)] / 60.0);
      captions.push_back(caption);
    }
    write_picture(c.dir / "strip.png",
                  make_grid_strip(rows, captions, c.shot.name + ": " + c.shot.file.filename().string(), std::min(c.settings.height, 180)));
    return {"strip.png"};
  }
};

// One subject's poses along its path in one wide still, fading with time.
class SequenceWriter : public ShotWriter {
 public:
  WriterStage stage() const override { return WriterStage::Stills; }
  std::vector<std::filesystem::path> finish(ShotCanvas& c) override {
    const int s = c.shot.output.sequence_subject;
    SceneDesc desc = sequence_scene(c.prepared, c.geometry, s, c.frames.front(), c.frames.back(), c.shot.output.sequence);
    RenderSettings wide = still_settings(c.settings);
    wide.width = 2 * c.settings.width;
    wide.height = c.settings.width;
    Camera cam = framing_camera(c.prepared, {s}, {glm::vec3(0.0f)}, c.frames.front(), c.frames.back(), 2.0f, 0.0f);
    EmbreeScene scene(desc);
    Picture pic = to_picture(render_image(scene, cam, wide, 7u), c.settings.exposure);
    draw_labels(pic, c.prepared, {s});
    write_picture(c.dir / "sequence.png", pic);
    return {"sequence.png"};
  }
};

// The frames through ffmpeg, one file per format; then the scratch frames go.
class VideoWriter : public ShotWriter {
 public:
  WriterStage stage() const override { return WriterStage::Video; }
  std::vector<std::filesystem::path> finish(ShotCanvas& c) override {
    std::vector<std::filesystem::path> written;
    const bool rows = c.shot.layout.mode == LayoutMode::Rows;
    const int width = rows ? c.settings.width : c.settings.width * int(c.panels.size());
    for (const std::string& format : c.shot.output.video) {
      std::filesystem::path out = c.dir / (c.shot.name + "." + format);
      VideoOptions vo;
      vo.fps = 60.0 / std::max(1, int(std::lround(60.0 / c.shot.quality.fps)));
      vo.gif_width = std::min(c.shot.output.gif_width, width);
      log_info("encoding " + out.string());
      encode_video((c.frame_dir / "frame_%05d.png").string(), out, vo);
      written.push_back(out.filename());
    }
    if (!c.shot.output.frames) std::filesystem::remove_all(c.frame_dir);
    return written;
  }
};

// Every subject's whole motion scored as `strider metrics` scores it, against
// the first ground-truth subject when there is one (docs/shots.md).
class MetricsWriter : public ShotWriter {
 public:
  std::vector<std::filesystem::path> finish(ShotCanvas& c) override {
    const SubjectMotion* truth = nullptr;
    for (const SubjectMotion& s : c.prepared.subjects)
      if (!truth && s.spec.kind == "truth") truth = &s;
    Features truth_features;
    if (truth) truth_features = compute_features(truth->motion);
    std::vector<MetricsRow> rows;
    for (const SubjectMotion& s : c.prepared.subjects) {
      if (&s == truth) {
        rows.push_back({"truth: " + s.spec.label, s.spec.file.string(), clip_metrics(truth_features, nullptr)});
        continue;
      }
      rows.push_back({s.spec.label, s.spec.file.string(), clip_metrics(compute_features(s.motion), truth ? &truth_features : nullptr)});
    }
    return write_metrics_tables(c.dir, rows, truth ? truth->spec.file.string() : "", "root");
  }
};

}  // namespace

std::vector<std::unique_ptr<ShotWriter>> make_shot_writers(const ShotSpec& shot) {
  const OutputSettings& o = shot.output;
  std::vector<std::unique_ptr<ShotWriter>> writers;
  if (o.frames || !o.video.empty()) writers.push_back(std::make_unique<FramesWriter>());
  if (o.exr) writers.push_back(std::make_unique<ExrWriter>());
  if (o.strip > 0) writers.push_back(std::make_unique<StripWriter>());
  if (o.sequence > 0) writers.push_back(std::make_unique<SequenceWriter>());
  if (!o.video.empty()) writers.push_back(std::make_unique<VideoWriter>());
  if (o.metrics) writers.push_back(std::make_unique<MetricsWriter>());
  return writers;
}

}  // namespace strider
