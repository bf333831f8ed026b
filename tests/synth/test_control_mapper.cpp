// ControlMapper: gradients against finite differences (alone and through a
// frozen decoder, as it trains), the gather of context frames, weights files,
// and training on synthetic walks lowering the loss.
#include <gtest/gtest.h>

#include <sstream>

#include "core/check.h"
#include "core/error.h"
#include "core/files.h"
#include "motion/features.h"
#include "motion/synthetic.h"
#include "nn/loss.h"
#include "synth/control_mapper_file.h"
#include "synth/mapper_training.h"
#include "synth/model_file.h"
#include "synth/train.h"
#include "synth/transformer_ae.h"
#include "synthetic_clips.h"
#include "test_support.h"

using namespace strider;

namespace {

MatrixF random_rows(int rows, int cols, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n(0.f, 1.f);
  MatrixF m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = n(rng);
  return m;
}

// Loss 0.5‖f(x) − target‖² of the mapper alone (decoder == nullptr) or through it.
double loss_of(ControlMapper& m, Autoencoder* dec, const MatrixF& x, int batch, const MatrixF& target,
               const std::vector<double>* sigma = nullptr) {
  MatrixF z, y;
  ControlMapper::Work w;
  m.forward(x, batch, z, w, sigma);
  if (dec) dec->decode(z, batch, y, *dec->make_workspace(), nullptr);
  const MatrixF& out = dec ? y : z;
  return 0.5 * (out - target).cast<double>().squaredNorm();
}

void check_gradients(ControlMapper& m, Autoencoder* dec, const MatrixF& x, int batch, const MatrixF& target,
                     const std::vector<double>* sigma = nullptr) {
  MatrixF z, y, dz;
  for (auto* p : m.params()) p->zero_grad();
  ControlMapper::Work w;
  m.forward(x, batch, z, w, sigma);
  if (dec) {
    std::unique_ptr<Autoencoder::Workspace> ws = dec->make_workspace();
    dec->decode(z, batch, y, *ws, nullptr);
    MatrixF dy = y - target;
    dec->decode_input_gradient(dy, batch, dz, *ws);
  } else {
    dz = z - target;
  }
  m.backward(dz, w);
  // Float forward passes and ReLU kinks within ±h of a sample make a few
  // differences unreliable: allow one in ten to miss, never a systematic error.
  int checked = 0, missed = 0;
  std::string misses;
  for (auto* p : m.params()) {
    for (Eigen::Index i = 0; i < p->value.size(); i += 31) {
      float keep = p->value.data()[i];
      const float h = 1e-3f;  // small: a ReLU kink inside ±h breaks the difference
      p->value.data()[i] = keep + h;
      double up = loss_of(m, dec, x, batch, target, sigma);
      p->value.data()[i] = keep - h;
      double down = loss_of(m, dec, x, batch, target, sigma);
      p->value.data()[i] = keep;
      double numeric = (up - down) / (2 * h), analytic = p->grad.data()[i];
      if (std::abs(analytic - numeric) > 1e-2 * std::max(1.0, std::abs(numeric))) {
        ++missed;
        misses += " " + p->name + "[" + std::to_string(i) + "] " + std::to_string(analytic) + " vs " + std::to_string(numeric);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
  EXPECT_LE(missed, checked / 10) << missed << " of " << checked << ":" << misses;
}

}  // namespace

TEST(ControlMapper, GradientsMatchFiniteDifferences) {
  ControlMapperConfig c;
  c.latent = 5;
  c.stride = 2;
  c.context = 2;
  c.hidden = {12, 8};
  ControlMapper m(c);
  m.init(3);
  MatrixF x = random_rows(2 * 8, kMapperChannels, 1), target = random_rows(2 * 4, 5, 2);
  check_gradients(m, nullptr, x, 2, target);
  c.relu_output = true;
  ControlMapper r(c);
  r.init(4);
  check_gradients(r, nullptr, x, 2, target);
  c.latent_sigma = 3;  // the low-pass and its adjoint (1.5 steps at stride 2)
  ControlMapper s(c);
  s.init(5);
  check_gradients(s, nullptr, x, 2, target);
  // A σ per step, as synthesis narrows the low-pass on runs (one sequence).
  const std::vector<double> sigma{1.5, 1.5, 1.0, 0.75};
  check_gradients(s, nullptr, x.topRows(8), 1, target.topRows(4), &sigma);
  MatrixF z;
  ControlMapper::Work w;
  EXPECT_THROW(s.forward(x, 2, z, w, &sigma), InternalError) << "a per-step σ is for one sequence";
  EXPECT_THROW(m.forward(x.topRows(8), 1, z, w, &sigma), InternalError) << "a mapper without a low-pass";
}

TEST(ControlMapper, APerStepSigmaEqualToTheTrainedOneChangesNothing) {
  ControlMapperConfig c;
  c.latent = 6;
  c.stride = 2;
  c.hidden = {16};
  c.latent_sigma = 4;
  ControlMapper m(c);
  m.init(2);
  const MatrixF x = random_rows(120, kMapperChannels, 3);
  const std::vector<double> sigma(60, 2.0);  // σ₀ / stride in steps
  MatrixF a, b;
  ControlMapper::Work w;
  m.forward(x, 1, a, w);
  m.forward(x, 1, b, w, &sigma);
  EXPECT_EQ(a, b);
}

TEST(ControlMapper, GradientsThroughAFrozenDecoderMatchFiniteDifferences) {
  TransformerAEConfig tc;
  tc.dim = 8;
  tc.heads = 2;
  tc.ff = 16;
  tc.encoder_layers = tc.decoder_layers = 1;
  tc.latent = 4;
  tc.max_time = 12;
  TransformerAE ae(tc);
  ae.init(5);
  ControlMapperConfig c = mapper_config_for(ae, 2);
  c.hidden = {10, 6};
  c.latent_sigma = 2;
  ControlMapper m(c);
  m.init(6);
  MatrixF x = random_rows(2 * 12, kMapperChannels, 7), target = random_rows(2 * 12, kFeatures, 8);
  check_gradients(m, &ae, x, 2, target);
}

TEST(ControlMapper, EachStepSeesItsFramesAndContextClampedAtTheEnds) {
  ControlMapperConfig c;
  c.latent = 3;
  c.stride = 2;
  c.context = 1;
  c.hidden = {4};
  ControlMapper m(c);
  m.init(1);
  // Frames 0..5 of one sequence: changing frame 5 may only move the last step.
  MatrixF x = random_rows(6, kMapperChannels, 9), z1, z2;
  ControlMapper::Work work;
  m.forward(x, 1, z1, work);
  x.row(5).array() += 1.f;
  m.forward(x, 1, z2, work);
  ASSERT_EQ(z1.rows(), 3);
  EXPECT_EQ(z1.row(0), z2.row(0)) << "step 0 covers frames 0-1 and context -1 (clamped to 0) and 2";
  EXPECT_EQ(z1.row(1), z2.row(1)) << "step 1 covers frames 1-4";
  EXPECT_NE(z1.row(2), z2.row(2));
  EXPECT_THROW(m.forward(random_rows(5, kMapperChannels, 1), 1, z1, work), InternalError) << "5 frames are not a multiple of the stride";
}

TEST(ControlMapper, WeightsFileRoundTripsAndNamesItsAutoencoder) {
  test::ScratchDir dir;
  ControlMapperConfig c;
  c.hidden = {16, 8};
  c.relu_output = true;
  c.latent_sigma = 4;
  ControlMapper m(c);
  m.init(11);
  save_control_mapper(dir / "sub" / "map.safetensors", m, dir / "sub" / "ae" / "tae.safetensors", {{"note", "test"}});
  MapperFile f = load_control_mapper(dir / "sub" / "map.safetensors");
  EXPECT_EQ(f.mapper.config_json(), m.config_json());
  EXPECT_EQ(std::filesystem::weakly_canonical(f.autoencoder), std::filesystem::weakly_canonical(dir / "sub" / "ae" / "tae.safetensors"));
  // Containment (issue 13): an autoencoder outside the mapper's folder (and
  // the working folder) is refused by field; a copy beside the mapper loads.
  save_control_mapper(dir / "sub" / "map.safetensors", m, dir / "tae.safetensors", {{"note", "test"}});
  write_file_atomic(dir / "tae.safetensors", "x");
  EXPECT_NE(test::input_error_of([&] { load_control_mapper(dir / "sub" / "map.safetensors"); }).find("__metadata__.autoencoder"),
            std::string::npos);
  write_file_atomic(dir / "sub" / "tae.safetensors", "x");
  std::filesystem::remove(dir / "tae.safetensors");
  EXPECT_EQ(load_control_mapper(dir / "sub" / "map.safetensors").autoencoder, dir / "sub" / "tae.safetensors");
  EXPECT_EQ(f.info["note"], "test");
  MatrixF x = random_rows(240, kMapperChannels, 2), a, b;
  ControlMapper::Work work;
  m.forward(x, 1, a, work);
  f.mapper.forward(x, 1, b, work);
  EXPECT_EQ(a, b);
  // Another kind of weights file is refused by name.
  TransformerAEConfig tc;
  tc.dim = 8;
  tc.heads = 2;
  tc.ff = 8;
  TransformerAE ae(tc);
  ae.init(1);
  Normalization norm{std::vector<float>(kFeatures, 0.f), std::vector<float>(kFeatures, 1.f)};
  save_model(dir / "tae.safetensors", ae, norm, {});
  try {
    load_control_mapper(dir / "tae.safetensors");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("strider-controlmapper-1"), std::string::npos) << e.what();
  }
}

TEST(ControlMapper, TrainingAgainstAFrozenDecoderLowersTheLossAndLeavesTheDecoder) {
  test::ScratchDir dir;
  std::vector<DatasetClip> clips;
  const char* names[] = {"01_01", "01_02", "01_03", "02_01"};
  for (int i = 0; i < 4; ++i) clips.push_back(test::walking_clip(names[i], 300, 0.8 + 0.3 * i, 0.2 * (i - 1)));
  // A small TransformerAE trained briefly on the walks: a decoder worth mapping into.
  Normalization norm;
  WindowSet w = make_windows(clips, {0, 1, 2, 3});
  norm.fit(w.data);
  norm.apply(w.data);
  TrainOptions ao;
  ao.model = {{"kind", "tae"}, {"dim", 16}, {"heads", 2}, {"ff", 32}, {"encoder_layers", 1}, {"decoder_layers", 1}, {"latent", 8}};
  ao.out = dir / "tae.safetensors";
  ao.epochs = 30;
  ao.batch = 2;
  ao.lr = 3e-3;
  train_autoencoder(ao, w, WindowSet{}, norm);
  const std::string before = read_file(dir / "tae.safetensors");
  Split split;
  split.validation = {"02"};
  split.test = {};
  MapperTraining t;
  t.autoencoder = dir / "tae.safetensors";
  t.out = dir / "map.safetensors";
  t.context = 4;
  t.epochs = 8;
  t.batch = 2;
  t.lr = 1e-3;
  MapperTrainResult r = train_control_mapper(clips, split, t);
  EXPECT_EQ(r.epochs_run, 8);
  std::string csv = read_file(dir / "map.csv");
  ASSERT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9) << csv;
  // Training loss of the last epoch below the first.
  std::vector<double> train;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) train.push_back(std::stod(line.substr(line.find(',') + 1)));
  EXPECT_LT(train.back(), 0.8 * train.front()) << csv;
  EXPECT_EQ(read_file(dir / "tae.safetensors"), before) << "the decoder stays frozen";
  MapperFile f = load_control_mapper(t.out);
  EXPECT_EQ(f.info["epoch"].get<int>(), r.best_epoch);
  EXPECT_GT(r.best_validation_constraint, 0) << "the validation costs are measured even without the constraint loss";

  // The refinement's costs as a loss (issue 12, item 4): the same run with
  // them ends with far lower costs on the unseen walk, and the epoch is
  // chosen by the sum.
  t.out = dir / "map_constrained.safetensors";
  t.constraint_loss = 1;
  MapperTrainResult rc = train_control_mapper(clips, split, t);
  EXPECT_LT(rc.best_validation_constraint, 0.7 * r.best_validation_constraint)
      << rc.best_validation_constraint << " vs " << r.best_validation_constraint;
  EXPECT_NEAR(rc.best_validation, rc.best_validation_mse + rc.best_validation_constraint, 1e-9);
  EXPECT_EQ(read_file(dir / "tae.safetensors"), before);
  csv = read_file(dir / "map_constrained.csv");
  EXPECT_NE(csv.find("train_constraint,validation_constraint"), std::string::npos) << csv;
}
