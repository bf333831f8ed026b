#include "tools/bench_footsteps.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <set>

#include "core/log.h"
#include "synth/dataset.h"
#include "synth/footstep_net.h"
#include "synth/footsteps.h"
#include "synth/gait_phase.h"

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

// Synthesis's split (the mappers' and FootstepNet's validation walkers and
// 49's runs; the test subjects), not the autoencoders'.
std::string synthesis_role(const std::string& subject) {
  static const std::set<std::string> validation{"01", "08", "32", "38", "39", "43", "55", "49"}, test{"09", "35"};
  return test.count(subject) ? "test" : validation.count(subject) ? "validation" : "train";
}

// A clip's gait by its mean forward speed: what gait_phase.h reads it for.
enum class Gait { walk, run, other };
const char* gait_name(Gait g) { return g == Gait::walk ? "walks" : g == Gait::run ? "runs" : "other"; }

Gait clip_gait(const DatasetClip& clip, const GaitPhaseOptions& o) {
  const MatrixF c = control_rows(clip.features);
  double forward = 0;
  for (Eigen::Index t = 0; t < c.rows(); ++t) forward += std::abs(double(c(t, 1)));
  forward *= 60.0 / double(std::max<Eigen::Index>(1, c.rows()));
  return forward >= o.run_speed ? Gait::run : forward >= 0.3 ? Gait::walk : Gait::other;
}

// Which channel, at which harmonic of the waves' rate, says where a gait's
// cycle is: the resultant length R of k·ω_0* + arg c over a split's clips
// (1: every clip has the same lag; 0: the statistic says nothing).
void signal_figures(const std::vector<DatasetClip>& clips, const FootstepNet& net, const GaitPhaseOptions& o) {
  const char* channel_names[] = {"sideways", "forward", "yaw"};
  std::printf("  which control channel keeps a fixed lag to the detected steps (resultant length R, 1 = always the same lag)\n");
  std::printf("  %-10s %-5s %5s", "split", "gait", "clips");
  for (const char* name : channel_names)
    for (int k : {1, 2}) std::printf("  %8s@%d", name, k);
  std::printf("\n");
  for (const char* role : {"train", "validation"})
    for (Gait gait : {Gait::walk, Gait::run}) {
      std::complex<double> sum[3][2] = {};
      int n = 0;
      for (const DatasetClip& clip : clips) {
        if (synthesis_role(clip.subject) != role || clip_gait(clip, o) != gait) continue;
        const MatrixF c = control_rows(clip.features);
        const FootstepParams p = net.predict(c);
        const double best = best_phase(p, feature_contacts(clip.features));
        for (int ch = 0; ch < 3; ++ch)
          for (int k : {1, 2}) sum[ch][k - 1] += std::polar(1.0, k * best + std::arg(project_on_waves(c, p, ch, GaitFrames::all, o, k).c));
        ++n;
      }
      std::printf("  %-10s %-5s %5d", role, gait_name(gait), n);
      for (int ch = 0; ch < 3; ++ch)
        for (int k = 0; k < 2; ++k) std::printf("  %10.2f", n ? std::abs(sum[ch][k]) / n : 0.0);
      std::printf("\n");
    }
}

// Share of the training clips' foot-joint frames that agree with the waves
// started where gait_phase_from_control says, under options t.
double training_agreement(const std::vector<DatasetClip>& clips, const FootstepNet& net, const GaitPhaseOptions& t) {
  double ours = 0, frames = 0;
  for (const DatasetClip& clip : clips) {
    if (synthesis_role(clip.subject) != "train") continue;
    const Contacts truth = feature_contacts(clip.features);
    const MatrixF c = control_rows(clip.features);
    const FootstepParams p = net.predict(c);
    ours += double(truth.size()) * contact_agreement(square_wave_contacts(p, gait_phase_from_control(c, p, t).phase0), truth);
    frames += double(truth.size());
  }
  return frames > 0 ? ours / frames : 0;
}

