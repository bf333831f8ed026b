// A rendered shot's outputs, each a writer behind one interface, so a new
// format is one writer and one line in make_shot_writers:
//   frames    DIR/frames/frame_NNNNN.png (or a scratch folder the videos read)
//   exr       DIR/exr/NN_label/frame_NNNNN.exr, per panel, beauty + AOVs
//   strip     DIR/strip.png, re-traced at still quality
//   sequence  DIR/sequence.png
//   video     DIR/NAME.mp4 / .gif through ffmpeg, from the frames
//   metrics   DIR/metrics.md, .csv, .json: every subject scored (shot/metrics_table.h)
// render_shot traces the panels, hands each writer every panel and every
// composed frame, then asks each to finish; shot.json is written last.
#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "compose/exr_aovs.h"
#include "compose/picture.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/shot_panels.h"
#include "shot/shot_scene.h"

namespace strider {

// What every writer may read: the prepared shot, its panels and their scenes.
struct ShotCanvas {
  const ShotSpec& shot;
  const PreparedSubjects& prepared;
  const ShotGeometry& geometry;
  const std::vector<Panel>& panels;
  std::vector<std::unique_ptr<EmbreeScene>>& scenes;  // one per panel, kept for the stills (null until first traced)
  const std::vector<int>& frames;                     // the timeline frames rendered
  RenderSettings settings;                            // the frames' settings
  std::filesystem::path dir;                          // OUT_ROOT/NAME
  std::filesystem::path frame_dir;                    // where frame PNGs go (a scratch folder when only videos want them)
};

// Which ShotTimings bucket a writer's time goes to.
enum class WriterStage { Write, Stills, Video };

class ShotWriter {
 public:
  virtual ~ShotWriter() = default;
  virtual WriterStage stage() const { return WriterStage::Write; }
  virtual bool wants_aovs() const { return false; }
  virtual bool wants_frames() const { return false; }  // needs every frame traced (else it only finishes)
  // Output frame `index` (timeline frame `frame`) of panel `panel`, traced.
  virtual void panel(const ShotCanvas&, size_t /*index*/, int /*panel*/, const Image& /*image*/, const AovImage* /*aovs*/) {}
  // Output frame `index`: every panel, labelled, side by side. The frames
  // writer takes the picture (it is the last to see it).
  virtual void frame(const ShotCanvas&, size_t /*index*/, Picture& /*picture*/) {}
  // After the last frame: the outputs written, relative to the shot's folder.
  virtual std::vector<std::filesystem::path> finish(ShotCanvas& canvas) = 0;
};

// The writers the shot's [output] table asks for, in the order they finish.
std::vector<std::unique_ptr<ShotWriter>> make_shot_writers(const ShotSpec& shot);

}  // namespace strider
