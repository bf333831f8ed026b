#include "compose/strip.h"

#include <algorithm>
#include <cmath>

namespace strider {

std::vector<int> evenly_spaced(int first, int last, int count) {
  std::vector<int> out;
  if (count <= 0 || last < first) return out;
  if (count == 1) return {(first + last) / 2};
  for (int i = 0; i < count; ++i)
    out.push_back(first + int(std::lround(double(i) * (last - first) / double(count - 1))));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Picture make_strip(const std::vector<StripPanel>& panels, const std::string& title, int panel_height) {
  const int title_h = 34, caption_h = 24, gap = 4;
  int width = gap;
  std::vector<Picture> scaled;
  for (const StripPanel& p : panels) {
    int w = std::max(1, int(std::lround(double(p.picture.width) * panel_height / std::max(p.picture.height, 1))));
    scaled.push_back(p.picture.height == panel_height ? p.picture : resize_picture(p.picture, w, panel_height));
    width += scaled.back().width + gap;
  }
  Picture strip(width, title_h + panel_height + caption_h + gap, 28);
  const uint8_t text[3] = {235, 235, 235}, dim[3] = {170, 170, 170};
  draw_text(strip, 10, 24, title, 18, text);
  int x = gap;
  for (size_t i = 0; i < scaled.size(); ++i) {
    paste(strip, scaled[i], x, title_h);
    draw_text(strip, x + 6, title_h + panel_height + 17, panels[i].caption, 13, dim);
    x += scaled[i].width + gap;
  }
  return strip;
}

}  // namespace strider
