// eval's control → motion tables by kind of motion (synth/motion_content.h):
// one row group per content (walk, turn, sidestep, backward, run, other),
// each with ground truth and every synthesizer, and the sources its clips
// come from. The all-clips table (shot/synthesis_report.h) stays as it is;
// these rows re-score the same syntheses on each group's clips.
#pragma once
#include <string>
#include <vector>

#include "synth/synthesis_eval.h"

namespace strider {

struct ContentTables {
  std::string markdown, csv;  // empty when no group has a clip
};

ContentTables content_tables(const std::vector<DatasetClip>& clips, const SynthesisEval& truth,
                             const std::vector<SynthesisEval>& evals);

}  // namespace strider
