// `strider synth` as a user runs it, with the shipped weights in models/:
// the demo walks, turns and stops as its script says; every control form
// synthesizes; BVH and .npz come out; bad input is a clear error; and
// `strider eval` writes the control → motion table.
#include <gtest/gtest.h>

#include <cmath>

#include "core/files.h"
#include "core/npz.h"
#include "motion/bvh.h"
#include "motion/features.h"
#include "motion/load.h"
#include "synth/model_registry.h"
#include "synth/synthesizer.h"
#include "test_support.h"

using namespace strider;

namespace {
std::string models_arg() { return " --models " + (test::repository_root() / "models").string(); }

// Standard deviation of the forward (local z) gap between the toes over
// [a, b) seconds: large while stepping, small while standing.
double toe_gap_std(const Features& f, double a, double b) {
  const int l = 3 + 4 * 3 + 2, r = 3 + 8 * 3 + 2;
  double sum = 0, sq = 0;
  int n = 0;
  for (int t = int(a * 60); t < int(b * 60); ++t, ++n) {
    double g = f.row(t)[l] - f.row(t)[r];
    sum += g;
    sq += g * g;
  }
  double mean = sum / n;
  return std::sqrt(std::max(0.0, sq / n - mean * mean));
}

Features features_of(const std::filesystem::path& npz) {
  NpzArchive z = read_npz(npz);
  Features f;
  f.values = z.at("features").to_doubles("features");
  return f;
}
}  // namespace

TEST(CliSynth, DemoWalksTurnsAndStopsAsTheScriptSays) {
  test::ScratchDir dir;
  for (const char* model : {"tae", "convae", "ffae"}) {
    std::string out;
    auto npz = dir / (std::string(model) + ".npz");
    ASSERT_EQ(test::run_strider(
                  "synth " + (test::repository_root() / "scenes" / "demo.toml").string() + " --model " + model + models_arg() + " -o " + npz.string(), &out),
              0)
        << out;
    EXPECT_NE(out.find("600 frames (10.0 s at 60 fps), 3 decoder windows,"), std::string::npos) << out;
    Features f = features_of(npz);
    ASSERT_EQ(f.frames(), 600);
    // Walking (0.5-2 s) and jogging (4.5-6.5 s) the feet take turns; standing (9.3-10 s) they do not.
    double walk = toe_gap_std(f, 0.5, 2.0), jog = toe_gap_std(f, 4.5, 6.5), stand = toe_gap_std(f, 9.3, 10.0);
    EXPECT_GT(walk, 0.12) << model << ": steps while walking";
    EXPECT_GT(jog, 0.12) << model;
    EXPECT_LT(stand, 0.5 * walk) << model << ": stands still at the end (walk " << walk << ", stand " << stand << ")";
    // The body turns left by about 90 degrees during the turn (2-4 s), as the script says.
    JointMotion m = load_motion(npz);
    auto heading = [&](int t) {
      Vec3 across = m.at(t, 13) - m.at(t, 17) + m.at(t, 1) - m.at(t, 5);
      return std::atan2(-across.z, across.x);  // facing = across × up
    };
    double turned = std::remainder(heading(int(4.2 * 60)) - heading(int(1.8 * 60)), 2 * 3.14159265358979) * 180 / 3.14159265358979;
    EXPECT_NEAR(turned, 90, 25) << model;
    // At the end it stands: the hips hardly move over the last half second.
    Vec3 d = m.at(599, 0) - m.at(570, 0);
    EXPECT_LT(std::hypot(d.x, d.z), 0.05) << model;
  }
}

TEST(CliSynth, EveryControlFormSynthesizes) {
  test::ScratchDir dir;
  int done = 0;
  std::string left_out;
  for (auto& e : std::filesystem::directory_iterator(test::repository_root() / "scenes")) {
    if (e.path().extension() != ".toml") continue;
    // The sanitized build synthesizes one scene per control form: the demo's
    // segments and the control_*.toml keyframes, path, replay and trace.
    const std::string stem = e.path().stem().string();
    if (test::kSanitized && stem != "demo" && stem.rfind("control_", 0) != 0) continue;
    if (read_file(e.path()).find("replay") != std::string::npos && test::cmu_dir().empty()) {
      left_out += " " + e.path().filename().string();
      continue;
    }
    std::string out;
    auto npz = dir / (e.path().stem().string() + ".npz");
    ASSERT_EQ(test::run_strider("synth -q " + e.path().string() + models_arg() + " -o " + npz.string(), &out), 0)
        << e.path() << ": " << out;
    Features f = features_of(npz);
    EXPECT_GT(f.frames(), 60) << e.path();
    for (double v : f.values) ASSERT_TRUE(std::isfinite(v)) << e.path();
    ++done;
  }
  EXPECT_GE(done, 5) << "demo, keyframes, path, trace (and replay with ../shared)";
  if (!left_out.empty()) GTEST_SKIP() << "the others synthesized; these replay ../shared/mocap/cmu, which is not here:" << left_out;
}

