#include "motion/clip_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace strider {
namespace {

// Largest joint displacement from frame f to f + 1, metres.
double frame_jump(const JointMotion& m, int f) {
  double d = 0;
  for (int j = 0; j < kJoints; ++j) d = std::max(d, glm::length(m.at(f + 1, j) - m.at(f, j)));
  return d;
}

std::string metres(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f m", v);
  return b;
}

}  // namespace

bool is_t_pose(const JointMotion& m, int f) {
  const int arms[2][3] = {{kLShoulder, kLElbow, kLWrist}, {kRShoulder, kRElbow, kRWrist}};
  Vec3 dir[2];
  for (int a = 0; a < 2; ++a) {
    Vec3 s = m.at(f, arms[a][0]), e = m.at(f, arms[a][1]), w = m.at(f, arms[a][2]);
    double chain = glm::length(e - s) + glm::length(w - e), reach = glm::length(w - s);
    if (chain < 1e-6) return false;
    if (reach / chain < 0.95) return false;                          // elbow bent
    if (std::abs(w.y - s.y) / reach > std::sin(0.35)) return false;  // more than 20° from horizontal
    dir[a] = (w - s) / reach;
  }
  return glm::dot(dir[0], dir[1]) < -0.8;  // the two arms point away from each other
}

BindPoseCheck check_first_frame(const JointMotion& m) {
  BindPoseCheck c;
  const int n = m.frames();
  if (n < 3) return c;
  // A T-pose only counts when the clip does not hold it: its second frame
  // must not be one too (a held calibration pose is motion of a kind).
  if (is_t_pose(m, 0) && !is_t_pose(m, 1)) {
    c.bind_pose = true;
    c.frames = 1;
    c.reason = "a T-pose (arms straight out) that frame 1 does not continue";
    return c;
  }
  // Far from the next frame while the rest is continuous: frame k's jump
  // exceeds 10 cm and four times the largest jump after it.
  for (int k = 0; k < kMaxBindFrames && k + 2 < n; ++k) {
    const double jump = frame_jump(m, k);
    double rest = 0;
    for (int f = k + 1; f + 1 < n; ++f) rest = std::max(rest, frame_jump(m, f));
    if (jump > 0.10 && jump > 4 * rest) {
      c.bind_pose = true;
      c.frames = k + 1;
      c.reason = "a jump of " + metres(jump) + " into frame " + std::to_string(k + 1) + " (the clip's other jumps are at most " +
                 metres(rest) + ")";
      return c;
    }
  }
  return c;
}

std::vector<Teleport> find_teleports(const JointMotion& m, double max_speed) {
  std::vector<Teleport> out;
  const double limit = max_speed / std::max(m.fps, 1e-9);
  for (int f = 0; f + 1 < m.frames(); ++f) {
    double d = glm::length(m.at(f + 1, kHips) - m.at(f, kHips));
    if (d > limit) out.push_back({f + 1, d});
  }
  return out;
}

void drop_first_frame(JointMotion& m, int frames) {
  frames = std::clamp(frames, 0, m.frames());
  m.positions.erase(m.positions.begin(), m.positions.begin() + std::ptrdiff_t(frames) * kJoints);
}

std::string describe_teleports(const std::string& file, const std::vector<Teleport>& t, double fps) {
  if (t.empty()) return "";
  char head[160];
  std::snprintf(head, sizeof head, "%s: %zu root jump%s faster than %.0f m/s (no person moves so; kept, check the file) at frame",
                file.c_str(), t.size(), t.size() == 1 ? "" : "s", kTeleportSpeed);
  std::string s = std::string(head) + (t.size() == 1 ? " " : "s ");
  const size_t shown = std::min<size_t>(t.size(), 5);
  for (size_t i = 0; i < shown; ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%d (%.2f m)", i ? ", " : "", t[i].frame, t[i].metres);
    s += b;
  }
  if (t.size() > shown) s += ", ... (" + std::to_string(t.size() - shown) + " more)";
  char rate[48];
  std::snprintf(rate, sizeof rate, " at %.0f fps, counting from 0", fps);
  return s + rate;
}

void check_positions(const JointMotion& m, const std::string& where) {
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    if (std::isfinite(p.x + p.y + p.z) && std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate &&
        std::abs(p.z) <= kMaxCoordinate)
      continue;
    const int frame = int(i / kJoints), joint = int(i % kJoints);
    fail(Where{where}, std::string(kJointNames[size_t(joint)]) + " at frame " + std::to_string(frame) +
                           (std::isfinite(p.x + p.y + p.z) ? " lies more than 10 km from the origin (check the units)"
                                                           : " is not finite (NaN or infinity)"));
  }
}

}  // namespace strider
