// Long synthesis: windows that cover any length, the root that follows the
// control exactly, blending that hides the seams hard cuts show, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"
#include "synth/control_mapper_file.h"
#include "synth/conv_ae.h"
#include "synth/model_file.h"
#include "synth/model_registry.h"
#include "synth/synthesis_eval.h"
#include "synth/synthesize.h"
#include "synth/synthesizer.h"
#include "synth/transformer_ae.h"
#include "synthetic_clips.h"
#include "test_support.h"

using namespace strider;

namespace {

// An untrained but complete pipeline: windows of an untrained decoder
// disagree with each other, which is what makes seams visible.
Pipeline tiny_pipeline(const std::string& kind) {
  Pipeline p;
  if (kind == "tae") {
    TransformerAEConfig tc;
    tc.dim = 16;
    tc.heads = 2;
    tc.ff = 32;
    tc.encoder_layers = tc.decoder_layers = 1;
    tc.latent = 8;
    p.autoencoder.model = std::make_unique<TransformerAE>(tc);
  } else {
    ConvAEConfig cc;
    cc.channels = 16;
    cc.kernel = 5;
    p.autoencoder.model = std::make_unique<ConvAE>(cc);
  }
  p.autoencoder.model->init(1);
  p.autoencoder.norm = {std::vector<float>(kFeatures, 0.f), std::vector<float>(kFeatures, 1.f)};
  p.autoencoder.norm.std[kFeatVelZ] = 0.02f;
  p.autoencoder.norm.std[kFeatYaw] = 0.02f;
  ControlMapperConfig c = mapper_config_for(*p.autoencoder.model, 4);
  c.hidden = {32, 16};
  p.mapper.mapper = ControlMapper(c);
  p.mapper.mapper.init(2);
  p.footsteps = FootstepNet({8, 5, 3});
  p.footsteps.init(3);
  p.footsteps.in_norm = {{0, 0.02f, 0}, {0.01f, 0.01f, 0.01f}};
  p.footsteps.out_norm = {{0.5f, 0.5f, 0.5f, 0.5f, 0.1f}, {0.1f, 0.1f, 0.1f, 0.1f, 0.02f}};
  p.name = kind;
  return p;
}

MatrixF walk_control(int frames) {
  MatrixF c(frames, 3);
  for (int t = 0; t < frames; ++t) {
    c(t, 0) = 0.002f * std::sin(t * 0.01f);
    c(t, 1) = 0.02f + 0.01f * std::sin(t * 0.003f);  // 1.2 ± 0.6 m/s
    c(t, 2) = 0.004f * std::cos(t * 0.005f);
  }
  return c;
}

// Largest root-local joint jump from one frame to the next around `frames`.
double jump_at(const Features& f, int t) {
  double worst = 0;
  for (int s = t - 1; s <= t; ++s)
    for (int k = 3; k < 66; ++k) {
      double a = f.row(s + 1)[k] - 2 * f.row(s)[k] + f.row(s - 1)[k];
      worst = std::max(worst, std::abs(a));
    }
  return worst;
}

}  // namespace

TEST(Synthesis, WindowsCoverAnyLengthAndEndOnTheLastFrame) {
  EXPECT_EQ(window_starts(240, 240, 180, 1), std::vector<int>{0});
  EXPECT_EQ(window_starts(100, 240, 180, 1), std::vector<int>{0});
  EXPECT_EQ(window_starts(600, 240, 180, 1), (std::vector<int>{0, 180, 360}));
  for (int frames : {241, 421, 600, 601, 1000, 3600})
    for (int stride : {1, 2}) {
      int padded = (frames + stride - 1) / stride * stride;
      std::vector<int> s = window_starts(padded, 240, 180, stride);
      EXPECT_EQ(s.front(), 0);
      EXPECT_EQ(s.back() + 240, padded) << frames;
      for (size_t k = 1; k < s.size(); ++k) {
        EXPECT_LE(s[k] - s[k - 1], 180) << "no more than the hop apart, so windows overlap";
        EXPECT_GT(s[k], s[k - 1]);
        EXPECT_EQ(s[k] % stride, 0);
      }
    }
}

