#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "core/error.h"
#include "core/log.h"
#include "core/parallel.h"
#include "motion/load.h"
#include "motion/features.h"
#include "motion/motion_npz.h"
#include "motion/synthetic.h"
#include "synth/dataset.h"
#include "test_support.h"

using namespace strider;

TEST(Dataset, SubjectAndSplitRoles) {
  EXPECT_EQ(subject_of("a/16_15.amc"), "16");
  EXPECT_EQ(subject_of("105_03.bvh"), "105");
  EXPECT_EQ(subject_of("walk.npz"), "walk");
  Split s;
  EXPECT_EQ(s.role("09"), "test");
  EXPECT_EQ(s.role("35"), "test");
  EXPECT_EQ(s.role("13"), "validation");
  EXPECT_EQ(s.role("16"), "train");
}

TEST(Dataset, WindowsStrideAndPadTheTailWithTheEndPose) {
  DatasetClip c;
  c.features = compute_features(test::walking_motion(300));
  std::vector<DatasetClip> clips{c};
  WindowSet w = make_windows(clips, {0}, 240, 120);
  ASSERT_EQ(w.count(), 2);  // starts 0 and 120; the second runs past frame 299 and is padded
  EXPECT_EQ(w.start[1], 120);
  EXPECT_EQ(w.valid, (std::vector<int>{240, 180}));
  const int last = c.features.frames() - 1;
  for (int k = 0; k < kFeatures; ++k) {
    EXPECT_FLOAT_EQ(w.data(240 + 200, k), float(c.features.row(last)[k]));
    EXPECT_FLOAT_EQ(w.data(240 + 10, k), float(c.features.row(130)[k]));
  }
  DatasetClip tiny;
  tiny.features = compute_features(test::walking_motion(30));
  std::vector<DatasetClip> both{c, tiny};
  EXPECT_EQ(make_windows(both, {0, 1}).count(), 2) << "clips under 60 frames are skipped";
}

TEST(Dataset, MirrorSwapsSidesAndIsItsOwnInverse) {
  Features f = compute_features(test::walking_motion(120, 1.2, 0.5));
  MatrixF rows(f.frames(), kFeatures);
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < kFeatures; ++k) rows(t, k) = float(f.row(t)[k]);
  MatrixF m = rows;
  mirror_features(m);
  EXPECT_FLOAT_EQ(m(5, 3 + 3 * kLHip), -rows(5, 3 + 3 * kRHip));
  EXPECT_FLOAT_EQ(m(5, 4 + 3 * kLHip), rows(5, 4 + 3 * kRHip));
  EXPECT_FLOAT_EQ(m(5, kFeatYaw), -rows(5, kFeatYaw));
  EXPECT_FLOAT_EQ(m(5, kFeatVelZ), rows(5, kFeatVelZ));
  EXPECT_FLOAT_EQ(m(5, kFeatContacts), rows(5, kFeatContacts + 2));
  mirror_features(m);
  EXPECT_EQ(m, rows);
}

TEST(Dataset, NormalizationIsPerChannelAndKeepsConstantChannels) {
  MatrixF rows = MatrixF::Random(500, kFeatures) * 3.0f;
  rows.col(0).setZero();
  rows.col(10).array() += 5.0f;
  Normalization n;
  n.fit(rows);
  EXPECT_FLOAT_EQ(n.std[0], 1.0f) << "a constant channel keeps std 1";
  MatrixF x = rows;
  n.apply(x);
  EXPECT_NEAR(x.col(10).mean(), 0.0, 1e-4);
  EXPECT_NEAR(std::sqrt(x.col(10).squaredNorm() / 500), 1.0, 1e-3);
  n.invert(x);
  EXPECT_LT((x - rows).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Dataset, LoadsEveryClipOfAFolderAndSkipsUnreadableOnes) {
  test::ScratchDir dir;
  for (const char* name : {"01_01", "02_01"}) {
    JointMotion m = test::walking_motion(200);
    write_motion_npz(dir / (std::string(name) + ".npz"), m, compute_features(m));
  }
  dir.write("03_01.bvh", "HIERARCHY\nROOT broken\n");
  auto clips = load_clips(dir.path());
  ASSERT_EQ(clips.size(), 2u);
  EXPECT_EQ(clips[0].subject, "01");
  EXPECT_EQ(clips[1].name, "02_01");
  DatasetOptions strict;
  strict.skip_unreadable = false;
  EXPECT_THROW(load_clips(dir.path(), strict), InputError);
  EXPECT_THROW(load_clips(dir / "missing"), InputError);
}

// Clips load in parallel (synth/dataset.cpp), yet the clips, what their
// loading logged and the error that stops a strict load come in path order,
// on any thread count: here the first clips are the slowest to read, so two
// threads finish them last.
TEST(Dataset, AParallelLoadKeepsPathOrderInClipsMessagesAndErrors) {
  test::ScratchDir dir;
  const std::vector<std::string> names{"01_01", "02_01", "03_01", "04_01", "05_01", "06_01"};
  for (const std::string& name : names) {
    JointMotion m = test::walking_motion(120);
    write_motion_npz(dir / (name + ".npz"), m, compute_features(m));
  }
  DatasetOptions o;
  o.read_clip = [&](const std::filesystem::path& p, const LoadOptions& lo) {
    const std::string stem = p.stem().string();
    const long i = std::find(names.begin(), names.end(), stem) - names.begin();
    std::this_thread::sleep_for(std::chrono::milliseconds(30 * (6 - i)));
    log_info("reading " + stem);
    if (stem == "02_01" || stem == "05_01") fail(Where{p.string()}, "unreadable on purpose");
    return load_motion(p, lo);
  };
  const bool quiet = is_quiet();
  set_quiet(false);
  std::string serial_log;
  for (int threads : {1, 2}) {
    set_thread_count(threads);
    testing::internal::CaptureStderr();
    std::vector<DatasetClip> clips = load_clips(dir.path(), o);
    const std::string log = testing::internal::GetCapturedStderr();
    ASSERT_EQ(clips.size(), 4u) << threads << " threads";
    EXPECT_EQ(clips[0].name, "01_01");
    EXPECT_EQ(clips[1].name, "03_01");
    EXPECT_EQ(clips[3].name, "06_01");
    size_t at = 0;
    for (const char* line : {"reading 01_01", "reading 02_01", "skipping: ", "02_01.npz", "reading 03_01", "reading 04_01",
                                    "reading 05_01", "05_01.npz", "reading 06_01"}) {
      const size_t next = log.find(line, at);
      ASSERT_NE(next, std::string::npos) << "'" << line << "' out of order with " << threads << " threads:\n" << log;
      at = next;
    }
    if (threads == 1) serial_log = log;
    EXPECT_EQ(log, serial_log) << "the log differs with " << threads << " threads";
    DatasetOptions strict = o;
    strict.skip_unreadable = false;
    testing::internal::CaptureStderr();
    try {
      load_clips(dir.path(), strict);
      ADD_FAILURE() << "a strict load of unreadable clips succeeded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("02_01.npz"), std::string::npos) << e.what();
    }
    testing::internal::GetCapturedStderr();
  }
  set_thread_count(0);
  set_quiet(quiet);
}
