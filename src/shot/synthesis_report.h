// `strider eval` output for control → motion: the table of
// synth/synthesis_eval.h as Markdown (printed and written) and CSV (one row
// per synthesizer, ground truth first; synthesis_clips.csv per clip), and a PNG of the requested vs the
// achieved control of one clip for every synthesizer.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "synth/synthesis_eval.h"

namespace strider {

struct SynthesisReport {
  std::string markdown;
  std::vector<std::filesystem::path> files;
};

// `clips` are the evaluation clips (`evals` hold their syntheses in the same
// order); `figure_clip` picks the clip the figure shows (-1: the longest).
SynthesisReport write_synthesis_report(const std::vector<DatasetClip>& clips, const SynthesisEval& truth,
                                       const std::vector<SynthesisEval>& evals, const std::filesystem::path& out_dir,
                                       int figure_clip = -1);

std::string synthesis_markdown(const std::vector<DatasetClip>& clips, const SynthesisEval& truth,
                               const std::vector<SynthesisEval>& evals);
std::string synthesis_csv(const SynthesisEval& truth, const std::vector<SynthesisEval>& evals);
// One row per clip and synthesizer (ground truth first), every metric.
std::string synthesis_clips_csv(const SynthesisEval& truth, const std::vector<SynthesisEval>& evals);
// The `count` clips with the largest MPJPE for each synthesizer, as a list.
std::string worst_clips_markdown(const std::vector<SynthesisEval>& evals, int count);

}  // namespace strider
