// Quality floors for the shipped models: the test subjects run
// through reconstruction and control → motion exactly as `strider eval`
// scores them, and each headline figure of the model card
// (models/README.md) must hold within the margin written beside it. A
// retrained or broken model, or a change to synthesis that makes the motion
// worse, cannot land silently; a better one updates the card and these.
// Lower is better for every figure here; the margins (5–10 %) leave room
// for another CPU's rounding, not for a regression.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "test_support.h"

namespace strider {
namespace {

struct Floor {
  const char* row;
  const char* column;
  double card, bound;     // the model card's figure and the most this test accepts
  bool at_least = false;  // the bound is the least it accepts (feet down: hovering feet escape the skate ratio)
};

void check(const std::map<std::string, std::map<std::string, double>>& table, const Floor& f) {
  auto row = table.find(f.row);
  ASSERT_NE(row, table.end()) << "no row " << f.row;
  auto value = row->second.find(f.column);
  ASSERT_NE(value, row->second.end()) << "no " << f.column << " for " << f.row;
  ASSERT_TRUE(std::isfinite(value->second)) << f.row << " " << f.column;
  // The card's figures are over all twelve test clips with the full
  // refinement, which only the release suite runs (the sanitized build
  // scores three clips, refined in 10 steps: the same tables).
  if (test::kSanitized) return;
  if (f.at_least) {
    EXPECT_GE(value->second, f.bound) << f.row << " " << f.column << " is " << value->second << ", the model card says " << f.card;
    return;
  }
  EXPECT_LE(value->second, f.bound) << f.row << " " << f.column << " is " << value->second << ", the model card says " << f.card;
}

}  // namespace

TEST(QualityFloors, ShippedModelsHoldTheirModelCardOnTheTestSubjects) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  test::ScratchDir dir;
  std::string out;
  // The sanitized build: subject 09's three clips, a motion-matching
  // database of seven walks (test::kSanitizedEvalSubjects), 10 refinement
  // steps of 40.
  const std::filesystem::path cmu = test::kSanitized ? test::cmu_subjects_dir(dir, test::kSanitizedEvalSubjects) : test::cmu_dir();
  const std::string steps = test::kSanitized ? " --constrain-iterations 10" : "";
  ASSERT_EQ(test::run_strider("eval -q --models " + (std::filesystem::path(STRIDER_SOURCE_DIR) / "models").string() + steps +
                                  " --cmu " + cmu.string() + " -o " + (dir / "eval").string(),
                              &out),
            0)
      << out;
  // Reconstruction (models/README.md "Evaluation").
  const auto recon = test::read_csv_table(dir / "eval" / "eval.csv");
  for (const Floor& f : {Floor{"tae", "mpjpe_cm", 1.370, 1.45}, Floor{"convae", "mpjpe_cm", 2.446, 2.60},
                         Floor{"tae", "skate_ratio", 0.138, 0.15}, Floor{"convae", "skate_ratio", 0.236, 0.26},
                         Floor{"ffae", "mpjpe_cm", 1.175, 1.25}, Floor{"ffae", "skate_ratio", 0.152, 0.165}})
    check(recon, f);
  // Control → motion (models/README.md, the synthesizer table).
  const auto synth = test::read_csv_table(dir / "eval" / "synthesis.csv");
  for (const Floor& f :
       {Floor{"tae", "mpjpe_cm", 13.58, 14.3}, Floor{"tae-raw", "skate_ratio", 0.696, 0.76}, Floor{"tae", "skate_ratio", 0.302, 0.33},
        Floor{"tae", "feet_down", 0.298, 0.27, true}, Floor{"tae+lock", "skate_ratio", 0.087, 0.096},
        Floor{"tae", "sideways_rmse_cm_s", 4.9, 5.6}, Floor{"tae", "forward_rmse_cm_s", 3.5, 4.2},
        Floor{"tae", "turn_rmse_deg_s", 5.3, 5.8}, Floor{"tae", "seam_accel_ratio", 0.944, 1.1},
        // Runs keep their acceleration (within 20 % of the capture's 0.477).
        Floor{"tae", "accel_cm", 0.463, 0.42, true}, Floor{"convae", "mpjpe_cm", 13.10, 13.8},
        Floor{"convae", "skate_ratio", 0.341, 0.375}, Floor{"convae", "feet_down", 0.255, 0.23, true},
        Floor{"convae+lock", "skate_ratio", 0.085, 0.094}, Floor{"convae", "sideways_rmse_cm_s", 5.4, 6.2},
        Floor{"convae", "seam_accel_ratio", 1.00, 1.1}, Floor{"nn", "mpjpe_cm", 14.46, 15.2},
        Floor{"nn+lock", "skate_ratio", 0.055, 0.061},
        Floor{"ffae", "mpjpe_cm", 13.57, 14.3}, Floor{"ffae", "skate_ratio", 0.322, 0.355}, Floor{"ffae", "feet_down", 0.188, 0.17, true},
        Floor{"ffae+lock", "skate_ratio", 0.067, 0.074}, Floor{"ffae", "sideways_rmse_cm_s", 5.5, 6.1},
        // Every pipeline follows the control: forward speed and turn rate too.
        Floor{"convae", "forward_rmse_cm_s", 3.49, 4.0}, Floor{"convae", "turn_rmse_deg_s", 4.75, 5.3},
        Floor{"ffae", "forward_rmse_cm_s", 3.42, 4.0}, Floor{"ffae", "turn_rmse_deg_s", 4.81, 5.3},
        Floor{"nn", "sideways_rmse_cm_s", 8.13, 8.9}, Floor{"nn", "forward_rmse_cm_s", 1.30, 1.6},
        Floor{"nn", "turn_rmse_deg_s", 5.31, 5.8},
        // Jitter raises the joints' acceleration (capture: 0.477 cm/frame²) and its
        // error against the capture (MAC): an upper bound on each pipeline's.
        Floor{"tae", "accel_cm", 0.463, 0.53}, Floor{"tae+lock", "accel_cm", 0.604, 0.68}, Floor{"convae", "accel_cm", 0.296, 0.34},
        Floor{"ffae", "accel_cm", 0.328, 0.37}, Floor{"nn", "accel_cm", 0.583, 0.65}, Floor{"tae", "mac_cm", 0.622, 0.70},
        Floor{"convae", "mac_cm", 0.495, 0.55}, Floor{"ffae", "mac_cm", 0.534, 0.60}, Floor{"nn", "mac_cm", 0.688, 0.76}})
    check(synth, f);
}

}  // namespace strider
