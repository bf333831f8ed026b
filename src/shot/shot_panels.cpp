#include "shot/shot_panels.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "render/image.h"
#include "shot/shot_cameras.h"

namespace strider {
namespace {

std::string slug_of(int index, const std::string& label) {
  char prefix[16];  // room for any int
  std::snprintf(prefix, sizeof prefix, "%02d_", index + 1);
  std::string s = prefix;
  for (char c : label) s += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '_';
  return s;
}

}  // namespace

void srgb8_of(const Colour& c, uint8_t out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = uint8_t(std::lround(255 * srgb_encode(std::clamp(c[i], 0.0f, 1.0f))));
}

void draw_labels(Picture& pic, const PreparedSubjects& prepared, const std::vector<int>& subjects) {
  const int line = 20, pad = 6;
  int w = 0;
  for (int i : subjects) w = std::max(w, int(prepared.subjects[size_t(i)].spec.label.size()) * 8 + 28);
  const uint8_t bg[3] = {30, 30, 34}, white[3] = {240, 240, 240};
  fill_rect(pic, pad, pad, w, line * int(subjects.size()) + 6, bg);
  for (size_t k = 0; k < subjects.size(); ++k) {
    const SubjectSpec& s = prepared.subjects[size_t(subjects[k])].spec;
    uint8_t sw[3];
    srgb8_of(s.colour, sw);
    int y = pad + 3 + int(k) * line;
    fill_rect(pic, pad + 5, y + 4, 11, 11, sw);
    draw_text(pic, pad + 22, y + 14, s.label, 13, white);
  }
}

std::vector<Panel> make_panels(const ShotSpec& shot, const PreparedSubjects& prepared, int first, int last) {
  std::vector<Panel> panels;
  const float aspect = float(shot.quality.width) / float(shot.quality.height);
  const int n = int(prepared.subjects.size());
  if (shot.layout.mode == LayoutMode::World) {
    // Everyone in one world, side by side to the left of the first subject's starting heading.
    Panel p;
    p.label = "all subjects";
    const float h = float(shot.control.start_heading);
    const glm::vec3 left(std::cos(h), 0, -std::sin(h));
    for (int i = 0; i < n; ++i) {
      p.subjects.push_back(i);
      p.offsets.push_back(left * float(shot.layout.spacing * (i - (n - 1) / 2.0)));
    }
    p.cameras = panel_cameras(prepared, p.subjects, p.offsets, shot.layout.camera, first, last, aspect, shot.layout.orbit_speed);
    p.slug = "00_world";
    panels.push_back(std::move(p));
    return panels;
  }
  for (int i = 0; i < n; ++i) {
    const SubjectSpec& s = prepared.subjects[size_t(i)].spec;
    Panel p;
    p.label = s.label;
    p.subjects = {i};
    p.offsets = {glm::vec3(0.0f)};
    p.cameras =
        panel_cameras(prepared, p.subjects, p.offsets, s.camera.value_or(shot.layout.camera), first, last, aspect, shot.layout.orbit_speed);
    p.slug = slug_of(i, s.label);
    panels.push_back(std::move(p));
  }
  return panels;
}

}  // namespace strider
