#include "tools/bench_footsteps.h"

#include <cstdio>

#include "core/log.h"
#include "synth/dataset.h"
#include "synth/footsteps.h"

namespace strider::bench {

namespace {

// Agreement over all foot-joint frames of the clips with the given role.
double agreement(const std::vector<DatasetClip>& clips, const Split& split, const std::string& role,
                 const FootstepOptions& o, long* frames) {
  double same = 0;
  long n = 0;
  for (auto& clip : clips) {
    if (split.role(clip.subject) != role) continue;
    Contacts c = feature_contacts(clip.features);
    FootstepParams p = footstep_params(c, o);
    Contacts r = square_wave_contacts(p, best_phase(p, c, o), o);
    same += contact_agreement(r, c) * double(c.size());
    n += long(c.size());
  }
  if (frames) *frames = n;
  return n ? same / double(n) : 0;
}

}  // namespace

int bench_footsteps(const std::string& dir) {
  set_quiet(true);
  DatasetOptions d;
  d.skeleton_for_subject["35"] = "09.asf";
  std::vector<DatasetClip> clips = load_clips(dir, d);
  Split split;
  std::printf("footstep square waves vs detected contacts (share of foot-joint frames that agree)\n");
  double best_shift = 0, best = -1;
  for (double shift : {-0.4, -0.2, -0.1, 0.0, 0.1, 0.2, 0.4}) {
    FootstepOptions o;
    o.toe_shift = shift;
    double a = agreement(clips, split, "train", o, nullptr);
    std::printf("  toe shift %+.1f rad: train subjects %.1f %%\n", shift, 100 * a);
    if (a > best) best = a, best_shift = shift;
  }
  FootstepOptions o;
  o.toe_shift = best_shift;
  std::printf("best toe shift on the training subjects: %+.1f rad (default in FootstepOptions: %+.1f)\n", best_shift,
              FootstepOptions{}.toe_shift);
  for (const char* role : {"train", "validation", "test"}) {
    long frames = 0;
    double a = agreement(clips, split, role, FootstepOptions{}, &frames);
    std::printf("  %-10s %6ld frames: %.1f %% agree (default options)\n", role, frames, 100 * a);
  }
  return 0;
}

}  // namespace strider::bench
