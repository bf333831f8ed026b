// strider-bench threads: each stage (synthesis with refinement, a training
// step, body fitting, skinning, a rendered frame) and three whole commands
// (synth of the demo script, export of a clip to glTF, a one-frame
// `view --body`), timed with 1 and 2
// threads on a quiet machine and beside two and four busy processes that
// this benchmark starts and stops itself. Prints the times, each stage's
// slowdown beside four busy processes (fair share on 2 cores is about 3×;
// issue 14's bound is 4×) and the 2-thread / 1-thread ratio (never above 1),
// next to each stage's noise floor: a second 1-thread arm, run in turn with
// the other two, against the first (A/A). A sign test over each cell's
// rounds (tools/bench_stats.h) stars the cells where 2 threads ran the
// slowest of a round more often than chance allows (docs/threads.md).
// A reference row times the training step as it ran before its passes were
// cut into groups of windows (synth/transformer_ae.h), side by side in the
// same run; the worst figures leave it out.
#pragma once
#include <string>

namespace strider::bench {

int bench_threads(const std::string& data, const std::string& models, int repeat, const std::string& only = "");

}  // namespace strider::bench
