// Biovision BVH: any channel order and count per joint, End Sites, LF or CRLF.
// Position channels on a joint replace the matching components of its OFFSET
// (as Holden's and most importers do); rotations apply in the listed order.
#pragma once
#include <filesystem>

#include "motion/clip.h"

namespace strider {

// Reads a BVH into a Clip in file units, multiplied by `metres_per_unit`
// (pass 0 to keep file units; callers pick the unit, see rig_map.h).
Clip read_bvh(const std::filesystem::path& path, double metres_per_unit = 1.0);

// Writes a Clip as BVH (metres; rotations as Zrotation Xrotation Yrotation,
// root with Xposition Yposition Zposition), atomically.
void write_bvh(const std::filesystem::path& path, const Clip& clip);

}  // namespace strider
