#include "shot/shot_sidecar.h"

#include <embree3/rtcore_config.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "compose/image_module.h"
#include "compose/video.h"
#include "core/files.h"
#include "core/hash.h"
#include "render/embree_scene.h"
#include "synth/control_mapper_file.h"
#include "synth/model_registry.h"
#include "synth/synthesizer.h"

namespace strider {
namespace {

bool uses_nn(const ShotSpec& s) {
  return std::any_of(s.subjects.begin(), s.subjects.end(), [](const SubjectSpec& x) { return x.kind == "nn"; });
}

std::string listing_hash(const std::filesystem::path& dir) {
  std::vector<std::string> lines;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_regular_file(ec))
      lines.push_back(std::filesystem::relative(it->path(), dir).string() + " " + std::to_string(it->file_size(ec)));
  std::sort(lines.begin(), lines.end());
  Sha256 h;
  for (auto& l : lines) h.update(l + "\n");
  return h.hex();
}

nlohmann::json settings_json(const ShotSpec& s) {
  nlohmann::json j;
  j["quality"] = s.quality.preset;
  j["size"] = {s.quality.width, s.quality.height};
  j["spp"] = s.quality.spp;
  j["ao_rays"] = s.quality.ao_rays;
  j["fps"] = s.quality.fps;
  j["start"] = s.start_s;
  j["end"] = s.end_s;
  j["layout"] = layout_name(s.layout.mode);  // by name, as the shot file says it
  j["camera"] = camera_name(s.layout.camera);
  j["frames"] = s.output.frames;
  j["exr"] = s.output.exr;
  j["strip"] = s.output.strip;
  j["sequence"] = s.output.sequence;
  j["video"] = s.output.video;
  return j;
}

std::string version() { return std::string("strider ") + STRIDER_VERSION; }

// The first line of `ffmpeg -version` (empty without ffmpeg), once per process.
std::string ffmpeg_version() {
  static const std::string v = [] {
    std::filesystem::path ffmpeg = find_ffmpeg();
    if (ffmpeg.empty()) return std::string();
    std::filesystem::path log = temp_path_for(std::filesystem::temp_directory_path() / "strider-ffmpeg-version.txt");
    std::string line;
    if (run_program({ffmpeg.string(), "-version"}, log) == 0) {
      std::ifstream in(log);
      std::getline(in, line);
    }
    std::error_code ec;
    std::filesystem::remove(log, ec);
    return line;
  }();
  return v;
}

}  // namespace

std::vector<std::filesystem::path> shot_model_files(const ShotSpec& shot, const ShotPaths& paths) {
  std::vector<std::filesystem::path> files;
  auto add = [&](const std::filesystem::path& p) {
    if (std::find(files.begin(), files.end(), p) == files.end()) files.push_back(p);
  };
  for (const SubjectSpec& s : shot.subjects) {
    if (!shows_clip(s.kind)) add(paths.models / "footsteps.safetensors");
    if (find_model_kind(s.kind)) {
      // The autoencoder the mapper names, which is the one synthesis loads.
      const std::filesystem::path mapper = mapper_path(paths.models, s.kind);
      add(mapper);
      std::error_code ec;
      if (std::filesystem::is_regular_file(mapper, ec)) add(load_control_mapper(mapper).autoencoder);
    }
    if (s.show != ShowMode::Skeleton) add(s.body);
  }
  return files;
}

std::string shot_input_hash(const ShotSpec& shot, const ShotPaths& paths) {
  Sha256 h;
  h.update(version() + "\n" + settings_json(shot).dump() + "\n");
  for (const auto& p : shot.inputs) h.update(sha256_file(p) + "\n");
  for (const auto& p : shot_model_files(shot, paths)) h.update(sha256_file(p) + "\n");
  if (uses_nn(shot)) h.update("data " + listing_hash(paths.data) + "\n");
  return h.hex();
}

void write_shot_json(const std::filesystem::path& path, const ShotSpec& shot, const ShotPaths& paths, const ShotResult& r) {
  nlohmann::json j;
  j["shot"] = shot.name;
  j["file"] = shot.file.string();
  j["input_hash"] = r.input_hash;
  nlohmann::json inputs = nlohmann::json::array();
  for (const auto& p : shot.inputs) inputs.push_back({{"path", p.string()}, {"sha256", sha256_file(p)}});
  for (const auto& p : shot_model_files(shot, paths)) inputs.push_back({{"path", p.string()}, {"sha256", sha256_file(p)}});
  if (uses_nn(shot)) inputs.push_back({{"path", paths.data.string()}, {"listing_sha256", listing_hash(paths.data)}});
  j["inputs"] = inputs;
  j["versions"] = {
      {"strider", STRIDER_VERSION}, {"embree", RTC_VERSION_STRING}, {"embree_isa", embree_isa()}, {"openimageio", image_module().library_version}};
  if (!shot.output.video.empty()) j["versions"]["ffmpeg"] = ffmpeg_version();
  j["settings"] = settings_json(shot);
  nlohmann::json subjects = nlohmann::json::array();
  for (const SubjectSpec& s : shot.subjects)
    subjects.push_back(
        {{"kind", s.kind}, {"label", s.label}, {"file", s.file.string()}, {"body", s.show == ShowMode::Skeleton ? "" : s.body.string()}});
  j["subjects"] = subjects;
  j["frames"] = r.frames;
  j["panels"] = r.panels;
  // Each panel's camera per rendered frame (frame k of frames/ and exr/),
  // so Z and normals can be reprojected; the EXR headers carry the same as
  // worldToCamera / worldToNDC.
  nlohmann::json cameras = nlohmann::json::array();
  auto xyz = [](const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  for (const ShotResult::PanelCameras& c : r.cameras) {
    nlohmann::json eye = nlohmann::json::array(), target = nlohmann::json::array(), up = nlohmann::json::array();
    for (const Camera& cam : c.frames) eye.push_back(xyz(cam.eye)), target.push_back(xyz(cam.target)), up.push_back(xyz(cam.up));
    cameras.push_back({{"panel", c.label},
                       {"exr", "exr/" + c.slug},
                       {"vertical_fov_deg", c.frames.empty() ? 0.f : c.frames.front().vfov_deg},
                       {"eye", eye},
                       {"target", target},
                       {"up", up}});
  }
  j["cameras"] = cameras;
  nlohmann::json outputs = nlohmann::json::array();
  for (const auto& p : r.outputs) outputs.push_back(p.string());
  j["outputs"] = outputs;
  const ShotTimings& t = r.timings;
  j["timings_s"] = {{"prepare", t.prepare}, {"skin", t.skin},     {"scene", t.scene}, {"trace", t.trace},
                    {"write", t.write},     {"stills", t.stills}, {"video", t.video}, {"total", t.total}};
  write_file_atomic(path, j.dump(2) + "\n");
}

std::string recorded_input_hash(const std::filesystem::path& shot_json) {
  std::ifstream in(shot_json);
  if (!in) return "";
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("input_hash") || !j["input_hash"].is_string()) return "";
  return j["input_hash"].get<std::string>();
}

}  // namespace strider
