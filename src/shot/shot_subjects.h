// The subjects of a shot as motions and bodies: ground truth read from its
// clip, the three synthesizers run on the shot's control, motion files read;
// each with its contacts and, when shown as a mesh, its fitted body.
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "body/fit.h"
#include "body/skinning.h"
#include "shot/shot_file.h"

namespace strider {

struct ShotPaths {
  std::filesystem::path models;  // footsteps.safetensors, *_mapper.safetensors, the autoencoders
  std::filesystem::path data;    // CMU clips for the motion-matching baseline
};
// models/ and ../shared/mocap/cmu beside the working folder, else beside the source tree.
ShotPaths default_shot_paths();

struct SubjectMotion {
  SubjectSpec spec;
  JointMotion motion;  // 60 fps, world coordinates, feet locked when spec.lock_feet
  std::vector<std::array<uint8_t, 4>> contacts;
  std::shared_ptr<const BodyModel> body;  // set when spec.show draws a mesh
  BodyShape shape;
  BodyFit fit;
  double synth_seconds = 0, fit_seconds = 0;
  bool posed_from_parameters = false;  // the body takes the file's SMPL parameters, not a fit
  bool has_mesh() const { return body != nullptr; }
};

struct PreparedSubjects {
  std::vector<SubjectMotion> subjects;
  int frames = 0;  // the timeline: the longest subject (shorter ones hold their last pose)
};

PreparedSubjects prepare_subjects(const ShotSpec& shot, const ShotPaths& paths);

// The skinned body of subject `s` at timeline frame `frame` (clamped to its motion).
PosedBody posed_body(const SubjectMotion& s, int frame);
// The subject's own frame index for a timeline frame (hold the last pose).
inline int subject_frame(const SubjectMotion& s, int frame) { return std::min(frame, s.motion.frames() - 1); }

}  // namespace strider