TEST(CliSynth, WritesBvhAndMotionMatchingWorks) {
  test::ScratchDir dir;
  std::string out;
  auto script = dir.write("walk.toml", "[[segment]]\nduration = 3\nforward = 1.3\n");
  ASSERT_EQ(test::run_strider("synth " + script.string() + models_arg() + " -o " + (dir / "w.bvh").string(), &out), 0) << out;
  EXPECT_NE(out.find("180 frames (3.0 s at 60 fps), 1 decoder window,"), std::string::npos) << "one window, singular: " << out;
  EXPECT_EQ(out.find("footstep waves start"), std::string::npos) << "a script carries no gait phase: " << out;
  Clip clip = read_bvh(dir / "w.bvh");
  EXPECT_EQ(clip.frames(), 180);
  if (test::cmu_dir().empty()) GTEST_SKIP() << "motion matching reads the training clips in ../shared";
  // The sanitized build's motion matching searches a small database.
  const std::filesystem::path cmu = test::kSanitized ? test::cmu_subjects_dir(dir, test::kSanitizedEvalSubjects) : test::cmu_dir();
  ASSERT_EQ(test::run_strider("synth " + script.string() + " --model nn" + models_arg() + " --data " + cmu.string() + " -o " +
                                  (dir / "nn.npz").string(),
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("motion matching"), std::string::npos) << out;
  EXPECT_EQ(features_of(dir / "nn.npz").frames(), 180);
}

// A replayed run says where its footstep waves start and what said so
// (synth/gait_phase.h); --no-control-phase leaves them at phase 0, unsaid.
TEST(CliSynth, AReplayedRunSaysWhereItsWavesStart) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "replays ../shared/mocap/cmu";
  test::ScratchDir dir;
  auto script = dir.write("run.toml", "replay = \"" + (test::cmu_dir() / "asfamc" / "16_36.amc").string() + "\"\n");
  std::string out;
  ASSERT_EQ(test::run_strider("synth " + script.string() + models_arg() + " -o " + (dir / "r.npz").string(), &out), 0) << out;
  EXPECT_NE(out.find("footstep waves start at "), std::string::npos) << out;
  EXPECT_EQ(out.find("start at phase 0"), std::string::npos) << "a run's facing wobble is read: " << out;
  EXPECT_NE(out.find(" running frames"), std::string::npos) << out;
  ASSERT_EQ(test::run_strider("synth --no-control-phase " + script.string() + models_arg() + " -o " + (dir / "r0.npz").string(), &out), 0)
      << out;
  EXPECT_EQ(out.find("footstep waves start"), std::string::npos) << out;
}

