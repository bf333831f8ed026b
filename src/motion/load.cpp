#include "motion/load.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "core/npz.h"
#include "core/option_label.h"
#include "core/text.h"
#include "motion/asf_amc.h"
#include "motion/bvh.h"
#include "motion/clip_checks.h"
#include "motion/joint_arrays.h"

namespace strider {
namespace {

JointMotion load_npz_motion(const std::filesystem::path& path, double fps) {
  NpzArchive npz = read_npz(path);
  auto it = npz.find("joints");
  if (it == npz.end()) fail({path.string(), 0, "joints"}, "motion .npz lacks 'joints' (frames, 21, 3)");
  const NpyArray& a = it->second;
  if (a.shape.size() != 3 || a.shape[1] != kJoints || a.shape[2] != 3) fail({path.string(), 0, "joints"}, "expected shape (frames, 21, 3)");
  std::vector<double> v = a.to_doubles(path.string() + ":joints");
  JointMotion m;
  m.name = path.stem().string();
  m.source = path.string();
  m.fps = 60;
  if (auto f = npz.find("fps"); f != npz.end()) {
    std::vector<double> rate = f->second.to_doubles(path.string() + ":fps");
    if (rate.size() != 1 || !is_frame_rate(rate[0])) fail({path.string(), 0, "fps"}, "expected one frame rate in " STRIDER_FRAME_RATE_RANGE);
    m.fps = rate[0];
  }
  m.positions.resize(v.size() / 3);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    m.positions[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    if (!std::isfinite(m.positions[i].x + m.positions[i].y + m.positions[i].z))
      fail({path.string(), 0, "joints"}, "contains NaN or infinite values");
  }
  if (m.frames() == 0) fail({path.string(), 0, "joints"}, "has no frames");
  check_positions(m, path.string() + ": joints");
  if (std::abs(m.fps - fps) > 1e-6)
    fail({path.string(), 0, "fps"}, "motion .npz is at " + std::to_string(m.fps) + " fps; expected " + std::to_string(fps));
  return m;
}

}  // namespace

void scale_clip(Clip& clip, double k) {
  Skeleton& s = clip.skeleton;
  for (int j = 0; j < s.size(); ++j) {
    s.offsets[j] *= k;
    s.end_sites[j] *= k;
  }
  for (Vec3& t : clip.translations) t *= k;
}

LoadedClip load_clip(const std::filesystem::path& path, const LoadOptions& o) {
  std::string ext = to_lower(path.extension().string());
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail({path.string()}, "no such file");
  LoadedClip out;
  if (ext == ".amc") {
    std::filesystem::path asf = o.skeleton.empty() ? asf_for_amc(path) : std::filesystem::path(o.skeleton);
    out.clip = read_amc(path, read_asf(asf), o.source_fps);
  } else if (ext == ".bvh") {
    out.clip = read_bvh(path, 1.0);
  } else {
    fail({path.string()}, "unknown motion format '" + ext + "' (expected .amc, .bvh, .npz or .npy)");
  }
  out.rig = o.joint_map.empty() ? detect_rig(out.clip.skeleton, path.string()) : read_joint_map(o.joint_map);
  if (!o.joint_map.empty()) check_joint_map_fits(out.clip.skeleton, out.rig, path.string());
  if (ext == ".bvh") {
    double k = o.metres_per_unit > 0 ? o.metres_per_unit : guess_metres_per_unit(out.clip.skeleton, out.rig);
    scale_clip(out.clip, k);
  }
  return out;
}

void place_on_ground(JointMotion& m) {
  double floor = 1e30;
  for (int f = 0; f < m.frames(); ++f)
    for (int j : kFootJoints) floor = std::min(floor, m.at(f, j).y);
  if (floor > 1e29) return;
  for (Vec3& p : m.positions) p.y -= floor;
}

namespace {

// Drops bind-pose leading frames (unless asked to keep them) and reports
// teleports, on world joints at the file's rate. Returns how many went.
int check_frames(JointMotion& raw, const std::filesystem::path& path, const LoadOptions& o) {
  int dropped = 0;
  if (BindPoseCheck c = check_first_frame(raw); c.bind_pose) {
    const std::string which = c.frames == 1 ? "frame 0" : "frames 0-" + std::to_string(c.frames - 1);
    if (o.keep_first_frame) {
      log_info(path.string() + ": " + which + " look" + (c.frames == 1 ? "s" : "") + " like a bind pose (" + c.reason + "); kept (" +
               option_label("load.keep_first_frame") + ")");
    } else {
      drop_first_frame(raw, c.frames);
      dropped = c.frames;
      log_info(path.string() + ": dropped " + which + ", " + c.reason + " (" + option_label("load.keep_first_frame") + " keeps it)");
    }
  }
  std::vector<Teleport> jumps = find_teleports(raw);
  for (Teleport& t : jumps) t.frame += dropped;  // the file's own frame numbers
  if (!jumps.empty()) log_warn(describe_teleports(path.string(), jumps, raw.fps));
  return dropped;
}

}  // namespace

JointMotion load_motion(const std::filesystem::path& path, const LoadOptions& o) {
  if (to_lower(path.extension().string()) == ".npy") {
    JointArrayOptions a{o.layout, o.array_fps, o.up, o.metres_per_unit, o.sample};
    JointMotion raw = read_joint_array(path, a);
    check_positions(raw, path.string());
    check_frames(raw, path, o);
    JointMotion m = resample_joints(raw, o.fps);
    place_on_ground(m);
    return m;
  }
  if (to_lower(path.extension().string()) == ".npz") {
    JointMotion m = load_npz_motion(path, o.fps);
    check_frames(m, path, o);
    return m;
  }
  LoadedClip lc = load_clip(path, o);
  {
    JointMotion raw = extract_joints(lc.clip, lc.rig);
    raw.fps = lc.clip.fps;
    check_positions(raw, path.string());  // before the bind-pose check reads a 1e300 root as a jump
    if (const int dropped = check_frames(raw, path, o)) {
      const std::ptrdiff_t per = std::ptrdiff_t(lc.clip.skeleton.size()) * dropped;
      lc.clip.translations.erase(lc.clip.translations.begin(), lc.clip.translations.begin() + per);
      lc.clip.rotations.erase(lc.clip.rotations.begin(), lc.clip.rotations.begin() + per);
    }
  }
  Clip clip = resample(lc.clip, o.fps);
  JointMotion m = extract_joints(clip, lc.rig);
  check_positions(m, path.string());
  place_on_ground(m);
  return m;
}

}  // namespace strider
