// The geometry of one shot frame: the ground, the requested path (the
// control's, light) and each subject's achieved trajectory so far (its own
// colour), red rings under feet in contact, and each subject as a skinned
// body, a skeleton or both. Subject i carries object id i + 1 for the
// body-id AOV.
#pragma once
#include <vector>

#include "render/scene.h"
#include "shot/shot_subjects.h"

namespace strider {

struct ShotGeometry {
  std::vector<glm::vec3> requested;   // the control's ground path (x, z at 60 fps)
  std::vector<std::vector<glm::vec3>> achieved;  // per subject: hips on the ground, every frame
};
ShotGeometry shot_geometry(const ShotSpec& shot, const PreparedSubjects& prepared);

// One panel's scene: the listed subjects, each shifted by its offset (world layout).
// `skin_seconds`, when given, accumulates the time spent skinning.
SceneDesc panel_scene(const PreparedSubjects& prepared, const ShotGeometry& geometry, const std::vector<int>& subjects,
                      const std::vector<glm::vec3>& offsets, int frame, double* skin_seconds = nullptr);

// The ghosted sequence still: `count` poses of one subject along its path,
// earlier ones paler, in one scene; returns the frames used in `frames_used`.
SceneDesc sequence_scene(const PreparedSubjects& prepared, const ShotGeometry& geometry, int subject, int first,
                         int last, int count, std::vector<int>* frames_used = nullptr);

}  // namespace strider
