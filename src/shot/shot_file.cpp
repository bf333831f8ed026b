#include "shot/shot_file.h"

#include <algorithm>
#include <cmath>

#include "body/body_model.h"
#include "control/script.h"
#include "core/error.h"
#include "core/files.h"
#include "core/toml_fields.h"
#include "motion/features.h"
#include "motion/joint_layouts.h"
#include "motion/replay_control.h"
#include "shot/any_motion.h"
#include "synth/model_registry.h"
#include "synth/synthesizer.h"

namespace strider {
namespace {

using Ctx = TomlFields;

// The one table of each setting's names: the parser reads them, shot.json writes them.
const std::vector<std::pair<const char*, PanelCamera>> kCameraNames = {
    {"follow", PanelCamera::Follow}, {"fixed", PanelCamera::Fixed}, {"orbit", PanelCamera::Orbit}};
const std::vector<std::pair<const char*, LayoutMode>> kLayoutNames = {
    {"columns", LayoutMode::Columns}, {"rows", LayoutMode::Rows}, {"world", LayoutMode::World}};
const std::vector<std::pair<const char*, ShowMode>> kShowNames = {
    {"mesh", ShowMode::Mesh}, {"skeleton", ShowMode::Skeleton}, {"both", ShowMode::Both}};

template <typename E>
std::string name_in(const std::vector<std::pair<const char*, E>>& names, E e) {
  for (auto& [name, value] : names)
    if (value == e) return name;
  return "?";
}

// One of `choices`, by name.
template <typename E>
E choice(const Ctx& c, const toml::table& t, const std::string& part, const char* key, E fallback,
         const std::vector<std::pair<const char*, E>>& choices) {
  const toml::node* n = t.get(key);
  if (!n) return fallback;
  auto s = n->value_exact<std::string>();
  std::string list;
  for (auto& [name, e] : choices) {
    if (s && *s == name) return e;
    list += std::string(list.empty() ? "" : ", ") + name;
  }
  c.error(*n, part + "." + key, "expected one of: " + list + (s ? ", found '" + *s + "'" : ""));
}

// "#rrggbb" (sRGB, as colour pickers give it) or [r, g, b] in [0, 1] (linear albedo).
Colour colour_of(const Ctx& c, const toml::node& n, const std::string& key) {
  if (auto s = n.value_exact<std::string>()) {
    unsigned r, g, b;
    if (s->size() != 7 || (*s)[0] != '#' || std::sscanf(s->c_str() + 1, "%2x%2x%2x", &r, &g, &b) != 3)
      c.error(n, key, "expected \"#rrggbb\" or [r, g, b] in [0, 1], found '" + *s + "'");
    auto lin = [](unsigned v) {
      float x = float(v) / 255.0f;
      return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
    };
    return Colour(lin(r), lin(g), lin(b));
  }
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) c.error(n, key, "expected \"#rrggbb\" or [r, g, b] in [0, 1]");
  Colour out;
  for (int i = 0; i < 3; ++i) {
    auto v = (*a)[size_t(i)].value<double>();
    if (!v || !(*v >= 0 && *v <= 1)) c.error(n, key, "expected [r, g, b] with each in [0, 1]");  // NaN too
    out[i] = float(*v);
  }
  return out;
}

}  // namespace

bool shows_clip(const std::string& kind) { return kind == "truth" || kind == "motion"; }

std::vector<std::string> subject_kinds() {
  std::vector<std::string> kinds = {"truth"};
  for (const std::string& k : synthesizer_kinds()) kinds.push_back(k);
  kinds.push_back("motion");
  return kinds;
}

