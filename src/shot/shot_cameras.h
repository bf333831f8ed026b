// Cameras for a shot's panels, one per timeline frame, with defaults from
// the motion's extent:
//   follow  tracks the subjects' mean hips with a damped spring (render/camera.h)
//   fixed   frames everything the panel's subjects do over the rendered range
//   orbit   the follow camera's target, seen from an angle that turns with time
#pragma once
#include <vector>

#include "render/camera.h"
#include "shot/shot_subjects.h"

namespace strider {

std::vector<Camera> panel_cameras(const PreparedSubjects& prepared, const std::vector<int>& subjects,
                                  const std::vector<glm::vec3>& offsets, PanelCamera mode, int first, int last,
                                  float aspect, double orbit_deg_per_s);

// A camera that frames frames [first, last] of the given subjects, seen from
// `azimuth_deg` off the perpendicular of their main direction of travel (0: a
// side view, as sequence stills show a path), 22° above the ground.
Camera framing_camera(const PreparedSubjects& prepared, const std::vector<int>& subjects,
                      const std::vector<glm::vec3>& offsets, int first, int last, float aspect, float azimuth_deg = 0);

// The tightest pinhole camera looking along -towards_camera that sees every point.
Camera view_framing(const std::vector<glm::vec3>& points, const glm::vec3& towards_camera, float aspect);

}  // namespace strider