TEST(Synthesis, RootFollowsTheControlExactlyAtAnyLength) {
  for (const char* kind : {"tae", "convae"}) {
    Pipeline p = tiny_pipeline(kind);
    for (int frames : {1, 37, 240, 601, 1500}) {
      MatrixF c = walk_control(frames);
      Synthesis s = synthesize(p, c);
      ASSERT_EQ(s.features.frames(), frames) << kind;
      ASSERT_EQ(int(s.contacts.size()), frames);
      for (int t = 0; t < frames; ++t) {
        for (int k = 0; k < 3; ++k) ASSERT_EQ(s.features.row(t)[kFeatVelX + k], double(c(t, k)));
        for (int j = 0; j < 4; ++j) ASSERT_EQ(s.features.row(t)[kFeatContacts + j], s.contacts[size_t(t)][size_t(j)]);
        for (int k = 0; k < kFeatures; ++k) ASSERT_TRUE(std::isfinite(s.features.row(t)[k])) << kind << " frame " << t << " column " << k;
      }
      // Integrated, the root travels the requested distance and turns the
      // requested angle: each step moves it by |(sideways, forward)| whatever
      // the heading, and the heading is the sum of the turns.
      std::vector<RootFrame> root = integrate_root(s.features);
      ASSERT_EQ(int(root.size()), frames);
      double travelled = 0, requested = 0, turned = 0;
      for (int t = 0; t + 1 < frames; ++t) {
        travelled += glm::length(root[size_t(t) + 1].position - root[size_t(t)].position);
        requested += std::hypot(double(c(t, 0)), double(c(t, 1)));
        turned += double(c(t, 2));
      }
      EXPECT_NEAR(travelled, requested, 1e-6 * (1 + requested)) << kind << " " << frames;
      EXPECT_NEAR(root.back().heading - root.front().heading, turned, 1e-6) << kind << " " << frames;
      ASSERT_EQ(integrate_features(s.features).frames(), frames);
    }
  }
}

TEST(Synthesis, IsDeterministic) {
  Pipeline p = tiny_pipeline("tae");
  MatrixF c = walk_control(700);
  Synthesis a = synthesize(p, c), b = synthesize(p, c);
  EXPECT_EQ(a.features.values, b.features.values);
}

// The refinement decodes its windows in parallel, each on its own
// workspace (synthesize.cpp, WindowDecoder): the same bits whichever thread
// takes a window, on one thread or two.
TEST(Synthesis, RefinedWindowsGiveTheSameBitsOnAnyThreadCount) {
  for (const char* kind : {"tae", "convae"}) {
    Pipeline p = tiny_pipeline(kind);
    MatrixF c = walk_control(700);
    SynthesisOptions o;
    o.constrain.enabled = true;
    o.constrain.iterations = 4;
    Synthesis s[2];
    for (int threads : {1, 2}) {
      set_thread_count(threads);
      s[threads - 1] = synthesize(p, c, o);
    }
    set_thread_count(0);
    ASSERT_GE(s[0].window_starts.size(), 3u) << kind;
    EXPECT_EQ(s[0].features.values, s[1].features.values) << kind;
  }
}

TEST(Synthesis, BlendingHidesTheSeamsThatHardCutsShow) {
  // A decoder whose output drifts with the position inside its window (a
  // smooth, strong positional ramp) restarts that drift at every window:
  // the worst case for seams, and the one blending must hide.
  Pipeline p = tiny_pipeline("tae");
  int ramps = 0;
  for (auto* param : p.autoencoder.model->params())
    if (param->name.find("decoder") != std::string::npos && param->value.rows() == 240 && ++ramps)
      for (Eigen::Index t = 0; t < 240; ++t)
        for (Eigen::Index k = 0; k < param->value.cols(); ++k) param->value(t, k) = float(t) / 240 * (k % 2 ? 2.f : -2.f);
  ASSERT_EQ(ramps, 1) << "the decoder's positional table";
  MatrixF c = walk_control(1200);
  // Blending alone: the refinement after it (on by default) would smooth
  // this made-up decoder's cuts in its own way.
  SynthesisOptions blended;
  blended.constrain.enabled = false;
  SynthesisOptions cut = blended;
  cut.overlap = 0;
  cut.hop = 240;
  Synthesis hard = synthesize(p, c, cut), soft = synthesize(p, c, blended);
  ASSERT_GE(hard.window_starts.size(), 5u);
  // At a hard cut the pose jumps; blended, the same place is as smooth as inside.
  double hard_jump = 0, soft_jump = 0;
  for (size_t k = 1; k + 1 < hard.window_starts.size(); ++k) hard_jump = std::max(hard_jump, jump_at(hard.features, hard.window_starts[k]));
  for (auto [a, b] : soft.blends)
    for (int t = a; t < b; ++t) soft_jump = std::max(soft_jump, jump_at(soft.features, t));
  EXPECT_GT(hard_jump, 3 * soft_jump) << "hard " << hard_jump << " blended " << soft_jump;
  // The seam measure: the same frames, with and without a seam on them.
  SynthesisOptions cut_shifted = cut, soft_shifted = blended;
  cut_shifted.phase = 120;
  soft_shifted.phase = 90;
  Synthesis hard2 = synthesize(p, c, cut_shifted), soft2 = synthesize(p, c, soft_shifted);
  SeamSums hs, ss;
  hs.add(hard.features, hard.blends, hard2.features, hard2.blends);
  ss.add(soft.features, soft.blends, soft2.features, soft2.blends);
  EXPECT_GT(hs.ratio().accel, 2.0) << "the seam measure sees hard cuts";
  EXPECT_LT(ss.ratio().accel, hs.ratio().accel / 4) << "blending hides most of even this decoder's seams";
  RecordProperty("seam_accel_ratio_hard", std::to_string(hs.ratio().accel));
  RecordProperty("seam_accel_ratio_blended", std::to_string(ss.ratio().accel));
  EXPECT_GT(ss.frames, 100);
}

