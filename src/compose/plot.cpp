#include "compose/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace strider {

namespace {

const uint8_t kBlack[3] = {20, 20, 20}, kGrey[3] = {150, 150, 150};

std::string format_number(double v) {
  if (std::abs(v) < 1e-9) v = 0;  // no "-0" labels
  char buf[32];
  if (std::abs(v) >= 100 || v == std::floor(v)) std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (std::abs(v) >= 10) std::snprintf(buf, sizeof buf, "%.1f", v);
  else std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// "Nice" tick step for a range, about `target` ticks.
double tick_step(double range, int target) {
  double raw = range / std::max(1, target);
  double mag = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-12))));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

void plot_point(Picture& p, int x, int y, const uint8_t rgb[3], int radius) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      int px = x + dx, py = y + dy;
      if (px < 0 || py < 0 || px >= p.width || py >= p.height || dx * dx + dy * dy > radius * radius) continue;
      std::copy(rgb, rgb + 3, p.at(px, py));
    }
}

void draw_line(Picture& p, double x0, double y0, double x1, double y1, const uint8_t rgb[3], int radius) {
  int steps = int(std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0)))) + 1;
  for (int i = 0; i <= steps; ++i) {
    double t = double(i) / steps;
    plot_point(p, int(std::lround(x0 + (x1 - x0) * t)), int(std::lround(y0 + (y1 - y0) * t)), rgb, radius);
  }
}

}  // namespace

void viridis(double t, uint8_t rgb[3]) {
  static const double stops[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                     {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 8;
  int i = std::min(7, int(t));
  double f = t - i;
  for (int c = 0; c < 3; ++c) rgb[c] = uint8_t(std::lround(stops[i][c] * (1 - f) + stops[i + 1][c] * f));
}

Picture heatmap(const std::vector<float>& values, int rows, int cols, const HeatmapSpec& s) {
  const int left = 110, top = 34, bar_gap = 16, bar_w = 16, right = 90, bottom = 46;
  const int map_w = cols * s.cell_width, map_h = rows * s.cell_height;
  Picture p(left + map_w + bar_gap + bar_w + right, top + map_h + bottom, 255);
  draw_text(p, left, 22, s.title, 16, kBlack);
  const double span = std::max(1e-12, s.vmax - s.vmin);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      uint8_t rgb[3];
      viridis((double(values[size_t(r) * cols + c]) - s.vmin) / span, rgb);
      fill_rect(p, left + c * s.cell_width, top + r * s.cell_height, s.cell_width, s.cell_height, rgb);
    }
    if (size_t(r) < s.row_labels.size())
      draw_text(p, 6, top + r * s.cell_height + s.cell_height - 3, s.row_labels[size_t(r)], 11, kBlack);
  }
  // x axis ticks in x_scale units
  double x_max = cols * s.x_scale, step = tick_step(x_max, 8);
  for (double v = 0; v <= x_max + 1e-9; v += step) {
    int x = left + int(std::lround(v / s.x_scale * s.cell_width));
    fill_rect(p, x, top + map_h, 1, 5, kBlack);
    draw_text(p, x - 6, top + map_h + 18, format_number(v), 11, kBlack);
  }
  draw_text(p, left + map_w / 2 - 20, top + map_h + 38, s.x_label, 12, kBlack);
  // colour bar
  const int bx = left + map_w + bar_gap;
  for (int y = 0; y < map_h; ++y) {
    uint8_t rgb[3];
    viridis(1.0 - double(y) / std::max(1, map_h - 1), rgb);
    fill_rect(p, bx, top + y, bar_w, 1, rgb);
  }
  double cstep = tick_step(span, 5);
  for (double v = std::ceil(s.vmin / cstep) * cstep; v <= s.vmax + 1e-9; v += cstep) {
    int y = top + int(std::lround((1.0 - (v - s.vmin) / span) * (map_h - 1)));
    fill_rect(p, bx + bar_w, y, 4, 1, kBlack);
    draw_text(p, bx + bar_w + 6, y + 4, format_number(v), 11, kBlack);
  }
  draw_text(p, bx - 4, top + map_h + 18, s.colour_label, 11, kBlack);
  return p;
}

