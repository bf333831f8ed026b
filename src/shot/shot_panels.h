// A shot's panels: which subjects each shows, where each stands, its cameras
// and the label box drawn in its corner. One panel per subject, or one for
// all of them in `layout.mode = "world"`.
#pragma once
#include <string>
#include <vector>

#include "compose/picture.h"
#include "render/camera.h"
#include "shot/shot_file.h"
#include "shot/shot_subjects.h"

namespace strider {

struct Panel {
  std::string label;
  std::vector<int> subjects;  // indices into the prepared subjects
  std::vector<glm::vec3> offsets;
  std::vector<Camera> cameras;  // one per timeline frame
  std::string slug;             // folder name for its EXRs: "01_transformerae"
};

// The panels of frames [first, last].
std::vector<Panel> make_panels(const ShotSpec& shot, const PreparedSubjects& prepared, int first, int last);

// A label box in the panel's top-left corner: colour swatch and name, one line per subject.
void draw_labels(Picture& picture, const PreparedSubjects& prepared, const std::vector<int>& subjects);

// A linear albedo as the 8-bit sRGB colour of its swatch.
void srgb8_of(const Colour& colour, uint8_t out[3]);

}  // namespace strider