TEST(Synthesis, BadOptionsAndControlAreClearErrors) {
  Pipeline p = tiny_pipeline("convae");
  SynthesisOptions o;
  o.hop = 181;
  EXPECT_THROW(synthesize(p, walk_control(300), o), InputError) << "odd hop with the ConvAE's stride 2";
  EXPECT_THROW(synthesize(p, MatrixF(0, 3)), InputError);
  o = {};
  o.overlap = 200;
  EXPECT_THROW(synthesize(p, walk_control(300), o), InputError);
}

TEST(Synthesis, ControlFollowingOfMocapAgainstItsOwnControlIsZero) {
  // Features computed from motion, then re-derived from their integration:
  // the root the body implies is the root the features carry.
  Pipeline p = tiny_pipeline("tae");
  Synthesis s = synthesize(p, walk_control(400));
  Features mocap = compute_features(integrate_features(s.features));
  MatrixF own(mocap.frames(), 3);
  for (int t = 0; t < mocap.frames(); ++t)
    for (int k = 0; k < 3; ++k) own(t, k) = float(mocap.row(t)[kFeatVelX + k]);
  ControlFollowing f = control_following(mocap, own);
  EXPECT_LT(f.forward_cm_s, 0.5);
  EXPECT_LT(f.turn_deg_s, 0.5);
  // The untrained decoder's body does not go where its root is told.
  ControlFollowing g = control_following(s.features, walk_control(400));
  EXPECT_GT(g.forward_cm_s + g.sideways_cm_s + g.turn_deg_s, 1.0);
}

// Model-loading error paths (issue 16): a mapper whose latent does not fit
// its autoencoder, and a mapper file that names another kind than the
// synthesizer asked for, are errors naming the file and the field.
TEST(Synthesis, AMismatchedPipelineIsALocatedError) {
  test::ScratchDir dir;
  Pipeline tae = tiny_pipeline("tae"), convae = tiny_pipeline("convae");
  save_model(dir / "tae.safetensors", *tae.autoencoder.model, tae.autoencoder.norm, {});
  save_model(dir / "convae.safetensors", *convae.autoencoder.model, convae.autoencoder.norm, {});
  save_footstep_net(dir / "footsteps.safetensors", tae.footsteps, {});
  // The ConvAE's mapper (latent 16 every 2 frames) against the TAE (8 every frame).
  save_control_mapper(dir / "tae_mapper.safetensors", convae.mapper.mapper, dir / "tae.safetensors", {});
  try {
    load_pipeline(dir / "tae_mapper.safetensors", dir / "footsteps.safetensors");
    ADD_FAILURE() << "a mapper that does not fit its autoencoder loaded";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tae_mapper.safetensors: __metadata__.autoencoder: the mapper's latent (16 every 2 frames) does not fit"),
              std::string::npos)
        << msg;
  }
  // A tae_mapper that names the ConvAE: the TAE synthesizer refuses it by name.
  save_control_mapper(dir / "tae_mapper.safetensors", convae.mapper.mapper, dir / "convae.safetensors", {});
  SynthesizerPaths paths;
  paths.models = dir.path();
  try {
    Synthesizer synth("tae", paths);
    ADD_FAILURE() << "a tae_mapper naming a ConvAE loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("names a convae autoencoder, expected tae"), std::string::npos) << e.what();
  }
}

