#include "motion/motion_npz.h"

#include <system_error>

#include "core/hash.h"
#include "core/npz.h"

namespace strider {

void write_motion_npz(const std::filesystem::path& path, const JointMotion& m, const Features& feat) {
  size_t n = size_t(m.frames());
  std::vector<float> features(feat.values.begin(), feat.values.end());
  std::vector<float> joints;
  joints.reserve(n * kJoints * 3);
  for (const Vec3& p : m.positions) joints.insert(joints.end(), {float(p.x), float(p.y), float(p.z)});
  std::vector<uint8_t> contacts;
  for (size_t f = 0; f < n; ++f)
    for (int k = 0; k < 4; ++k) contacts.push_back(uint8_t(feat.row(int(f))[kFeatContacts + k] > 0.5));
  std::string names;
  for (int j = 0; j < kJoints; ++j) names += std::string(j ? "," : "") + kJointNames[j];
  NpzArchive a;
  a["features"] = npy_float32(features, {n, size_t(kFeatures)});
  a["joints"] = npy_float32(joints, {n, size_t(kJoints), 3});
  a["contacts"] = npy_uint8(contacts, {n, 4});
  a["fps"] = npy_scalar(m.fps);
  a["parents"] = npy_int32(std::vector<int32_t>(kParents.begin(), kParents.end()), {size_t(kJoints)});
  a["joint_names"] = npy_string(names);
  a["start_position"] = npy_float64({feat.start_position.x, feat.start_position.y, feat.start_position.z}, {3});
  a["start_heading"] = npy_scalar(feat.start_heading);
  // The source as an absolute path and its SHA-256, so the file still says
  // where it came from once moved, and whether that file has changed since.
  std::string source = m.source, digest;
  std::error_code ec;
  if (!source.empty() && std::filesystem::is_regular_file(source, ec)) {
    source = std::filesystem::absolute(source, ec).lexically_normal().string();
    digest = sha256_file(source);
  }
  a["source"] = npy_string(source);
  a["source_sha256"] = npy_string(digest);
  write_npz(path, a);
}

}  // namespace strider
