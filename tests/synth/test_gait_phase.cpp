// The gait phase a replayed walk's control says (synth/gait_phase.h): where
// FootstepNet's square waves start, so that a replayed capture's feet come
// down when the capture's did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "control/script.h"
#include "synth/dataset.h"
#include "synth/footstep_net.h"
#include "synth/gait_phase.h"
#include "synth/synthesize.h"
#include "test_support.h"

using namespace strider;

namespace {

// A steady gait: half-cycles of `half` frames (Δω = π / half), τ 0.6.
FootstepParams steady(int frames, int half) {
  FootstepParams p;
  p.frames.assign(size_t(frames), {0.6, 0.6, 0.6, 0.6, M_PI / half});
  return p;
}

// A walk at `forward` m/frame whose root sways sideways by `amplitude`
// m/frame at the gait's rate, peaking `beta` rad into the waves' cycle, on
// top of a steady `drift` (a sidestep, which the local mean takes off).
MatrixF swaying(const FootstepParams& p, double forward, double amplitude, double beta, double drift = 0) {
  MatrixF c(p.size(), 3);
  double omega = 0;
  for (int t = 0; t < p.size(); ++t) {
    c(t, 0) = float(drift + amplitude * std::cos(omega - beta));
    c(t, 1) = float(forward);
    c(t, 2) = 0.f;
    omega += p.frames[size_t(t)][4];
  }
  return c;
}

// A run at `forward` m/frame whose facing wobbles by `amplitude` rad/frame
// of yaw rate at the gait's rate, peaking `beta` rad into the waves' cycle.
MatrixF wobbling(const FootstepParams& p, double forward, double amplitude, double beta) {
  MatrixF c = swaying(p, forward, 0, 0);
  double omega = 0;
  for (int t = 0; t < p.size(); ++t) {
    c(t, 2) = float(amplitude * std::cos(omega - beta));
    omega += p.frames[size_t(t)][4];
  }
  return c;
}

double circular_distance(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

}  // namespace

// ω_0 = lag − arg c: a sway that peaks β into the cycle puts the start at lag − β.
TEST(GaitPhase, AWalksSwaySetsWhereItsWavesStart) {
  const FootstepParams p = steady(600, 30);
  const GaitPhaseOptions o;
  for (double beta : {-2.5, -1.0, 0.0, 0.7, 2.0, 3.0}) {
    for (double drift : {0.0, 0.01}) {
      const GaitPhase g = gait_phase_from_control(swaying(p, 0.02, 0.002, beta, drift), p, o);
      ASSERT_TRUE(g.from_control) << beta;
      EXPECT_LT(circular_distance(g.phase0, o.lag - beta), 0.03) << "β " << beta << ", drift " << drift;
      EXPECT_NEAR(g.sway, 0.001, 1e-4) << "|c| / frames is half the sway's amplitude";
      EXPECT_GE(g.phase0, 0);
      EXPECT_LT(g.phase0, 2 * M_PI);
    }
  }
}

// Running, the facing's wobble says it instead: ω_0 = run_lag − β. Fewer
// than min_run_frames running frames are not read, and a walk's sway and a
// run's wobble in one clip are weighed by their frames.
TEST(GaitPhase, ARunsYawWobbleSetsWhereItsWavesStart) {
  const GaitPhaseOptions o;
  const FootstepParams p = steady(600, 30);
  for (double beta : {-2.5, -1.0, 0.0, 0.7, 2.0, 3.0}) {
    const GaitPhase g = gait_phase_from_control(wobbling(p, 0.05, 0.004, beta), p, o);
    ASSERT_TRUE(g.from_control) << beta;
    EXPECT_EQ(g.walking_frames, 0);
    EXPECT_EQ(g.running_frames, 600);
    EXPECT_NEAR(g.wobble, 0.002, 2e-4) << "|c| / frames is half the wobble's amplitude";
    EXPECT_LT(circular_distance(g.phase0, o.run_lag - beta), 0.03) << "β " << beta;
  }
  const FootstepParams brief = steady(o.min_run_frames - 1, 30);
  EXPECT_FALSE(gait_phase_from_control(wobbling(brief, 0.05, 0.004, 1.0), brief, o).from_control) << "too little running";
  // 300 walking frames swaying toward ω_0 = 1, then 100 running ones wobbling toward ω_0 = 2.
  const FootstepParams mixed = steady(400, 20);
  MatrixF c = swaying(mixed, 0.02, 0.002, o.lag - 1.0);
  const MatrixF run = wobbling(mixed, 0.05, 0.004, o.run_lag - 2.0);
  c.bottomRows(100) = run.bottomRows(100);
  const GaitPhase g = gait_phase_from_control(c, mixed, o);
  EXPECT_EQ(g.walking_frames, 300);
  EXPECT_EQ(g.running_frames, 100);
  EXPECT_LT(circular_distance(g.phase0, std::arg(300.0 * std::polar(1.0, 1.0) + 100.0 * std::polar(1.0, 2.0))), 0.05);
}

// The closed form against a search: the start that best lines the waves'
// phase up with the (locally de-meaned) sway, tried every 0.1°.
TEST(GaitPhase, TheClosedFormIsTheBestStartOfASearch) {
  FootstepParams p = steady(400, 25);
  for (int t = 0; t < p.size(); ++t) p.frames[size_t(t)][4] = M_PI / (20 + 10 * std::sin(t / 50.0));  // the pace varies
  MatrixF c = swaying(p, 0.015, 0.003, 1.1, 0.004);
  for (int t = 0; t < c.rows(); ++t) c(t, 0) += float(0.001 * std::sin(t * 0.37));  // and something else sways too
  const GaitPhaseOptions o;
  std::vector<double> local(size_t(c.rows()));
  for (int t = 0; t < c.rows(); ++t) {
    double sum = 0;
    int n = 0;
    for (int s = std::max(0, t - o.mean_half_width); s <= std::min(int(c.rows()) - 1, t + o.mean_half_width); ++s) sum += c(s, 0), ++n;
    local[size_t(t)] = c(t, 0) - sum / n;
  }
  double best = 0, best_score = -1e300;
  for (int k = 0; k < 3600; ++k) {
    const double w0 = 2 * M_PI * k / 3600;
    double score = 0, omega = 0;
    for (int t = 0; t < c.rows(); ++t) {
      score += local[size_t(t)] * std::cos(omega - (o.lag - w0));
      omega += p.frames[size_t(t)][4];
    }
    if (score > best_score) best_score = score, best = w0;
  }
  EXPECT_LT(circular_distance(gait_phase_from_control(c, p, o).phase0, best), 2 * M_PI / 3600 + 1e-6);
}

// The bench's view of a channel (strider-bench footsteps): at twice the
// waves' rate a projection finds what oscillates once a step (a run's forward
// speed), and its frame filter reads only the gait asked for.
TEST(GaitPhase, AProjectionReadsItsHarmonicOverTheFramesOfItsGait) {
  const FootstepParams p = steady(600, 20);
  MatrixF c = swaying(p, 0.04, 0, 0);  // 2.4 m/s: every frame runs
  double omega = 0;
  for (int t = 0; t < c.rows(); ++t) {
    c(t, 1) = float(0.04 + 0.002 * std::cos(2 * omega - 0.7));  // peaks 0.35 rad into each half-cycle
    omega += p.frames[size_t(t)][4];
  }
  const GaitPhaseOptions o;
  const WaveProjection twice = project_on_waves(c, p, 1, GaitFrames::running, o, 2);
  EXPECT_EQ(twice.frames, 600);
  EXPECT_LT(circular_distance(std::arg(twice.c), 0.7), 0.02);  // arg c = β for cos(kΩ − β)
  EXPECT_NEAR(std::abs(twice.c) / twice.frames, 0.001, 1e-4);  // half the amplitude, as for any cosine
  EXPECT_LT(std::abs(project_on_waves(c, p, 1, GaitFrames::all, o, 1).c), 0.02 * std::abs(twice.c));
  EXPECT_EQ(project_on_waves(c, p, 1, GaitFrames::walking, o, 2).frames, 0);
  EXPECT_EQ(project_on_waves(c, p, 1, GaitFrames::all, o, 2).frames, 600);
}

// No sway, nothing to say: a scripted control, a run whose facing holds
// still and an all-NaN request keep the waves' old start.
TEST(GaitPhase, WithoutSwayTheWavesStartAtZero) {
  const FootstepParams p = steady(300, 30);
  MatrixF script(300, 3);
  script.col(0).setConstant(0.005f);  // a steady sidestep
  script.col(1).setConstant(0.02f);
  script.col(2).setZero();
  for (const MatrixF& c : {script, swaying(p, 0.05, 0.003, 0.5), MatrixF(MatrixF::Constant(300, 3, NAN))}) {
    const GaitPhase g = gait_phase_from_control(c, p);
    EXPECT_FALSE(g.from_control);
    EXPECT_EQ(g.phase0, 0.0);
  }
  const GaitPhase run = gait_phase_from_control(swaying(p, 0.05, 0.003, 0.5), p);
  EXPECT_EQ(run.walking_frames, 0) << "3 m/s is a run";
  EXPECT_EQ(run.running_frames, 300);
}

// On the capture: FootstepNet's waves for the validation subjects' replayed
// controls agree with their detected contacts more often when they start
// where the control says than at 0 (strider-bench footsteps: walks 48.8 →
// 58.7 %, 49's runs 50.2 → 68.8 %).
namespace {
void expect_replays_step_with_the_capture(const std::vector<std::string>& clips, double min_frames) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  const FootstepNet net = load_footstep_net(std::filesystem::path(STRIDER_SOURCE_DIR) / "models" / "footsteps.safetensors");
  double at0 = 0, ours = 0, frames = 0;
  for (const DatasetClip& clip : load_clips(test::cmu_dir() / "asfamc")) {
    if (std::find(clips.begin(), clips.end(), clip.subject) == clips.end() &&
        std::find(clips.begin(), clips.end(), clip.name) == clips.end())
      continue;
    const Contacts truth = feature_contacts(clip.features);
    const MatrixF c = control_rows(clip.features);
    const FootstepParams p = net.predict(c);
    at0 += double(truth.size()) * contact_agreement(square_wave_contacts(p, 0.0), truth);
    SynthesisOptions replayed;
    replayed.phase_from_control = true;
    ours += double(truth.size()) * contact_agreement(footstep_contacts(p, c, replayed), truth);
    EXPECT_TRUE(footstep_contacts(p, c, SynthesisOptions{}) == square_wave_contacts(p, 0.0)) << "off unless asked for";
    frames += double(truth.size());
  }
  ASSERT_GT(frames, min_frames);
  EXPECT_GT(ours / frames, at0 / frames + 0.05) << "at 0 " << at0 / frames << ", from the control " << ours / frames;
}
}  // namespace