// eval scores the refined and the foot-locked rows from one set of
// syntheses (locking only post-processes them): each row must be what its
// own evaluation gives, to the bit, or the table would hide a change.
TEST(Synthesis, TheLockedRowFromTheSameSynthesesEqualsItsOwnEvaluation) {
  test::ScratchDir dir;
  Pipeline p = tiny_pipeline("tae");
  save_model(dir / "tae.safetensors", *p.autoencoder.model, p.autoencoder.norm, {});
  save_footstep_net(dir / "footsteps.safetensors", p.footsteps, {});
  save_control_mapper(dir / "tae_mapper.safetensors", p.mapper.mapper, dir / "tae.safetensors", {});
  SynthesizerPaths paths;
  paths.models = dir.path();
  const Synthesizer synth("tae", paths);
  const std::vector<DatasetClip> clips = {test::walking_clip("09_01", 150, 1.2, 0.2), test::walking_clip("09_02", 230, 1.6, -0.1)};
  const Normalization norm{std::vector<float>(kFeatures, 0.f), std::vector<float>(kFeatures, 1.f)};
  SynthesisOptions o;
  o.constrain.iterations = 3;
  const auto [made, locked] = evaluate_synthesizer_and_locked(synth, clips, norm, o);
  SynthesisOptions lock = o;
  lock.lock_feet = true;
  const SynthesisEval alone[2] = {evaluate_synthesizer(synth, clips, norm, o), evaluate_synthesizer(synth, clips, norm, lock)};
  const SynthesisEval* pair[2] = {&made, &locked};
  for (int r = 0; r < 2; ++r) {
    const SynthesisEval &a = *pair[r], &b = alone[r];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.label, b.label);
    ASSERT_EQ(a.clips.size(), clips.size());
    for (size_t c = 0; c < clips.size(); ++c) EXPECT_TRUE(a.clips[c].values == b.clips[c].values) << a.name << " clip " << c;
    const MotionMetrics &m = a.motion, &n = b.motion;
    for (auto [x, y] : {std::pair{m.mpjpe_cm, n.mpjpe_cm}, {m.accel_cm, n.accel_cm}, {m.skate_ratio, n.skate_ratio}, {m.feet_down, n.feet_down},
                        {a.control.sideways_cm_s, b.control.sideways_cm_s}, {a.seams.accel, b.seams.accel}, {a.seams.msd, b.seams.msd}})
      EXPECT_EQ(x, y) << a.name;
    ASSERT_EQ(a.per_clip.size(), b.per_clip.size());
    for (size_t c = 0; c < a.per_clip.size(); ++c) EXPECT_EQ(a.per_clip[c].motion.skate_cm_s, b.per_clip[c].motion.skate_cm_s);
  }
  EXPECT_EQ(made.name, "tae");
  EXPECT_EQ(locked.name, "tae+lock");
  EXPECT_FALSE(made.clips[1].values == locked.clips[1].values) << "locking moved no foot: the rows would not tell it apart";
}

// The hips' horizontal offset is a channel the decoder never learns (it is
// 0 in every training frame), and its frame-to-frame noise becomes root
// velocity error (synthesize.h step 6). The filter takes the noise out of
// that channel and touches nothing else.
TEST(Synthesis, HipsJitterFilterSmoothsOnlyTheHipsOffset) {
  Pipeline p = tiny_pipeline("tae");
  MatrixF c = walk_control(500);
  SynthesisOptions off;
  off.hips_sigma = 0;
  Synthesis raw = synthesize(p, c, off), filtered = synthesize(p, c);
  auto roughness = [](const Features& f, int column) {
    double sum = 0;
    for (int t = 1; t + 1 < f.frames(); ++t) sum += std::pow(f.row(t + 1)[column] - 2 * f.row(t)[column] + f.row(t - 1)[column], 2);
    return std::sqrt(sum / (f.frames() - 2));
  };
  for (int column : {3 + 3 * kHips, 5 + 3 * kHips}) {
    const double before = roughness(raw.features, column), after = roughness(filtered.features, column);
    EXPECT_GT(before, 0) << "the untrained decoder's hips move";
    EXPECT_LT(after, 0.5 * before) << "column " << column;
  }
  for (int t = 0; t < raw.features.frames(); ++t)
    for (int k = 0; k < kFeatures; ++k) {
      if (k == 3 + 3 * kHips || k == 5 + 3 * kHips) continue;
      ASSERT_EQ(raw.features.row(t)[k], filtered.features.row(t)[k]) << t << " " << k;
    }
  // Root velocity from the hips' ground projection follows the request
  // better once the offset's noise is gone.
  EXPECT_LT(control_following(filtered.features, c).forward_cm_s, control_following(raw.features, c).forward_cm_s);
}

