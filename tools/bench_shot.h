// strider-bench shot: the renderer on a shot's body frames (the demo's
// TransformerAE subject), against the targets, all in one run:
//   renderer rays/s vs a raw Embree loop over the same rays   (≥ 0.70)
//   skinning + scene update share of the frame time            (≤ 5 %)
//   preview 640x360 frames per second, one body               (≥ 20)
//   final 1280x720 at 16 spp, seconds per frame                (≤ 2)
//   with --demo: scenes/demo.toml end to end                   (≤ 180 s)
#pragma once
#include <string>
#include <vector>

#include "render/embree_scene.h"
#include "render/renderer.h"

namespace strider::bench {

int bench_shot(const std::string& shot, int frames, bool demo);

// A bare Embree loop (rtcIntersect1 / rtcOccluded1 over TBB) over recorded rays; seconds.
double raw_trace(const EmbreeScene& scene, const std::vector<RayRecord>& rays);
// The same rays through Embree's stream API, 256 per call, as the renderer traces them; seconds.
double raw_trace_streams(const EmbreeScene& scene, const std::vector<RayRecord>& rays);

}  // namespace strider::bench
