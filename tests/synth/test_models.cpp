#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "core/error.h"
#include "core/parallel.h"
#include "core/safetensors.h"
#include "nn/loss.h"
#include "synth/conv_ae.h"
#include "synth/model_file.h"
#include "synth/model_registry.h"
#include "synth/train.h"
#include "synth/transformer_ae.h"
#include "synth_fixtures.h"
#include "test_support.h"

using namespace strider;

namespace {
TransformerAEConfig small_tae() {
  TransformerAEConfig c;
  c.dim = 32;
  c.ff = 64;
  c.latent = 16;
  c.encoder_layers = c.decoder_layers = 1;
  return c;
}
Normalization fake_norm() {
  Normalization n;
  for (int k = 0; k < kFeatures; ++k) n.mean.push_back(0.1f * k), n.std.push_back(1.0f + k);
  return n;
}
}  // namespace

TEST(Models, SaveLoadGivesIdenticalOutputs) {
  test::ScratchDir dir;
  std::vector<std::unique_ptr<Autoencoder>> models;
  models.push_back(std::make_unique<TransformerAE>(small_tae()));
  models.push_back(std::make_unique<ConvAE>(ConvAEConfig{32, 5, 0.2, 0.0006}));
  for (auto& m : models) {
    m->init(3);
    MatrixF x = test::noise_features(2 * 240, 4), y, y2;
    m->reconstruct(x, 2, y);
    auto path = dir / (m->kind() + ".safetensors");
    save_model(path, *m, fake_norm(), {{"note", "test"}});
    ModelFile back = load_model(path);
    EXPECT_EQ(back.model->kind(), m->kind());
    EXPECT_EQ(back.model->config(), m->config());
    EXPECT_EQ(back.norm.std, fake_norm().std);
    EXPECT_EQ(back.info["note"], "test");
    back.model->reconstruct(x, 2, y2);
    EXPECT_EQ(y, y2) << m->kind() << " must reproduce bit for bit";
  }
}

TEST(Models, InferenceIsDeterministicAndTrainingModeIsNot) {
  ConvAE m(ConvAEConfig{32, 5, 0.2, 0.0006});
  m.init(1);
  MatrixF x = test::noise_features(240, 2), a, b, z;
  m.reconstruct(x, 1, a);
  m.reconstruct(x, 1, b);
  EXPECT_EQ(a, b);
  std::mt19937_64 rng(5);
  std::unique_ptr<Autoencoder::Workspace> work = m.make_workspace();
  m.encode(x, 1, z, *work, &rng);
  m.decode(z, 1, b, *work, &rng);
  EXPECT_NE(a, b) << "dropout and random inverse pooling act in training";
}

// DESIGN.md: results do not depend on the thread count. Both models are big
// enough here that every product is cut into blocks on the pool.
TEST(Models, OneAndTwoThreadsGiveTheSameBits) {
  TransformerAEConfig tc = small_tae();
  tc.dim = 64;
  tc.ff = 128;
  std::vector<std::unique_ptr<Autoencoder>> models;
  models.push_back(std::make_unique<TransformerAE>(tc));
  models.push_back(std::make_unique<ConvAE>(ConvAEConfig{64, 5, 0.2, 0.0006}));
  for (auto& m : models) {
    m->init(3);
    const MatrixF x = test::noise_features(4 * 240, 4);
    std::vector<MatrixF> out[2], grads[2];
    for (int threads : {1, 2}) {
      set_thread_count(threads);
      MatrixF z, y, dz;
      m->zero_grad();
      std::mt19937_64 rng(9);
      std::unique_ptr<Autoencoder::Workspace> work = m->make_workspace();
      m->encode(x, 4, z, *work, &rng);
      m->decode(z, 4, y, *work, &rng);
      m->decode_backward(y - x, 4, dz, *work);
      m->encode_backward(dz, 4, *work);
      out[threads - 1] = {z, y, dz};
      for (auto* p : m->params()) grads[threads - 1].push_back(p->grad);
    }
    set_thread_count(0);
    for (size_t i = 0; i < out[0].size(); ++i) EXPECT_EQ(out[0][i], out[1][i]) << m->kind() << " output " << i;
    for (size_t i = 0; i < grads[0].size(); ++i) EXPECT_EQ(grads[0][i], grads[1][i]) << m->kind() << " " << m->params()[i]->name;
  }
}