Picture line_plot(const std::vector<Series>& series, const LinePlotSpec& s) {
  const int left = 70, right = 20, top = 34, bottom = 46;
  Picture p(s.width, s.height, 255);
  const int w = s.width - left - right, h = s.height - top - bottom;
  double lo = INFINITY, hi = -INFINITY;
  size_t n = 0;
  for (auto& se : series) {
    for (double v : se.y) lo = std::min(lo, v), hi = std::max(hi, v);
    n = std::max(n, se.y.size());
  }
  if (!(hi > lo)) lo -= 1, hi += 1;
  double pad = (hi - lo) * 0.05;
  lo -= pad;
  hi += pad;
  draw_text(p, left, 22, s.title, 16, kBlack);
  auto px = [&](double i) { return left + i / std::max<double>(1, double(n) - 1) * w; };
  auto py = [&](double v) { return top + (1.0 - (v - lo) / (hi - lo)) * h; };
  double ystep = tick_step(hi - lo, 6);
  for (double v = std::ceil(lo / ystep) * ystep; v <= hi; v += ystep) {
    int y = int(std::lround(py(v)));
    fill_rect(p, left, y, w, 1, kGrey);
    draw_text(p, 8, y + 4, format_number(v), 11, kBlack);
  }
  double x_max = (double(n) - 1) * s.x_scale, xstep = tick_step(std::max(x_max, 1e-9), 8);
  for (double v = 0; v <= x_max + 1e-9; v += xstep) {
    int x = int(std::lround(px(v / s.x_scale)));
    fill_rect(p, x, top + h, 1, 5, kBlack);
    draw_text(p, x - 6, top + h + 18, format_number(v), 11, kBlack);
  }
  fill_rect(p, left, top + h, w, 1, kBlack);
  fill_rect(p, left, top, 1, h, kBlack);
  draw_text(p, left + w / 2 - 20, top + h + 38, s.x_label, 12, kBlack);
  draw_text(p, 8, top - 6, s.y_label, 12, kBlack);
  int legend_x = left + w - 10;
  for (size_t k = 0; k < series.size(); ++k) {
    const Series& se = series[k];
    for (size_t i = 1; i < se.y.size(); ++i)
      draw_line(p, px(double(i - 1)), py(se.y[i - 1]), px(double(i)), py(se.y[i]), se.rgb.data(), k == 0 ? 2 : 1);
    int ly = top + 14 + int(k) * 16;
    fill_rect(p, legend_x - 150, ly - 6, 18, 4, se.rgb.data());
    draw_text(p, legend_x - 126, ly, se.label, 12, kBlack);
  }
  return p;
}

Picture path_plot(const std::vector<PathSeries>& paths, const std::string& title, int size) {
  const int margin = 40, top = 34;
  Picture p(size, size + top - margin / 2, 255);
  draw_text(p, 10, 22, title, 16, kBlack);
  double x0 = INFINITY, x1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
  for (auto& s : paths)
    for (auto& q : s.xz) x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), z0 = std::min(z0, q[1]), z1 = std::max(z1, q[1]);
  if (!(x1 >= x0)) return p;
  double span = std::max({x1 - x0, z1 - z0, 1.0}), cx = (x0 + x1) / 2, cz = (z0 + z1) / 2;
  const int area = size - 2 * margin;
  auto px = [&](double x) { return margin + (0.5 - (x - cx) / span) * area; };  // +x to the left
  auto py = [&](double z) { return top + (0.5 - (z - cz) / span) * area; };    // +z up
  double step = tick_step(span, 5);
  for (double v = std::floor((cz - span / 2) / step) * step; v <= cz + span / 2; v += step) {
    int y = int(std::lround(py(v)));
    if (y >= top && y < p.height) fill_rect(p, margin, y, area, 1, kGrey);
  }
  for (double v = std::floor((cx - span / 2) / step) * step; v <= cx + span / 2; v += step) {
    int x = int(std::lround(px(v)));
    if (x >= margin && x < margin + area) fill_rect(p, x, top, 1, area, kGrey);
  }
  draw_text(p, margin, p.height - 6, "grid " + format_number(step) + " m, +z up, +x left", 11, kBlack);
  for (size_t k = 0; k < paths.size(); ++k) {
    const auto& s = paths[k];
    for (size_t i = 1; i < s.xz.size(); ++i)
      draw_line(p, px(s.xz[i - 1][0]), py(s.xz[i - 1][1]), px(s.xz[i][0]), py(s.xz[i][1]), s.rgb.data(), 1);
    if (!s.xz.empty()) plot_point(p, int(px(s.xz[0][0])), int(py(s.xz[0][1])), s.rgb.data(), 4);
    fill_rect(p, size - 150, top + 10 + int(k) * 16, 18, 4, s.rgb.data());
    draw_text(p, size - 126, top + 16 + int(k) * 16, s.label, 12, kBlack);
  }
  return p;
}

Picture stack_vertically(const std::vector<Picture>& parts, int gap) {
  int w = 0, h = 0;
  for (auto& p : parts) w = std::max(w, p.width), h += p.height + gap;
  Picture out(w, std::max(0, h - gap), 255);
  int y = 0;
  for (auto& p : parts) {
    paste(out, p, 0, y);
    y += p.height + gap;
  }
  return out;
}

}  // namespace strider