// Adam on a cost whose planted-foot set changes as feet cross 5 cm does not
// descend monotonically; the refinement keeps the best latent it visits, so
// the result never costs more than the mapper's own, however large the step.
TEST(Synthesis, RefinementReturnsTheBestLatentItVisits) {
  Pipeline p = tiny_pipeline("tae");
  MatrixF c = walk_control(300);
  for (double step : {0.015, 0.5, 3.0}) {
    SynthesisOptions o;
    o.constrain.step = step;
    o.constrain.iterations = 12;
    Synthesis s = synthesize(p, c, o);
    EXPECT_LE(s.after.total(o.constrain.weights), s.before.total(o.constrain.weights)) << "step " << step;
  }
}

// The prior (--constrain-prior) is what holds the refined latent near the
// mapper's: without it the costs fall furthest; heavy, they fall far less
// (Adam's steps have the same size whatever the weight, so the latent still
// moves: the prior bounds how far a step may go before it costs more than
// it gains).
TEST(Synthesis, TheLatentPriorHoldsTheRefinementNearTheMappersLatent) {
  Pipeline p = tiny_pipeline("tae");
  MatrixF c = walk_control(300);
  auto gain = [&](double prior) {
    SynthesisOptions o;
    o.constrain.iterations = 12;
    o.constrain.prior = prior;
    const Synthesis s = synthesize(p, c, o);
    return s.before.total(o.constrain.weights) - s.after.total(o.constrain.weights);
  };
  const double free = gain(0), shipped = gain(refinement_prior("tae", ConstrainOptions{})), held = gain(1e6);
  EXPECT_GT(free, 0);
  EXPECT_GE(free, shipped);
  EXPECT_LT(held, 0.5 * free) << "free " << free << ", held " << held;
}

// Without --constrain-prior each kind refines with the prior its registry
// entry names (chosen per kind on validation, docs/synthesis.md); given, the
// option holds for every kind.
TEST(Synthesis, EachKindRefinesWithItsOwnPriorUnlessOneIsGiven) {
  const MatrixF c = walk_control(300);
  for (const std::string kind : {"tae", "convae"}) {
    Pipeline p = tiny_pipeline(kind);
    auto body = [&](std::optional<double> prior) {
      SynthesisOptions o;
      o.constrain.iterations = 12;
      o.constrain.prior = prior;
      return synthesize(p, c, o).features.values;
    };
    const double own = find_model_kind(kind)->refinement_prior;
    EXPECT_EQ(refinement_prior(kind, ConstrainOptions{}), own) << kind;
    EXPECT_TRUE(body(std::nullopt) == body(own)) << kind;
    EXPECT_FALSE(body(std::nullopt) == body(own + 1e4)) << kind;
  }
  EXPECT_NE(find_model_kind("tae")->refinement_prior, find_model_kind("convae")->refinement_prior)
      << "the kinds were chosen apart on validation; if they agree again, one default serves";
}

// Finite weights can still overflow (load rejects NaN and infinite ones,
// core/safetensors): a decoder that writes a non-finite value is a located
// error, never a NaN body handed to foot locking, the renderer or a file.
TEST(Synthesis, ADecoderThatOverflowsIsALocatedError) {
  Pipeline p = tiny_pipeline("tae");
  p.source = "models/broken_mapper.safetensors";
  for (nn::Param<float>* w : p.autoencoder.model->params()) w->value.setConstant(3e37f);
  try {
    synthesize(p, walk_control(100));
    ADD_FAILURE() << "a non-finite body was returned";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("models/broken_mapper.safetensors: synthesis: the tae decoder produced a non-finite value at frame", 0), 0u) << msg;
  }
}