TEST(GaitPhase, ReplayedWalksStepWithTheCapture) { expect_replays_step_with_the_capture({"08", "39"}, 1000); }
TEST(GaitPhase, ReplayedRunsStepWithTheCapture) { expect_replays_step_with_the_capture({"49_04", "49_05"}, 200); }

// Only a replayed capture carries its gait in its control; a script's ramps
// and a gamepad's noise do not, and keep the waves at phase 0 (`synth` and
// shots ask replays_capture; eval replays captures always).
TEST(GaitPhase, OnlyAReplayedCaptureSaysWhereTheCycleIs) {
  const ReplayLoader loader = [](const std::filesystem::path&, int) {
    ControlSignal s;
    s.frames.resize(60);
    return s;
  };
  const std::string segment = "[[segment]]\nduration = 1\nforward = 1\nsideways = 0.5\n";
  EXPECT_FALSE(replays_capture(parse_control_script(segment, "s.toml", ".", loader)));
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  const std::string clip = (test::cmu_dir() / "asfamc" / "16_15.amc").string();
  EXPECT_TRUE(replays_capture(parse_control_script("replay = \"" + clip + "\"\n", "r.toml", ".", loader)));
  EXPECT_TRUE(replays_capture(parse_control_script(segment + "[[replay]]\nclip = \"" + clip + "\"\n", "m.toml", ".", loader)));
}
