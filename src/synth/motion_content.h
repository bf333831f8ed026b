// What kind of locomotion a clip is, for eval's tables by content: walk,
// turn, sidestep, backward, run, or other (standing, jumps, anything else).
// A clip whose source names its content (a dataset description's
// content_field: Bandai's walk-left, walk-turn-right, dash ...) is labelled
// from the name; any other clip from its own control (medians over frames):
//   backward  forward < -0.3 m/s
//   sidestep  |sideways| > 0.4 m/s and above |forward|
//   run       forward > 2.0 m/s
//   turn      |turn| > 30 deg/s (mean of the magnitude)
//   walk      forward > 0.3 m/s
//   other     the rest
// in that order, so a backward turn is backward and a turning run a run.
#pragma once
#include <string>
#include <vector>

#include "synth/dataset.h"

namespace strider {

// The groups in table order.
const std::vector<std::string>& content_groups();
// The group a named content belongs to ("walk-left" → "sidestep"); "" when
// the name is none strider knows.
std::string content_group_of_name(const std::string& content);
// The group of a clip: from its content name when it has one strider knows,
// else from its control.
std::string content_group(const DatasetClip& clip);

}  // namespace strider
