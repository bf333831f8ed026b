#include "motion/clip.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/text.h"

namespace strider {

int Skeleton::find(std::string_view name) const {
  std::string want = to_lower(name);
  for (int j = 0; j < size(); ++j)
    if (to_lower(names[j]) == want) return j;
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> out;
  for (int j = 0; j < size(); ++j)
    if (parents[j] == joint) out.push_back(j);
  return out;
}

int Skeleton::add_joint(std::string name, int parent, Vec3 offset) {
  names.push_back(std::move(name));
  parents.push_back(parent);
  offsets.push_back(offset);
  end_sites.push_back(Vec3(0.0));
  has_end_site.push_back(false);
  return size() - 1;
}

int Clip::add_rest_frame() {
  for (int j = 0; j < skeleton.size(); ++j) {
    translations.push_back(skeleton.offsets[j]);
    rotations.push_back(Quat(1, 0, 0, 0));
  }
  return frames() - 1;
}

void forward_kinematics(const Clip& clip, int frame, std::vector<Vec3>& positions,
                        std::vector<Quat>* globals) {
  const Skeleton& s = clip.skeleton;
  int n = s.size();
  positions.resize(n);
  std::vector<Quat> local_globals;
  std::vector<Quat>& g = globals ? *globals : local_globals;
  g.resize(n);
  for (int j = 0; j < n; ++j) {
    int p = s.parents[j];
    const Vec3& t = clip.translation(frame, j);
    const Quat& r = clip.rotation(frame, j);
    if (p < 0) {
      positions[j] = t;
      g[j] = r;
    } else {
      positions[j] = positions[p] + g[p] * t;
      g[j] = g[p] * r;
    }
  }
}

Clip resample(const Clip& clip, double fps) {
  if (!(fps > 0)) fail("resample: target frame rate must be positive");
  if (std::abs(clip.fps - fps) < 1e-9) return clip;
  Clip out = clip;
  out.fps = fps;
  out.translations.clear();
  out.rotations.clear();
  int n = clip.frames(), joints = clip.skeleton.size();
  if (n == 0) return out;
  double duration = (n - 1) / clip.fps;
  int m = int(std::floor(duration * fps + 1e-9)) + 1;
  out.translations.reserve(size_t(m) * joints);
  out.rotations.reserve(size_t(m) * joints);
  for (int i = 0; i < m; ++i) {
    double src = i * clip.fps / fps;
    int a = std::min(int(std::floor(src + 1e-9)), n - 1);
    int b = std::min(a + 1, n - 1);
    double w = std::clamp(src - a, 0.0, 1.0);
    if (w < 1e-9) b = a;
    for (int j = 0; j < joints; ++j) {
      out.translations.push_back(glm::mix(clip.translation(a, j), clip.translation(b, j), w));
      out.rotations.push_back(b == a ? clip.rotation(a, j)
                                     : glm::slerp(clip.rotation(a, j), clip.rotation(b, j), w));
    }
  }
  return out;
}

}  // namespace strider
