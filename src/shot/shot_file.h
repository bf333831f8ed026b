// A shot file (TOML): a control script plus what to show and what to write.
// The control parts sit at the top level exactly as in a control script
// (docs/control.md), so every control script is also a shot (with default
// subjects), and `strider synth` reads a shot's control unchanged. The shot's
// own keys (docs/shots.md documents each, scenes/demo.toml shows them):
//   control = "script.toml"   control from another file instead of inline
//   [shot]       name, quality, size, spp, ao_rays, fps, start, end
//   [[subject]]  kind, label, colour, show, body, betas, file, lock_feet, constrain, camera
//   [layout]     mode (columns|rows|world), camera (follow|fixed|orbit), spacing, orbit_speed
//   [output]     frames, exr, strip, sequence, sequence_subject, video, gif_width
// Relative paths resolve against the shot file's folder. Errors name the
// file, the line and the key.
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/control_signal.h"
#include "motion/joints.h"
#include "render/scene.h"

namespace strider {

enum class ShowMode { Mesh, Skeleton, Both };
enum class PanelCamera { Follow, Fixed, Orbit };
enum class LayoutMode { Columns, Rows, World };
// The names shot files use for them ("follow", "columns", "mesh", ...).
std::string camera_name(PanelCamera camera);
std::string layout_name(LayoutMode mode);
std::string show_name(ShowMode show);

// A subject's kind: "truth" (a captured clip, by default the replayed one),
// "motion" (any motion file), or a synthesizer (synth/synthesizer.h: a
// registered model kind such as "tae", or "nn").
bool shows_clip(const std::string& kind);  // "truth" or "motion": read from a file, not synthesized
std::vector<std::string> subject_kinds();  // truth, the synthesizers, motion

struct SubjectSpec {
  std::string kind = "tae";
  std::string label;                // panel and strip label
  bool label_given = false;         // false: a motion subject takes its motion's name (an MDM prompt, else the file's stem)
  int sample = 0;                   // truth and motion: which motion of a batch array (MDM's results.npy)
  // Truth and motion .npy arrays (motion/joint_arrays.h): a layout name or a
  // TOML layout file (resolved), the array's rate, up axis and metres per unit
  // ("" / 0: the reader decides).
  std::string layout, up;
  double array_fps = 0, metres_per_unit = 0;
  Colour colour{0.7f, 0.5f, 0.4f};  // linear albedo
  ShowMode show = ShowMode::Mesh;
  std::filesystem::path body;                 // body .npz (default: smpl/strider_neutral.npz)
  std::optional<std::vector<double>> betas;   // fixed shape; default: fitted to the motion's bone lengths
  std::filesystem::path file;                 // truth: the clip (default: the replayed clip); motion: required
  std::shared_ptr<const JointMotion> motion;  // a motion already in memory, used instead of reading `file` (strider view)
  bool lock_feet = true;
  bool lock_feet_given = false;  // the shot file set lock_feet (an SMPL-parameter file keeps its own pose unless it asks)
  bool constrain = true;              // model kinds: constrained latent refinement (synth/synthesize.h)
  std::optional<PanelCamera> camera;  // this panel's camera (default: the layout's)
  int line = 0;                       // where it was declared, for errors
};

struct QualitySettings {
  std::string preset = "preview";  // preview | final
  int width = 640, height = 360;   // per panel
  int spp = 2, ao_rays = 1;
  double fps = 30;
};
// The presets' values; fails naming `where` for an unknown name.
QualitySettings quality_preset(const std::string& name, const std::string& where = "");

struct OutputSettings {
  bool frames = true;                        // frames/frame_NNNNN.png (all panels side by side)
  bool exr = false;                          // exr/PANEL/frame_NNNNN.exr with AOVs
  int strip = 8;                             // columns of strip.png (0: none)
  int sequence = 8;                          // poses in sequence.png (0: none)
  int sequence_subject = 0;                  // which subject (index into subjects)
  std::vector<std::string> video = {"mp4"};  // any of "mp4", "gif"
  int gif_width = 480;
  bool metrics = false;  // metrics.md/.csv/.json: every subject against the first truth subject
};

struct LayoutSettings {
  LayoutMode mode = LayoutMode::Columns;
  PanelCamera camera = PanelCamera::Follow;
  double spacing = 1.5;     // world mode: metres between subjects, to the side of the first one's path
  double orbit_speed = 20;  // orbit camera, degrees per second
};

struct ShotSpec {
  std::filesystem::path file;  // the shot file
  std::string name;            // output folder name (default: the file's stem)
  ControlSignal control;
  std::filesystem::path replay_clip;  // when the control is one replayed clip: the default ground truth
  std::vector<SubjectSpec> subjects;
  QualitySettings quality;
  LayoutSettings layout;
  OutputSettings output;
  double start_s = 0, end_s = -1;             // time range rendered (end -1: the whole motion)
  std::vector<std::filesystem::path> inputs;  // every file read: the shot, scripts, clips (for hashes)
};

// Overrides from the command line, applied after the file (empty: keep).
struct ShotOverrides {
  std::string quality;
  int width = 0, height = 0, spp = 0;
  double fps = 0, seconds = 0;  // seconds > 0: render only the first `seconds` of the range
};

// Reads and validates a shot file. Clips referenced by the control are read
// (replays) through the same loader the shot uses for ground truth.
ShotSpec read_shot(const std::filesystem::path& path, const ShotOverrides& overrides = {});

}  // namespace strider
