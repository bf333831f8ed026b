// Plots for reports, drawn straight into Pictures (no plotting library):
// heatmaps with a colour bar (thesis Fig. 4.3) and line plots with a legend
// (Fig. 4.1). Inputs are plain arrays; axis labels use the DejaVu font.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "compose/picture.h"

namespace strider {

// Viridis, t in [0, 1] (clamped).
void viridis(double t, uint8_t rgb[3]);

struct HeatmapSpec {
  std::string title, x_label, colour_label;
  std::vector<std::string> row_labels;  // one per row, top to bottom
  double vmin = 0, vmax = 1;            // the colour scale (share it across maps to compare them)
  double x_scale = 1;                   // x axis value per column (e.g. seconds per frame)
  int cell_width = 3, cell_height = 14;
};
// values: rows × cols, row-major.
Picture heatmap(const std::vector<float>& values, int rows, int cols, const HeatmapSpec& spec);

struct Series {
  std::string label;
  std::vector<double> y;
  std::array<uint8_t, 3> rgb{0, 0, 0};
};
struct LinePlotSpec {
  std::string title, x_label, y_label;
  double x_scale = 1;  // x value per sample index
  int width = 900, height = 360;
};
Picture line_plot(const std::vector<Series>& series, const LinePlotSpec& spec);

// A top view of ground paths (x, z in metres) with equal axes; +x drawn to
// the left so the picture matches a camera looking down the +z direction.
struct PathSeries {
  std::string label;
  std::vector<std::array<double, 2>> xz;
  std::array<uint8_t, 3> rgb{0, 0, 0};
};
Picture path_plot(const std::vector<PathSeries>& paths, const std::string& title, int size = 420);

// Stacks pictures top to bottom on white, `gap` pixels apart.
Picture stack_vertically(const std::vector<Picture>& parts, int gap = 8);

}  // namespace strider
