// The benchmarks' statistics (tools/bench_stats.h): the sign test that
// `strider-bench threads` uses to say whether 2 threads ran slower than 1.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tools/bench_stats.h"

using namespace strider::bench;

TEST(BenchStats, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 3) << "the upper median of an even count";
  EXPECT_EQ(median({7}), 7);
}

TEST(BenchStats, BinomialTailMatchesTheSumsByHand) {
  EXPECT_DOUBLE_EQ(binomial_tail(7, 0, 1.0 / 3), 1.0);
  EXPECT_NEAR(binomial_tail(5, 5, 1.0 / 3), std::pow(1.0 / 3, 5), 1e-12);
  EXPECT_NEAR(binomial_tail(3, 2, 0.5), 0.5, 1e-12) << "(3 + 1) / 8";
  EXPECT_NEAR(binomial_tail(4, 1, 0.25), 1 - std::pow(0.75, 4), 1e-12);
  EXPECT_EQ(binomial_tail(4, 5, 0.25), 0.0);
}

TEST(BenchStats, ASecondArmSlowerInEveryRoundIsUnlikelyByChance) {
  const std::vector<double> a = {10, 11, 10, 12, 10, 11, 10, 10, 11, 10}, again = {10.5, 10, 11, 11, 10, 10, 11, 10, 10, 11};
  std::vector<double> b;
  for (size_t i = 0; i < a.size(); ++i) b.push_back(std::max(a[i], again[i]) + 0.5);
  const TurnsSignTest t = sign_test_in_turns(a, b, again);
  EXPECT_EQ(t.rounds, 10);
  EXPECT_EQ(t.b_slowest, 10);
  EXPECT_EQ(t.b_fastest, 0);
  EXPECT_LT(t.p_slower, 1e-4);
  EXPECT_DOUBLE_EQ(t.p_faster, 1.0);
}

TEST(BenchStats, ThreeRoundsCanNeverShowASlowdownAtOnePercent) {
  const TurnsSignTest t = sign_test_in_turns({1, 1, 1}, {2, 2, 2}, {1, 1, 1});
  EXPECT_EQ(t.b_slowest, 3);
  EXPECT_NEAR(t.p_slower, 1.0 / 27, 1e-12) << "why strider-bench threads runs at least 5 rounds";
}

// The test's premise: were B no slower than A, B is the slowest of a round's
// three runs a third of the time, even when the load drifts between rounds.
TEST(BenchStats, AnArmLikeTheOtherIsTheSlowestAThirdOfTheTime) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> noise(0, 0.3);
  std::vector<double> a, b, again;
  for (int r = 0; r < 30000; ++r) {
    const double load = 1 + 3 * double(r % 100) / 100;  // a slow drift of the machine's load
    a.push_back(load * noise(rng));
    b.push_back(load * noise(rng));
    again.push_back(load * noise(rng));
  }
  const TurnsSignTest t = sign_test_in_turns(a, b, again);
  EXPECT_NEAR(double(t.b_slowest) / t.rounds, 1.0 / 3, 0.01);
  EXPECT_NEAR(double(t.b_fastest) / t.rounds, 1.0 / 3, 0.01);
  EXPECT_GT(t.p_slower, 0.01);
}
