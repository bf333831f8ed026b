// A strip: N evenly spaced frames of a clip side by side under a title bar,
// each panel captioned with its time, as motion papers show a clip.
#pragma once
#include <string>
#include <vector>

#include "compose/picture.h"

namespace strider {

struct StripPanel {
  Picture picture;
  std::string caption;  // e.g. "t = 1.25 s"
};

// Panels are scaled to `panel_height` (keeping aspect) and laid out left to right.
Picture make_strip(const std::vector<StripPanel>& panels, const std::string& title, int panel_height = 240);

// A comparison strip: one row per subject (labelled at the left, with a
// swatch of its colour), one column per time (captioned on top), under a
// title bar. Every row must have as many pictures as there are captions.
struct StripRow {
  std::string label;
  uint8_t swatch[3] = {200, 200, 200};
  std::vector<Picture> pictures;
};
Picture make_grid_strip(const std::vector<StripRow>& rows, const std::vector<std::string>& column_captions,
                        const std::string& title, int cell_height = 180);

// Frame indices of `count` evenly spaced frames in [first, last], inclusive.
std::vector<int> evenly_spaced(int first, int last, int count);

}  // namespace strider