// A pass over a batch runs in groups of whole windows, one task each, and
// the parameter gradients over all groups' rows afterwards
// (synth/transformer_ae.cpp, nn/grad_terms.h). Every output and gradient
// has the bits of the pass over the whole batch at once: the shipped
// weights' training commands still reproduce them. Ragged last groups,
// windows whose rows are not a multiple of the products' blocks (60
// frames), sinusoidal positions and the feed-forward encoder included.
TEST(Models, GroupedPassesGiveTheWholeBatchBits) {
  struct Case {
    int windows, time;
    bool learned_positions, encoder_attention;
  };
  for (const Case& k : {Case{7, 240, true, true}, Case{26, 60, false, true}, Case{7, 240, true, false}}) {
    TransformerAEConfig tc = small_tae();
    tc.dim = 64;
    tc.ff = 128;
    tc.encoder_layers = tc.decoder_layers = 2;
    tc.learned_positions = k.learned_positions;
    tc.encoder_attention = k.encoder_attention;
    TransformerAE m(tc);
    m.init(7);
    set_thread_count(2);  // one thread runs a pass as one group
    const std::string name = std::to_string(k.windows) + " windows of " + std::to_string(k.time);
    ASSERT_GE(m.task_groups(k.windows, k.time), 3) << name << " runs in groups";
    const MatrixF x = test::noise_features(k.windows * k.time, 8);
    std::vector<MatrixF> out[2], grads[2];
    for (bool grouped : {false, true}) {
      m.set_grouped(grouped);
      if (!grouped) {
        EXPECT_EQ(m.task_groups(k.windows, k.time), 1) << "set_grouped(false) is one task";
      }
      m.zero_grad();
      MatrixF z, y, dz, dz_frozen;
      std::unique_ptr<Autoencoder::Workspace> work = m.make_workspace();
      m.encode(x, k.windows, z, *work, nullptr);
      m.decode(z, k.windows, y, *work, nullptr);
      m.decode_input_gradient(y - x, k.windows, dz_frozen, *work);
      m.decode_backward(y - x, k.windows, dz, *work);
      m.encode_backward(dz, k.windows, *work);
      out[grouped] = {z, y, dz_frozen, dz};
      for (auto* p : m.params()) grads[grouped].push_back(p->grad);
    }
    set_thread_count(0);
    for (size_t i = 0; i < out[0].size(); ++i) EXPECT_EQ(out[0][i], out[1][i]) << name << ", output " << i;
    for (size_t i = 0; i < grads[0].size(); ++i) {
      EXPECT_GT(grads[0][i].cwiseAbs().maxCoeff(), 0.f) << name << ", " << m.params()[i]->name;
      EXPECT_EQ(grads[0][i], grads[1][i]) << name << ", " << m.params()[i]->name;
    }
  }
}

// DESIGN.md: weights are immutable after loading and each pass brings its
// own workspace, so one model serves many threads. Two threads run
// inference and the frozen decoder's input gradient at once on one model;
// each gets what it gets alone, and no parameter gradient is written.
TEST(Models, OneModelServesTwoThreadsAtOnce) {
  std::vector<std::unique_ptr<Autoencoder>> models;
  models.push_back(std::make_unique<TransformerAE>(small_tae()));
  models.push_back(std::make_unique<ConvAE>(ConvAEConfig{32, 5, 0.2, 0.0006}));
  for (auto& m : models) {
    m->init(5);
    m->zero_grad();
    const Autoencoder& shared = *m;
    auto pass = [&](const MatrixF& x, std::vector<MatrixF>& out) {
      std::unique_ptr<Autoencoder::Workspace> work = shared.make_workspace();
      MatrixF z, y, dz;
      for (int repeat = 0; repeat < 20; ++repeat) {
        shared.encode(x, 2, z, *work, nullptr);
        shared.decode(z, 2, y, *work, nullptr);
        shared.decode_input_gradient(y - x, 2, dz, *work);
      }
      out = {z, y, dz};
    };
    const MatrixF x1 = test::noise_features(2 * 240, 11), x2 = test::noise_features(2 * 240, 12);
    std::vector<MatrixF> alone1, alone2, together1, together2;
    pass(x1, alone1);
    pass(x2, alone2);
    std::thread a([&] { pass(x1, together1); }), b([&] { pass(x2, together2); });
    a.join();
    b.join();
    for (size_t i = 0; i < alone1.size(); ++i) {
      EXPECT_EQ(together1[i], alone1[i]) << m->kind() << " thread 1 output " << i;
      EXPECT_EQ(together2[i], alone2[i]) << m->kind() << " thread 2 output " << i;
    }
    for (auto* p : m->params()) EXPECT_EQ(p->grad.cwiseAbs().maxCoeff(), 0.f) << m->kind() << " " << p->name << " was written";
  }
}

