// CMU Acclaim skeleton (.asf) and motion (.amc) files.
// A bone's global rotation is G_parent · C · M · C⁻¹ where C comes from the
// bone's `axis` and M from the frame's DOF values; the bone runs from its
// parent's end along `direction` · `length`. Each bone becomes one joint of a
// Clip at the bone's start, so the standard forward kinematics reproduces it.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/math.h"
#include "motion/clip.h"

namespace strider {

struct AsfBone {
  std::string name;
  Vec3 direction{0.0};  // unit, world rest frame
  double length = 0;    // file units
  Vec3 axis{0.0};       // radians
  std::string axis_order = "XYZ";
  std::vector<std::string> dofs;  // "rx", "ry", "rz" in listed order
  std::vector<std::array<double, 2>> limits;
  std::string parent;
};

struct AsfSkeleton {
  std::string file;
  double length_unit = 1;   // ":units length" (file units per inch^-1, CMU: 0.45)
  bool degrees = true;      // ":units angle"
  Vec3 root_position{0.0};
  Vec3 root_orientation{0.0};  // radians
  std::string root_axis_order = "XYZ";
  std::vector<std::string> root_order;  // e.g. TX TY TZ RX RY RZ
  std::vector<AsfBone> bones;           // parents before children
  double metres_per_unit() const { return 0.0254 / length_unit; }
};

AsfSkeleton read_asf(const std::filesystem::path& path);

// Reads an AMC against its skeleton into a Clip at `fps` (AMC stores no rate;
// CMU captured at 120). Units become metres.
Clip read_amc(const std::filesystem::path& path, const AsfSkeleton& skeleton, double fps = 120);

// The ASF an AMC names by its subject: "16_15.amc" -> "16.asf" beside it.
// Fails with a clear message when it is missing (subject 35 has none in the
// shared CMU set; its bone set matches 09.asf: pass --skeleton).
std::filesystem::path asf_for_amc(const std::filesystem::path& amc);

}  // namespace strider
