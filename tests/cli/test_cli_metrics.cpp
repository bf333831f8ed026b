// `strider metrics` as a user runs it: tables in three formats, truth-free
// scores without --truth, clear errors (docs/bring-your-own.md).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "motion/bvh.h"
#include "motion/pose_fit.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {

std::filesystem::path walk_bvh(const test::ScratchDir& dir, const std::string& name, double speed) {
  write_bvh(dir / name, joints_to_clip(test::walking_motion(120, speed)));
  return dir / name;
}

}  // namespace

TEST(CliMetrics, ScoresMotionsAgainstATruthInMarkdownCsvAndJson) {
  test::ScratchDir dir;
  auto truth = walk_bvh(dir, "capture.bvh", 1.2), slow = walk_bvh(dir, "slow.bvh", 1.0);
  std::string out;
  ASSERT_EQ(test::run_strider(
                "metrics " + truth.string() + " " + slow.string() + " --truth " + truth.string() + " -o " + (dir / "m").string(), &out),
            0)
      << out;
  EXPECT_NE(out.find("| motion | frames | MPJPE cm |"), std::string::npos) << out;
  auto table = test::read_csv_table(dir / "m" / "metrics.csv");
  ASSERT_EQ(table.size(), 3u);  // the truth's own row, then each motion
  ASSERT_TRUE(table.count("truth: capture") && table.count("capture") && table.count("slow"));
  EXPECT_EQ(table["truth: capture"].count("mpjpe_cm"), 0u);  // the truth's row has only its own smoothness
  EXPECT_NEAR(table["capture"].at("mpjpe_cm"), 0, 1e-6);     // the capture scored against itself
  EXPECT_NEAR(table["capture"].at("forward_rmse_cm_s"), 0, 1e-3);
  EXPECT_NEAR(table["slow"].at("forward_rmse_cm_s"), 20, 1.0);                                   // 1.0 against 1.2 m/s
  EXPECT_GT(table["slow"].at("world_mpjpe_cm"), 5);                                              // it falls behind
  EXPECT_NEAR(table["slow"].at("msd_cm2"), table["capture"].at("msd_cm2") * (1.0 / 1.44), 0.5);  // speed² scales it
  std::ifstream in(dir / "m" / "metrics.json");
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["align"], "root");
  ASSERT_EQ(j["motions"].size(), 3u);
  EXPECT_EQ(j["motions"][0]["motion"], "truth: capture");
  EXPECT_FALSE(j["motions"][0].contains("mpjpe_cm"));  // the truth is not scored against itself
  EXPECT_TRUE(j["motions"][2].contains("turn_rmse_deg_s"));
}

TEST(CliMetrics, WithoutATruthReportsOnlyTheTruthFreeMetrics) {
  test::ScratchDir dir;
  auto walk = walk_bvh(dir, "walk.bvh", 1.2);
  std::string out;
  ASSERT_EQ(test::run_strider("metrics " + walk.string() + " -o " + (dir / "m").string(), &out), 0) << out;
  EXPECT_EQ(out.find("MPJPE"), std::string::npos) << out;
  EXPECT_NE(out.find("jerk cm/f³"), std::string::npos) << out;
  std::ifstream in(dir / "m" / "metrics.json");
  nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["truth"].is_null());
  EXPECT_FALSE(j["motions"][0].contains("mpjpe_cm"));
  EXPECT_GT(j["motions"][0]["msd_cm2"].get<double>(), 0);
}

TEST(CliMetrics, BadInputExitsTwoAndWritesNothing) {
  test::ScratchDir dir;
  auto walk = walk_bvh(dir, "walk.bvh", 1.2);
  std::string out;
  EXPECT_EQ(test::run_strider("metrics " + walk.string() + " --align sideways -o " + (dir / "m").string(), &out), 2);
  EXPECT_NE(out.find("--align"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("metrics " + (dir / "missing.bvh").string() + " -o " + (dir / "m").string(), &out), 2);
  EXPECT_NE(out.find("missing.bvh"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("metrics " + walk.string() + " --truth " + (dir / "nope.amc").string() + " -o " + (dir / "m").string(), &out),
            2);
  EXPECT_NE(out.find("nope"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "m"));
}

TEST(CliMetrics, ScoresAHumanML3DArrayThatConvertWrote) {
  test::ScratchDir dir;
  auto walk = walk_bvh(dir, "walk.bvh", 1.2);
  const std::string npy = (dir / "walk_smpl22.npy").string();
  std::string out;
  ASSERT_EQ(test::run_strider("convert " + walk.string() + " -o " + npy + " --write-layout smpl22", &out), 0) << out;
  EXPECT_NE(out.find("smpl22 joint positions (T, 22, 3) at 20 fps"), std::string::npos) << out;
  ASSERT_EQ(test::run_strider("metrics " + npy + " --truth " + walk.string() + " -o " + (dir / "m").string(), &out), 0) << out;
  EXPECT_NE(out.find("smpl22 joints (T, J, 3), 40 frames at 20 fps"), std::string::npos) << "the decision line: " << out;
  auto table = test::read_csv_table(dir / "m" / "metrics.csv");
  ASSERT_TRUE(table.count("walk_smpl22")) << out;
  EXPECT_EQ(table["walk_smpl22"].at("frames"), 118);    // 40 frames at 20 fps are 118 at 60
  EXPECT_LT(table["walk_smpl22"].at("mpjpe_cm"), 2.0);  // 20 fps and estimated hand tips lose little
  EXPECT_GT(table["walk_smpl22"].at("mpjpe_cm"), 0.01);
}
