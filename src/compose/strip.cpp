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

Picture make_grid_strip(const std::vector<StripRow>& rows, const std::vector<std::string>& captions,
                        const std::string& title, int cell_height) {
  const int title_h = 34, caption_h = 22, gap = 4;
  size_t longest = 0;
  for (const StripRow& r : rows) longest = std::max(longest, r.label.size());
  const int label_w = std::max(150, 36 + 8 * int(longest));  // DejaVu Sans 14 px: about 8 px a character
  int cell_w = cell_height;
  if (!rows.empty() && !rows[0].pictures.empty()) {
    const Picture& p = rows[0].pictures[0];
    cell_w = std::max(1, int(std::lround(double(p.width) * cell_height / std::max(p.height, 1))));
  }
  const int cols = int(captions.size());
  Picture strip(label_w + gap + cols * (cell_w + gap), title_h + caption_h + int(rows.size()) * (cell_height + gap) + gap, 28);
  const uint8_t text[3] = {235, 235, 235}, dim[3] = {170, 170, 170};
  draw_text(strip, 10, 24, title, 18, text);
  for (int c = 0; c < cols; ++c)
    draw_text(strip, label_w + gap + c * (cell_w + gap) + 6, title_h + 15, captions[size_t(c)], 13, dim);
  for (size_t r = 0; r < rows.size(); ++r) {
    int y = title_h + caption_h + int(r) * (cell_height + gap);
    fill_rect(strip, 10, y + cell_height / 2 - 14, 12, 12, rows[r].swatch);
    draw_text(strip, 28, y + cell_height / 2 - 3, rows[r].label, 14, text);
    for (int c = 0; c < cols && c < int(rows[r].pictures.size()); ++c) {
      const Picture& p = rows[r].pictures[size_t(c)];
      Picture cell = p.height == cell_height && p.width == cell_w ? p : resize_picture(p, cell_w, cell_height);
      paste(strip, cell, label_w + gap + c * (cell_w + gap), y);
    }
  }
  return strip;
}

}  // namespace strider
