// The one epoch loop (synth/training_loop.h): best by validation, early
// stopping, one shuffle per epoch from the caller's rng, and a resumed run
// that continues where the first stopped.
#include <gtest/gtest.h>

#include <set>

#include "synth/training_loop.h"

using namespace strider;

namespace {
// Validation losses per epoch; the loop stops `patience` epochs after the best.
TrainingLoop scripted(const std::vector<double>& validation, std::vector<int>* saved, std::vector<std::vector<int>>* orders) {
  TrainingLoop loop;
  loop.epochs = int(validation.size());
  loop.patience = 2;
  loop.batch = 3;
  loop.windows = 7;
  auto epoch = std::make_shared<int>(0);
  loop.begin_epoch = [epoch, orders] {
    ++*epoch;
    if (orders) orders->emplace_back();
  };
  loop.step = [orders](const std::vector<int>& order, size_t first, int count) {
    EXPECT_LE(first + size_t(count), order.size());
    if (orders)
      for (int i = 0; i < count; ++i) orders->back().push_back(order[first + size_t(i)]);
    return 1.0;
  };
  loop.validate = [epoch, validation](double) { return validation[size_t(*epoch - 1)]; };
  loop.save_best = [saved](const EpochRecord& r) { saved->push_back(r.epoch); };
  return loop;
}
}  // namespace

TEST(TrainingLoop, KeepsTheBestAndStopsAfterPatienceEpochsWithoutOne) {
  std::vector<int> saved;
  std::vector<std::vector<int>> orders;
  std::mt19937_64 rng(1);
  LoopResult r = run_training_loop(scripted({5, 3, 4, 2, 2.5, 2.2, 1, 0.5}, &saved, &orders), rng);
  EXPECT_EQ(saved, (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(r.state.best_epoch, 4);
  EXPECT_DOUBLE_EQ(r.state.best, 2);
  EXPECT_EQ(r.epochs_run, 6) << "epochs 5 and 6 did not improve on 4: stop, never seeing epoch 7's 1.0";
  ASSERT_EQ(orders.size(), 6u);
  for (const auto& o : orders) {
    EXPECT_EQ(o.size(), 7u) << "every window once per epoch, in batches of 3, 3, 1";
    EXPECT_EQ(std::set<int>(o.begin(), o.end()).size(), 7u);
  }
  EXPECT_NE(orders[0], orders[1]) << "shuffled anew each epoch";
}

TEST(TrainingLoop, AResumedRunContinuesTheSameStream) {
  const std::vector<double> v = {5, 4, 3, 2, 1};
  std::vector<int> saved_a, saved_b;
  std::vector<std::vector<int>> straight, split;
  std::mt19937_64 rng_a(9), rng_b(9);
  LoopResult whole = run_training_loop(scripted(v, &saved_a, &straight), rng_a);
  TrainingLoop first = scripted(v, &saved_b, &split);
  first.epochs = 2;
  LoopResult half = run_training_loop(first, rng_b);
  TrainingLoop rest = scripted(v, &saved_b, &split);
  // The resumed loop's validation hook counts epochs from its own start.
  rest.validate = [&v, &split](double) { return v[split.size() - 1]; };
  LoopResult resumed = run_training_loop(rest, rng_b, half.state);
  EXPECT_EQ(split, straight) << "the same shuffles, epoch for epoch";
  EXPECT_EQ(saved_b, saved_a);
  EXPECT_EQ(resumed.state.best_epoch, whole.state.best_epoch);
  EXPECT_EQ(resumed.epochs_run, 5);
}
