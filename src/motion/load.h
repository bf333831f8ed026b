// One entry point for every motion file a user can hand strider:
// .amc (with its .asf), .bvh (any rig the rig maps place), strider's own
// motion .npz and joint-position arrays (.npy, motion/joint_arrays.h). The
// result is a 60 fps JointMotion in metres on y = 0 ground.
#pragma once
#include <filesystem>
#include <string>

#include "motion/clip.h"
#include "motion/joints.h"
#include "motion/rig_map.h"

namespace strider {

struct LoadOptions {
  std::string skeleton;           // ASF for an AMC (default: the subject's ASF beside it)
  std::string joint_map;          // rig map file for rigs strider does not know
  double source_fps = 120;        // AMC rate (the file stores none; CMU is 120)
  double metres_per_unit = 0;     // BVH unit override (0: joint map's, else guessed)
  double fps = 60;                // canonical rate (DESIGN.md)
  bool keep_first_frame = false;  // keep a bind-pose first frame (motion/clip_checks.h)
  // Joint arrays (.npy, motion/joint_arrays.h): layout name ("" : by joint
  // count), frame rate (0: the layout's), up axis ("", "y", "z"), which
  // motion of a batch.
  std::string layout, up;
  double array_fps = 0;
  int sample = 0;
};

struct LoadedClip {
  Clip clip;   // in metres at the source rate
  RigMap rig;  // the map that places its 21 joints
};

// Reads an AMC or BVH into metres and picks its rig.
LoadedClip load_clip(const std::filesystem::path& path, const LoadOptions& options = {});

// Any supported motion file -> 21 joints at options.fps, ground at y = 0.
// A bind-pose first frame is dropped (one log line) unless
// options.keep_first_frame; root teleports are reported, never smoothed.
JointMotion load_motion(const std::filesystem::path& path, const LoadOptions& options = {});

// Shifts a motion so its lowest foot joint over the whole clip sits at y = 0.
void place_on_ground(JointMotion& motion);

// Scales every length of a clip (offsets, end sites, translations).
void scale_clip(Clip& clip, double factor);

}  // namespace strider