TEST(Models, LoadRejectsOtherFilesAndBadConfigs) {
  test::ScratchDir dir;
  SafeTensors st;
  st.tensors["w"] = st_float32(std::vector<float>{1}, {1});
  write_safetensors(dir / "other.safetensors", st);
  EXPECT_THROW(load_model(dir / "other.safetensors"), InputError);
  EXPECT_THROW(make_autoencoder({{"kind", "rnn"}}, "cfg"), InputError);
  EXPECT_THROW(make_autoencoder({{"kind", "tae"}, {"dim", 30}, {"heads", 4}}, "cfg"), InputError);
  EXPECT_THROW(make_autoencoder({{"kind", "tae"}, {"positions", "rotary"}}, "cfg"), InputError);
}

// A few epochs on a tiny set: the loss falls, the same seed gives the same
// weights bit for bit, and a resumed run ends where an uninterrupted one does.
TEST(Models, TrainingLearnsRepeatsPerSeedAndResumesExactly) {
  test::ScratchDir dir;
  WindowSet train, val;
  train.data = test::noise_features(6 * 240, 7) * 0.5f;
  for (int i = 0; i < 6; ++i) train.clip.push_back(0), train.start.push_back(0);
  val.data = test::noise_features(2 * 240, 8) * 0.5f;
  val.clip = {0, 0};
  val.start = {0, 0};
  Normalization norm;
  norm.mean.assign(kFeatures, 0.f);
  norm.std.assign(kFeatures, 1.f);
  TrainOptions o;
  o.model = {{"kind", "tae"}, {"dim", 32}, {"ff", 64}, {"latent", 16}, {"encoder_layers", 1}, {"decoder_layers", 1}};
  o.batch = 3;
  o.epochs = 4;
  o.lr = 2e-3;
  o.mirror = true;
  o.out = dir / "a.safetensors";
  TrainResult a = train_autoencoder(o, train, val, norm);
  EXPECT_EQ(a.epochs_run, 4);
  o.out = dir / "b.safetensors";
  train_autoencoder(o, train, val, norm);
  ModelFile ma = load_model(dir / "a.safetensors"), mb = load_model(dir / "b.safetensors");
  auto pa = ma.model->params(), pb = mb.model->params();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i]->value, pb[i]->value) << pa[i]->name;

  // Untrained vs trained validation loss.
  auto fresh = make_autoencoder(o.model, "t");
  fresh->init(o.seed);
  EXPECT_LT(reconstruction_loss(*ma.model, val), reconstruction_loss(*fresh, val));
  EXPECT_TRUE(std::filesystem::exists(dir / "a.csv"));

  // Two epochs, then resume to four: the same weights as four in one go.
  o.out = dir / "c.safetensors";
  o.epochs = 2;
  o.patience = 100;
  train_autoencoder(o, train, val, norm);
  o.epochs = 4;
  o.resume = true;
  train_autoencoder(o, train, val, norm);
  std::unique_ptr<Autoencoder> resumed = make_autoencoder(o.model, "t"), straight = make_autoencoder(o.model, "t");
  Normalization n1, n2;
  o.out = dir / "d.safetensors";
  o.resume = false;
  train_autoencoder(o, train, val, norm);
  load_checkpoint(dir / "c.ckpt.safetensors", *resumed, n1);
  load_checkpoint(dir / "d.ckpt.safetensors", *straight, n2);
  auto pr = resumed->params(), ps = straight->params();
  for (size_t i = 0; i < pr.size(); ++i) EXPECT_EQ(pr[i]->value, ps[i]->value) << pr[i]->name;

  // A checkpoint whose state was edited by hand is a located input error, not a crash.
  SafeTensors ck = read_safetensors(dir / "d.ckpt.safetensors");
  ck.metadata["state"] = R"({"epoch": "four"})";
  write_safetensors(dir / "e.ckpt.safetensors", ck);
  o.out = dir / "e.safetensors";
  o.resume = true;
  try {
    train_autoencoder(o, train, val, norm);
    FAIL() << "resumed from a damaged state";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("e.ckpt.safetensors: __metadata__.state: expected the training state"), std::string::npos)
        << e.what();
  }
}
