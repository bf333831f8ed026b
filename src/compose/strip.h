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

// Frame indices of `count` evenly spaced frames in [first, last], inclusive.
std::vector<int> evenly_spaced(int first, int last, int count);

}  // namespace strider
