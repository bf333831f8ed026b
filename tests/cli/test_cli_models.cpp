// `strider train` and `strider eval` as a user runs them, on clips the test
// writes itself: weights, logs, tables, figures, resume, and clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "core/files.h"
#include "motion/features.h"
#include "motion/motion_npz.h"
#include "motion/synthetic.h"
#include "synth/model_file.h"
#include "test_support.h"

using namespace strider;

namespace {
// Subjects 01 and 02 train, 13 validates, 09 is the test subject.
void write_clips(const test::ScratchDir& dir) {
  int i = 0;
  for (const char* name : {"01_01", "01_02", "02_01", "13_01", "09_01"}) {
    JointMotion m = test::walking_motion(300 + 40 * i, 0.8 + 0.2 * i, 0.3 * (i % 3 - 1));
    write_motion_npz(dir / "clips" / (std::string(name) + ".npz"), m, compute_features(m));
    ++i;
  }
}
const char* kTinyTae = " --dim 16 --ff 32 --latent 8 --heads 2 --encoder-layers 1 --decoder-layers 1 --batch 2";
}  // namespace

TEST(CliModels, TrainWritesWeightsLogAndCheckpointThenResumes) {
  test::ScratchDir dir;
  write_clips(dir);
  std::string out;
  std::string args =
      "train tae -q --data " + (dir / "clips").string() + " --out " + (dir / "m" / "tae").string() + kTinyTae + " --epochs 2";
  ASSERT_EQ(test::run_strider(args, &out), 0) << out;
  ModelFile mf = load_model(dir / "m" / "tae.safetensors");
  EXPECT_EQ(mf.model->kind(), "tae");
  EXPECT_EQ(mf.info["clips"]["test"], 1);
  EXPECT_EQ(mf.info["subjects"]["validation"][0], "13");
  EXPECT_EQ(mf.info["subjects"]["test"][0], "09");
  EXPECT_NE(mf.info["command"].get<std::string>().find("train tae"), std::string::npos);
  std::string csv = read_file(dir / "m" / "tae.csv");
  EXPECT_EQ(csv.rfind("epoch,train_loss,validation_loss", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_TRUE(std::filesystem::exists(dir / "m" / "tae.ckpt.safetensors")) << "the checkpoint name the docs give";
  // The weights say what they were trained on, clip by clip (issue 17).
  ASSERT_EQ(test::run_strider("model info " + (dir / "m" / "tae.safetensors").string(), &out), 0) << out;
  EXPECT_NE(out.find("strider-model-1, tae"), std::string::npos) << out;
  EXPECT_NE(out.find("test clips (1):"), std::string::npos) << out;
  EXPECT_NE(out.find("command: strider train tae"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("model info " + (dir / "m" / "tae.csv").string(), &out), 2) << out;
  // `strider control` warns where a script leaves the control this model was trained on.
  auto fast = dir.write("fast.toml", "[[segment]]\nduration = 1\nforward = 9\n");
  ASSERT_EQ(test::run_strider("control " + fast.string() + " --model " + (dir / "m" / "tae.safetensors").string(), &out), 0) << out;
  EXPECT_NE(out.find("fast.toml:3: segment[0].forward: reaches 9.00 m/s, beyond the trained range"), std::string::npos) << out;
  const std::string warned = out.substr(out.find("fast.toml:3:"));
  // With a cache folder the range is read from the clips once and kept; the warning stays the same.
  const std::filesystem::path cache = dir / "cache";
  for (int run = 0; run < 2; ++run) {
    ASSERT_EQ(test::run_shell("STRIDER_CACHE=" + cache.string() + " " + test::strider_binary() + " control " + fast.string() + " --model " +
                                  (dir / "m" / "tae.safetensors").string(),
                              &out),
              0)
        << out;
    EXPECT_EQ(out.substr(std::min(out.size(), out.find("fast.toml:3:"))), warned) << "run " << run;
  }
  int kept = 0;
  for (const auto& e : std::filesystem::directory_iterator(cache / "control-range")) kept += e.path().extension() == ".json";
  EXPECT_EQ(kept, 1);
  ASSERT_EQ(test::run_strider(args.substr(0, args.size() - 1) + "3 --resume", &out), 0) << out;
  csv = read_file(dir / "m" / "tae.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << "resume continues the log at epoch 3";
}

// Issue 17: every weights file, not only the autoencoders', records the
// exact clips it was trained, validated and tested on.
TEST(CliModels, FootstepAndMapperWeightsRecordTheirClipLists) {
  test::ScratchDir dir;
  write_clips(dir);
  std::string out;
  const std::string data = " --data " + (dir / "clips").string();
  ASSERT_EQ(test::run_strider("train tae -q --epochs 1" + data + " --out " + (dir / "m" / "tae").string() + kTinyTae, &out), 0) << out;
  ASSERT_EQ(test::run_strider("train footsteps -q --epochs 1 --hidden 8" + data + " --out " + (dir / "m" / "footsteps").string(), &out), 0)
      << out;
  ASSERT_EQ(test::run_strider("train mapper -q --epochs 1 --batch 2" + data + " --autoencoder " + (dir / "m" / "tae.safetensors").string() +
                                  " --out " + (dir / "m" / "tae_mapper").string(),
                              &out),
            0)
      << out;
  for (const char* file : {"footsteps.safetensors", "tae_mapper.safetensors"}) {
    ASSERT_EQ(test::run_strider("model info " + (dir / "m" / file).string(), &out), 0) << out;
    // write_clips: 01_01 01_02 02_01 train, 13_01 validates, 09_01 tests.
    EXPECT_NE(out.find("train clips (3): 01_01.npz 01_02.npz 02_01.npz"), std::string::npos) << file << "\n" << out;
    EXPECT_NE(out.find("validation clips (1): 13_01.npz"), std::string::npos) << file << "\n" << out;
    EXPECT_NE(out.find("test clips (1): 09_01.npz"), std::string::npos) << file << "\n" << out;
    EXPECT_EQ(out.find("no clip list"), std::string::npos) << file;
  }
}

TEST(CliModels, EvalPrintsTheTableAndWritesCsvAndFigures) {
  test::ScratchDir dir;
  write_clips(dir);
  std::string out;
  ASSERT_EQ(test::run_strider("train convae -q --channels 16 --kernel 5 --epochs 1 --data " + (dir / "clips").string() + " --out " +
                                  (dir / "m" / "convae").string(),
                              &out),
            0)
      << out;
  ASSERT_EQ(test::run_strider(
                "train tae -q --epochs 1 --data " + (dir / "clips").string() + " --out " + (dir / "m" / "tae").string() + kTinyTae, &out),
            0)
      << out;
  // --data: every clip of the folder counts as unseen.
  ASSERT_EQ(
      test::run_strider(
          "eval -q --data " + (dir / "clips").string() + " --models " + (dir / "m").string() + " -o " + (dir / "eval").string(), &out),
      0)
      << out;
  EXPECT_NE(out.find("| ground truth |"), std::string::npos) << out;
  EXPECT_NE(out.find("| ConvAE"), std::string::npos) << out;
  EXPECT_LT(out.find("| ConvAE"), out.find("| TransformerAE")) << "ConvAE first, as in Table 4.2";
  std::string csv = read_file(dir / "eval" / "eval.csv");
  EXPECT_EQ(csv.rfind("model,kind,mpjpe_cm,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header, ground truth, two models
  // The figures are figures: every model's errors finite and positive, an
  // RMSE never below its MAE, ground truth's skate ratio a share, and its
  // motion the same whichever model is scored beside it.
  auto table = test::read_csv_table(dir / "eval" / "eval.csv");
  for (const char* model : {"convae", "tae"}) {
    auto& m = table[model];
    for (const char* k : {"mpjpe_cm", "mae_cm", "rmse_cm", "mae_norm", "rmse_norm", "msd_cm2", "accel_cm"})
      EXPECT_TRUE(m.count(k) && std::isfinite(m[k]) && m[k] > 0) << model << " " << k << "\n" << csv;
    EXPECT_GE(m["rmse_cm"], m["mae_cm"]) << model;
    EXPECT_GE(m["rmse_norm"], m["mae_norm"]) << model;
    EXPECT_LT(m["mpjpe_cm"], 200) << model << ": a human-sized error";
  }
  EXPECT_GE(table["ground_truth"]["skate_ratio"], 0);
  EXPECT_LE(table["ground_truth"]["skate_ratio"], 1);
  EXPECT_GT(table["ground_truth"]["msd_cm2"], 0) << "the synthetic walks move";
  std::string only_tae;
  ASSERT_EQ(test::run_strider("eval -q --synthesis off --data " + (dir / "clips").string() + " --weights " +
                                  (dir / "m" / "tae.safetensors").string() + " -o " + (dir / "eval_tae").string(),
                              &only_tae),
            0)
      << only_tae;
  std::string tae_csv = read_file(dir / "eval_tae" / "eval.csv");
  auto truth_row = [](const std::string& text) {
    const size_t at = text.find("\nground_truth,");
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at + 1) - at);
  };
  EXPECT_FALSE(truth_row(csv).empty());
  EXPECT_EQ(truth_row(tae_csv), truth_row(csv)) << "ground truth's row does not depend on the models\n" << tae_csv << "\n" << csv;
  EXPECT_NE(tae_csv.find("\ntae,"), std::string::npos) << tae_csv;
  EXPECT_TRUE(std::filesystem::exists(dir / "eval" / "mpjpe_heatmap.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "eval" / "spine_height.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "eval" / "training_curves.png")) << "from the CSV logs beside both models' weights";
}

TEST(CliModels, BadInputsExitTwoWithAClearMessage) {
  test::ScratchDir dir;
  write_clips(dir);
  std::string out;
  EXPECT_EQ(test::run_strider("train tae --data " + (dir / "nowhere").string() + " --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("nowhere"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("train rnn --out " + (dir / "x").string(), &out), 2);
  EXPECT_EQ(test::run_strider("train tae --dim 30 --heads 4 --data " + (dir / "clips").string() + " --out " + (dir / "x").string(), &out),
            2);
  EXPECT_NE(out.find("heads"), std::string::npos) << out;
  // The registry's fields: an option of another kind, a bad count, a bad choice.
  EXPECT_EQ(test::run_strider("train ffae --kernel 5 --data " + (dir / "clips").string() + " --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("--kernel: not an option of ffae"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("train tae --dim 0 --data " + (dir / "clips").string() + " --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("--dim: expected a positive integer"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("train tae --positions rotary --data " + (dir / "clips").string() + " --out " + (dir / "x").string(), &out),
            2);
  EXPECT_NE(out.find("--positions: expected \"learned\" or \"sinusoidal\""), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("train tae --resume --data " + (dir / "clips").string() + " --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("no checkpoint"), std::string::npos) << out;
  write_file_atomic(dir / "m" / "broken.safetensors", "not a weights file");
  EXPECT_EQ(test::run_strider("eval --data " + (dir / "clips").string() + " --models " + (dir / "m").string(), &out), 2);
  EXPECT_NE(out.find("broken.safetensors"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("eval --data " + (dir / "clips").string() + " --models " + (dir / "empty").string(), &out), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.safetensors")) << "no weights after a failed run";
}