void gait_phase_figures(const std::vector<DatasetClip>& clips, const std::string& net_path) {
  const FootstepNet net = load_footstep_net(net_path);
  const GaitPhaseOptions o;
  std::printf("gait phase from the replayed control (synth/gait_phase.h), FootstepNet %s\n", net_path.c_str());
  signal_figures(clips, net, o);
  // The lags: where each training clip's best start sits against its signal
  // (the validation clips' only as a check of how well they carry over).
  for (const char* role : {"train", "validation"})
    for (Gait gait : {Gait::walk, Gait::run}) {
      std::complex<double> lag = 0;
      int n = 0;
      for (const DatasetClip& clip : clips) {
        if (synthesis_role(clip.subject) != role || clip_gait(clip, o) != gait) continue;
        const MatrixF c = control_rows(clip.features);
        const FootstepParams p = net.predict(c);
        const double signal = gait == Gait::walk ? sway_phase(c, p, o) : wobble_phase(c, p, o);
        lag += std::polar(1.0, best_phase(p, feature_contacts(clip.features)) + signal);
        ++n;
      }
      std::printf("  %s lag on %d %s %s: %+.2f rad (resultant length %.2f; GaitPhaseOptions uses %+.2f)\n",
                  gait == Gait::walk ? "sway" : "wobble", n, role, gait_name(gait), std::arg(lag), n ? std::abs(lag) / n : 0.0,
                  gait == Gait::walk ? o.lag : o.run_lag);
    }
  // The floors a signal must pass before it is trusted, chosen on the training clips.
  for (double min_coherence : {0.0, 0.1, 0.2, 0.3, 0.4})
    for (double min_sway : {0.0, 5e-5, 1e-4, 2e-4, 3e-4}) {
      GaitPhaseOptions t = o;
      t.min_sway = min_sway;
      t.min_coherence = min_coherence;
      std::printf("  min sway %.0e m/frame, coherence %.1f: training clips agree %.2f %%%s\n", min_sway, min_coherence,
                  100 * training_agreement(clips, net, t), min_sway == o.min_sway && min_coherence == o.min_coherence ? " (GaitPhaseOptions)" : "");
    }
  for (int min_run_frames : {20, 40, 60, 90})
    for (double min_wobble : {0.0, 1e-4, 2e-4, 5e-4, 1e-3, 1e9}) {
      if (min_wobble > 1 && min_run_frames != o.min_run_frames) continue;
      GaitPhaseOptions t = o;
      t.min_wobble = min_wobble;
      t.min_run_frames = min_run_frames;
      std::printf("  min wobble %.0e rad/frame over %d running frames%s: training clips agree %.2f %%%s\n", min_wobble, min_run_frames,
                  min_wobble > 1 ? " (runs unread)" : "", 100 * training_agreement(clips, net, t),
                  min_wobble == o.min_wobble && min_run_frames == o.min_run_frames ? " (GaitPhaseOptions)" : "");
    }
  std::printf("  %-10s %-5s %5s %6s %7s  %s\n", "split", "gait", "clips", "frames", "phased", "agree: at 0 / from control / best start");
  for (const char* role : {"train", "validation", "test"})
    for (Gait gait : {Gait::walk, Gait::run, Gait::other}) {
      double at0 = 0, ours = 0, best = 0;
      long frames = 0;
      int n = 0, phased = 0;
      for (const DatasetClip& clip : clips) {
        if (synthesis_role(clip.subject) != role || clip_gait(clip, o) != gait) continue;
        const Contacts truth = feature_contacts(clip.features);
        const MatrixF c = control_rows(clip.features);
        const FootstepParams p = net.predict(c);
        const GaitPhase g = gait_phase_from_control(c, p, o);
        const double w = double(truth.size());
        at0 += w * contact_agreement(square_wave_contacts(p, 0.0), truth);
        ours += w * contact_agreement(square_wave_contacts(p, g.phase0), truth);
        best += w * contact_agreement(square_wave_contacts(p, best_phase(p, truth)), truth);
        frames += long(truth.size());
        ++n;
        phased += g.from_control;
      }
      if (!n) continue;
      const double f = double(frames);
      std::printf("  %-10s %-5s %5d %6ld %3d/%-3d  %.1f / %.1f / %.1f %%\n", role, gait_name(gait), n, frames, phased, n,
                  100 * at0 / f, 100 * ours / f, 100 * best / f);
    }
}

}  // namespace

int bench_footsteps(const std::string& dir, const std::string& net_path) {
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
  if (!net_path.empty()) gait_phase_figures(clips, net_path);
  return 0;
}

}  // namespace strider::bench