TEST(CliSynth, BadInputIsAClearErrorAndLeavesNoOutput) {
  test::ScratchDir dir;
  std::string out;
  auto script = dir.write("walk.toml", "[[segment]]\nduration = 1\nforward = 1\n");
  EXPECT_EQ(test::run_strider("synth " + script.string() + models_arg() + " -o " + (dir / "w.txt").string(), &out), 2);
  EXPECT_NE(out.find("w.txt: --out: expected a .npz or .bvh"), std::string::npos) << out;
  EXPECT_EQ(
      test::run_strider("synth " + script.string() + " --models " + (dir / "none").string() + " -o " + (dir / "w.npz").string(), &out), 2);
  EXPECT_NE(out.find("tae_mapper.safetensors"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "w.npz"));
  auto bad = dir.write("bad.toml", "[[segment]]\nduration = -1\n");
  EXPECT_EQ(test::run_strider("synth " + bad.string() + models_arg() + " -o " + (dir / "b.npz").string(), &out), 2);
  EXPECT_NE(out.find("bad.toml:2"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.npz"));
  EXPECT_EQ(
      test::run_strider("synth " + script.string() + models_arg() + " --constrain-weight lfit=1 -o " + (dir / "c.npz").string(), &out), 2);
  EXPECT_NE(out.find("--constrain-weight"), std::string::npos) << out;
  EXPECT_NE(out.find("'lfit=1'"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "c.npz"));
}

TEST(CliSynth, EvalWritesTheControlToMotionTable) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  test::ScratchDir dir;
  std::string out;
  // The sanitized build takes subject 09's three clips of the twelve, a
  // small motion-matching database (test::kSanitizedEvalSubjects) and 10 of
  // the refinement's 40 steps; the bounds below hold there too
  // (TransformerAE forward 6.5 against the raw 18.5 cm/s in the release build).
  const std::filesystem::path cmu = test::kSanitized ? test::cmu_subjects_dir(dir, test::kSanitizedEvalSubjects) : test::cmu_dir();
  const std::string steps = test::kSanitized ? " --constrain-iterations 10" : "";
  ASSERT_EQ(test::run_strider("eval --synthesis only" + models_arg() + steps + " --cmu " + cmu.string() + " -o " +
                                  (dir / "eval").string(),
                              &out),
            0)
      << out;
  std::string md = read_file(dir / "eval" / "synthesis.md");
  for (const char* row :
       {"| ground truth |", "| TransformerAE |", "| TransformerAE unconstrained |", "| ConvAE |", "| ConvAE unconstrained |",
        "| motion matching |", "| TransformerAE + foot locking |", "Worst clips by MPJPE", "- TransformerAE:"})
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  std::string csv = read_file(dir / "eval" / "synthesis.csv");
  EXPECT_EQ(csv.rfind("synthesizer,mpjpe_cm,", 0), 0u);
  // Every registered kind with shipped weights is evaluated (tae, convae, ffae).
  std::vector<std::string> kinds;
  for (const ModelKind& k : model_kinds())
    if (std::filesystem::exists(mapper_path(test::repository_root() / "models", k.name))) kinds.push_back(k.name);
  ASSERT_GE(kinds.size(), 3u);
  const long per_clip = 3 * long(kinds.size()) + 2;  // each pipeline unconstrained, constrained and locked; motion matching and locked
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2 + per_clip) << "header, ground truth and the synthesizers' rows";
  EXPECT_NE(csv.find("\nffae,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ntae+lock,"), std::string::npos) << csv;
  // The refinement makes the body follow its root: the constrained rows'
  // sideways and forward RMSE are well below the raw rows' (measured on the
  // test subjects: TransformerAE 19.6 → 9.6 and 19.1 → 3.1 cm/s, ConvAE
  // 31.3 → 6.3 and 27.9 → 3.1).
  const std::string header = csv.substr(0, csv.find('\n'));
  auto index_of = [&](const std::string& name) {
    int k = 0;
    for (size_t at = 0; at < header.size() && header.compare(at, name.size() + 1, name + ",") != 0; ++at) k += header[at] == ',';
    return k;
  };
  auto column = [&](const std::string& row, const std::string& name) {
    size_t at = csv.find("\n" + row + ",");
    EXPECT_NE(at, std::string::npos) << row;
    std::string line = csv.substr(at + 1, csv.find('\n', at + 1) - at - 1);
    for (int i = 0, k = index_of(name); i < k; ++i) line = line.substr(line.find(',') + 1);
    return std::stod(line.substr(0, line.find(',')));
  };
  ASSERT_NE(header.find(",sideways_rmse_cm_s,forward_rmse_cm_s,"), std::string::npos) << header;
  for (const std::string& kind : kinds)
    for (const char* name : {"sideways_rmse_cm_s", "forward_rmse_cm_s"})
      EXPECT_LT(column(kind, name), 0.7 * column(std::string(kind) + "-raw", name)) << kind << " " << name;
  // The refinement does not keep planted feet still by lifting them out of
  // the skating measure: the share of foot frames below 5 cm stays within
  // 0.05 of the raw pipeline's or above it (measured 0.329 → 0.365 and
  // 0.246 → 0.291; ground truth 0.316).
  for (const std::string& kind : kinds)
    EXPECT_GT(column(kind, "feet_down"), column(std::string(kind) + "-raw", "feet_down") - 0.05) << kind;
  EXPECT_TRUE(std::filesystem::exists(dir / "eval" / "synthesis_control.png"));
  // One row per clip and synthesizer, ground truth included.
  std::string clips = read_file(dir / "eval" / "synthesis_clips.csv");
  EXPECT_EQ(clips.rfind("clip,content,synthesizer,mpjpe_cm,", 0), 0u);
  // The same syntheses by kind of motion: subject 09's runs are a group with
  // ground truth and every synthesizer (docs/synthesis.md "By kind of motion").
  const std::string content = read_file(dir / "eval" / "synthesis_content.csv");
  EXPECT_EQ(content.rfind("content,clips,sources,synthesizer,mpjpe_cm,skate_ratio,skate_ratio_gmd,", 0), 0u) << content;
  EXPECT_NE(content.find("\nrun,"), std::string::npos) << content;
  for (const std::string& kind : kinds) EXPECT_NE(content.find("," + kind + ","), std::string::npos) << kind << "\n" << content;
  EXPECT_NE(read_file(dir / "eval" / "synthesis.md").find("| **run** ("), std::string::npos);
  long rows = std::count(clips.begin(), clips.end(), '\n') - 1;
  EXPECT_EQ(rows % (per_clip + 1), 0) << "ground truth and the synthesizers' rows per clip\n" << clips;
  const long clips_evaluated = test::kSanitized ? 3 : 10;  // 12 test clips (3 of subject 09), less any under 60 frames
  EXPECT_GE(rows, (per_clip + 1) * clips_evaluated) << "at least " << clips_evaluated << " clips";
  EXPECT_NE(clips.find(",tae-raw,"), std::string::npos);
}