namespace {

// A subject's default label and colour: its synthesizer's, or the clip's.
SubjectSpec default_subject(const std::string& kind) {
  SubjectSpec s;
  s.kind = kind;
  if (kind == "truth") {
    s.label = "ground truth", s.colour = {0.55f, 0.58f, 0.62f};
  } else if (kind == "motion") {
    s.label = "motion", s.colour = {0.22f, 0.50f, 0.70f};
  } else if (kind == "nn") {
    s.label = synthesizer_label(kind), s.colour = {0.50f, 0.36f, 0.70f};
  } else {
    const ModelKind& m = *find_model_kind(kind);
    s.label = m.label, s.colour = {m.colour[0], m.colour[1], m.colour[2]};
  }
  s.body = default_body_path();
  return s;
}

SubjectSpec read_subject(const Ctx& c, const toml::table& t, const std::string& part) {
  c.check_keys(t, part, {"kind", "label", "colour", "color", "show", "body", "betas", "file", "sample", "layout", "array_fps", "up",
                            "units", "lock_feet", "constrain", "camera"});
  const std::vector<std::string> names = subject_kinds();
  std::string list;
  for (const std::string& k : names) list += (list.empty() ? "" : ", ") + k;
  if (!t.get("kind")) c.error(t, part + ".kind", "missing (required): one of " + list);
  std::vector<std::pair<const char*, std::string>> kinds;
  for (const std::string& k : names) kinds.push_back({k.c_str(), k});
  SubjectSpec s = default_subject(choice(c, t, part, "kind", std::string("tae"), kinds));
  s.line = c.line(t);
  s.label_given = t.get("label") != nullptr;
  s.label = c.text(t, part, "label", s.label);
  // A label is drawn into every frame and written to index.csv and shot.json.
  if (std::any_of(s.label.begin(), s.label.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; }))
    c.error(*t.get("label"), part + ".label", "expected printable text (no control characters)");
  for (const char* key : {"colour", "color"})
    if (const toml::node* n = t.get(key)) s.colour = colour_of(c, *n, part + "." + key);
  s.show = choice(c, t, part, "show", ShowMode::Mesh, kShowNames);
  if (t.get("body")) {
    s.body = c.resolve(c.text(t, part, "body", ""));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s.body, ec)) c.error(*t.get("body"), part + ".body", "no such body file: " + s.body.string());
  }
  if (const toml::node* n = t.get("betas")) {
    const toml::array* a = n->as_array();
    if (!a || a->empty() || a->size() > 300) c.error(*n, part + ".betas", "expected a list of numbers (shape coefficients)");
    std::vector<double> betas;
    for (auto& v : *a) {
      auto x = v.value<double>();
      if (!x || !std::isfinite(*x) || std::abs(*x) > 10) c.error(*n, part + ".betas", "expected numbers in [-10, 10]");
      betas.push_back(*x);
    }
    s.betas = betas;
  }
  if (t.get("file")) {
    s.file = c.resolve(c.text(t, part, "file", ""));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s.file, ec)) c.error(*t.get("file"), part + ".file", "no such motion file: " + s.file.string());
  }
  if (s.kind == "motion" && s.file.empty()) c.error(t, part + ".file", "missing: a motion subject needs a file");
  if (t.get("sample")) {
    if (!shows_clip(s.kind)) c.error(*t.get("sample"), part + ".sample", "only truth and motion subjects read a file's samples");
    s.sample = c.integer(t, part, "sample", 0, 0, 1000000);
  }
  // How a joint array reads (docs/bring-your-own.md): the keys of the CLI's --layout, --array-fps, --up, --units.
  for (const char* key : {"layout", "array_fps", "up", "units"})
    if (t.get(key) && !shows_clip(s.kind)) c.error(*t.get(key), part + "." + key, "only truth and motion subjects read joint arrays");
  if (t.get("layout")) {
    s.layout = c.text(t, part, "layout", "");
    if (is_joint_layout_file(s.layout)) {
      s.layout = c.resolve(s.layout).string();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(s.layout, ec)) c.error(*t.get("layout"), part + ".layout", "no such layout file: " + s.layout);
    } else if (!find_joint_layout(s.layout)) {
      c.error(*t.get("layout"), part + ".layout", "unknown joint layout '" + s.layout + "' (expected " + joint_layout_list() + ", or a .toml file)");
    }
  }
  s.array_fps = c.number(t, part, "array_fps", 0, 1e-3, 1000);
  if (t.get("up")) {
    s.up = c.text(t, part, "up", "");
    if (s.up != "y" && s.up != "z") c.error(*t.get("up"), part + ".up", "expected \"y\" or \"z\"");
  }
  s.metres_per_unit = c.number(t, part, "units", 0, 1e-6, 1000);
  s.lock_feet = c.boolean(t, part, "lock_feet", true);
  s.lock_feet_given = t.get("lock_feet") != nullptr;
  s.constrain = c.boolean(t, part, "constrain", true);
  if (t.get("camera")) s.camera = choice(c, t, part, "camera", PanelCamera::Follow, kCameraNames);
  return s;
}

}  // namespace

