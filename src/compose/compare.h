// idiff-style image comparison for golden tests: a pixel fails when any
// channel differs by more than `pixel_threshold` (0-255), and the images
// match when at most `max_failing_share` of the pixels fail and the mean
// channel difference is at most `max_mean_difference` (0-255). The mean
// bound catches a change of shading that moves every pixel a little, none
// of them past the threshold.
#pragma once
#include "compose/picture.h"

namespace strider {

struct CompareResult {
  bool same_size = false;
  int max_difference = 0;          // largest channel difference, 0-255
  double failing_share = 0;        // share of pixels over the threshold
  double mean_difference = 0;      // mean absolute channel difference
  bool passed = false;
  Picture diff;                    // failing pixels red over a dimmed copy of `expected`
};

CompareResult compare_pictures(const Picture& expected, const Picture& actual, int pixel_threshold = 24,
                               double max_failing_share = 0.002, double max_mean_difference = 1.0);

}  // namespace strider
