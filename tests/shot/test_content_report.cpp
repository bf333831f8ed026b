#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/synthetic.h"
#include "shot/content_report.h"

using namespace strider;

namespace {

DatasetClip clip_of(const JointMotion& m, const std::string& name, const std::string& source, const std::string& content) {
  DatasetClip c;
  c.name = name;
  c.source = source;
  c.content = content;
  c.features = compute_features(m);
  return c;
}

}  // namespace

// Ground truth and a "synthesizer" that returns the truth shifted: each group
// gets its rows, labelled with its clips' sources, and only its own clips count.
TEST(ContentReport, OneRowGroupPerContentWithItsSources) {
  std::vector<DatasetClip> clips = {clip_of(test::walking_motion(180, 1.2), "a", "cmu", ""),
                                    clip_of(test::walking_motion(180, 1.0), "b", "bandai", "walk"),
                                    clip_of(test::walking_motion(180, 3.0), "c", "bandai", "dash")};
  const SynthesisEval truth = evaluate_truth(clips);
  SynthesisEval copy = truth;
  copy.name = "copy";
  copy.label = "copy";
  // The run's synthesis is off by 3 cm on every joint: only the run group shows it.
  for (int t = 0; t < copy.clips[2].frames(); ++t)
    for (int j = 0; j < kJoints; ++j) copy.clips[2].values[size_t(t) * kFeatures + 3 + 3 * size_t(j)] += 0.03;
  const ContentTables t = content_tables(clips, truth, {copy});
  EXPECT_NE(t.markdown.find("| **walk** (2 clips: bandai 1, cmu 1) | ground truth |"), std::string::npos) << t.markdown;
  EXPECT_NE(t.markdown.find("| **run** (1 clip: bandai 1) | ground truth |"), std::string::npos) << t.markdown;
  EXPECT_EQ(t.markdown.find("**turn**"), std::string::npos) << "a group without clips has no rows";
  EXPECT_NE(t.csv.find("\nwalk,2,\"2 clips: bandai 1, cmu 1\",copy,0,"), std::string::npos) << t.csv;
  EXPECT_NE(t.csv.find("\nrun,1,1 clip: bandai 1,copy,3,"), std::string::npos) << t.csv;
  EXPECT_NE(t.csv.find("\nrun,1,1 clip: bandai 1,truth,,"), std::string::npos) << "ground truth has no errors: " << t.csv;
  EXPECT_TRUE(content_tables({}, evaluate_truth({}), {}).markdown.empty());
}