QualitySettings quality_preset(const std::string& name, const std::string& where) {
  QualitySettings q;
  q.preset = name;
  if (name == "preview") {
    q.width = 640, q.height = 360, q.spp = 2, q.ao_rays = 1;
  } else if (name == "final") {
    q.width = 1280, q.height = 720, q.spp = 16, q.ao_rays = 1;
  } else {
    fail(Where{where, 0, "quality"}, "expected preview or final, found '" + name + "'");
  }
  return q;
}

ShotSpec read_shot(const std::filesystem::path& path, const ShotOverrides& ov) {
  ShotSpec shot;
  shot.file = path;
  shot.inputs.push_back(path);
  const std::string text_in = read_file(path);
  toml::table t = parse_toml(text_in, path.string());
  Ctx c{path.string(), path.parent_path()};

  // Control: inline parts, or `control = "script.toml"`. Replays are read
  // with the same loader as ground truth, and remembered as the default truth.
  int replays = 0;
  ReplayLoader replay = [&](const std::filesystem::path& clip, int) {
    ++replays;
    shot.replay_clip = clip;
    shot.inputs.push_back(clip);
    return control_of_features(compute_features(load_any_motion(clip)));
  };
  ControlScriptInfo info;
  shot.control = parse_control_script(text_in, path.string(), path.parent_path(), replay, &info, kShotFileKeys);
  shot.inputs.insert(shot.inputs.end(), info.included.begin(), info.included.end());
  if (replays != 1 || info.parts != 1) shot.replay_clip.clear();  // truth needs one whole replayed clip

  const toml::table empty;
  auto table = [&](const char* key) -> const toml::table& {
    const toml::node* n = t.get(key);
    if (!n) return empty;
    if (!n->is_table()) c.error(*n, key, std::string("expected a [") + key + "] table");
    return *n->as_table();
  };

  const toml::table& st = table("shot");
  c.check_keys(st, "shot", {"name", "quality", "size", "spp", "ao_rays", "fps", "start", "end"});
  shot.name = c.text(st, "shot", "name", path.stem().string());
  const bool control_bytes =
      std::any_of(shot.name.begin(), shot.name.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; });
  if (shot.name.empty() || shot.name.find('/') != std::string::npos || shot.name[0] == '.' || control_bytes)
    c.error(st, "shot.name", "expected a plain folder name (no '/', no leading '.', no control characters)");
  std::string preset = ov.quality.empty() ? c.text(st, "shot", "quality", "preview") : ov.quality;
  if (preset != "preview" && preset != "final") {
    if (ov.quality.empty() && st.get("quality"))
      c.error(*st.get("quality"), "shot.quality", "expected preview or final, found '" + preset + "'");
    fail(Where{"", 0, "render.quality"}, "expected preview or final, found '" + preset + "'");
  }
  shot.quality = quality_preset(preset);
  if (const toml::node* n = st.get("size")) {
    const toml::array* a = n->as_array();
    auto w = a && a->size() == 2 ? (*a)[0].value_exact<int64_t>() : std::nullopt;
    auto h = a && a->size() == 2 ? (*a)[1].value_exact<int64_t>() : std::nullopt;
    if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
      c.error(*n, "shot.size", "expected [width, height] per panel, each 16 to 8192");
    shot.quality.width = int(*w);
    shot.quality.height = int(*h);
  }
  shot.quality.spp = c.integer(st, "shot", "spp", shot.quality.spp, 1, 4096);
  shot.quality.ao_rays = c.integer(st, "shot", "ao_rays", shot.quality.ao_rays, 0, 64);
  shot.quality.fps = c.number(st, "shot", "fps", shot.quality.fps, 1, 60);
  shot.start_s = c.number(st, "shot", "start", 0, 0, 1e6);
  shot.end_s = c.number(st, "shot", "end", -1, 0, 1e6);
  if (shot.end_s >= 0 && shot.end_s <= shot.start_s) c.error(*st.get("end"), "shot.end", "expected an end after shot.start");
  if (ov.width > 0) shot.quality.width = ov.width, shot.quality.height = ov.height;
  if (ov.spp > 0) shot.quality.spp = ov.spp;
  if (ov.fps > 0) shot.quality.fps = ov.fps;
  if (ov.seconds > 0) shot.end_s = shot.start_s + ov.seconds;

  if (const toml::node* n = t.get("subject")) {
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) c.error(*n, "subject", "expected [[subject]] tables");
    for (size_t i = 0; i < a->size(); ++i)
      shot.subjects.push_back(read_subject(c, *(*a)[i].as_table(), "subject[" + std::to_string(i) + "]"));
    if (shot.subjects.empty() || shot.subjects.size() > 16) c.error(*n, "subject", "expected 1 to 16 subjects");
  } else {
    // Every control script is a shot: ground truth when it replays a clip, then the
    // registry's default model kinds and motion matching.
    if (!shot.replay_clip.empty()) shot.subjects.push_back(default_subject("truth"));
    for (const ModelKind& k : model_kinds())
      if (k.in_default_shot) shot.subjects.push_back(default_subject(k.name));
    shot.subjects.push_back(default_subject("nn"));
  }
  for (size_t i = 0; i < shot.subjects.size(); ++i) {
    SubjectSpec& s = shot.subjects[i];
    if (s.kind == "truth" && s.file.empty()) {
      if (shot.replay_clip.empty())
        fail(Where{path.string(), s.line, "subject[" + std::to_string(i) + "].file"},
             "ground truth needs a clip: give `file`, or make the control one `replay = \"clip\"`");
      s.file = shot.replay_clip;
    }
    if (!s.file.empty() && std::find(shot.inputs.begin(), shot.inputs.end(), s.file) == shot.inputs.end()) shot.inputs.push_back(s.file);
    if (is_joint_layout_file(s.layout) && std::find(shot.inputs.begin(), shot.inputs.end(), s.layout) == shot.inputs.end())
      shot.inputs.push_back(s.layout);
  }

  const toml::table& lt = table("layout");
  c.check_keys(lt, "layout", {"mode", "camera", "spacing", "orbit_speed"});
  shot.layout.mode = choice(c, lt, "layout", "mode", LayoutMode::Columns, kLayoutNames);
  shot.layout.camera = choice(c, lt, "layout", "camera", PanelCamera::Follow, kCameraNames);
  shot.layout.spacing = c.number(lt, "layout", "spacing", 1.5, 0, 100);
  shot.layout.orbit_speed = c.number(lt, "layout", "orbit_speed", 20, -360, 360);

  const toml::table& ot = table("output");
  c.check_keys(ot, "output", {"frames", "exr", "strip", "sequence", "sequence_subject", "video", "gif_width", "metrics"});
  shot.output.metrics = c.boolean(ot, "output", "metrics", false);
  shot.output.frames = c.boolean(ot, "output", "frames", true);
  shot.output.exr = c.boolean(ot, "output", "exr", false);
  shot.output.strip = c.integer(ot, "output", "strip", 8, 0, 32);
  shot.output.sequence = c.integer(ot, "output", "sequence", 8, 0, 32);
  shot.output.sequence_subject = c.integer(ot, "output", "sequence_subject", 0, 0, int(shot.subjects.size()) - 1);
  shot.output.gif_width = c.integer(ot, "output", "gif_width", 480, 16, 4096);
  if (const toml::node* n = ot.get("video")) {
    shot.output.video.clear();
    std::vector<const toml::node*> items;
    if (n->is_string())
      items.push_back(n);
    else if (const toml::array* a = n->as_array())
      for (auto& v : *a) items.push_back(&v);
    else
      c.error(*n, "output.video", "expected \"mp4\", \"gif\", a list of them, or []");
    for (const toml::node* v : items) {
      auto s = v->value_exact<std::string>();
      if (!s || (*s != "mp4" && *s != "gif")) c.error(*n, "output.video", "expected \"mp4\" or \"gif\"");
      shot.output.video.push_back(*s);
    }
  }
  return shot;
}

std::string camera_name(PanelCamera c) { return name_in(kCameraNames, c); }
std::string layout_name(LayoutMode m) { return name_in(kLayoutNames, m); }
std::string show_name(ShowMode m) { return name_in(kShowNames, m); }

}  // namespace strider
