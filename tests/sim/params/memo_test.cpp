// Memo: one computation per distinct key, shared across threads; the memoised users give what a
// fresh computation gives and follow a changed parameter.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "design/zoh.hpp"
#include "sim/control/drag_estimation.hpp"
#include "sim/model/transport_model.hpp"
#include "sim/params/memo.hpp"

namespace dctsync::sim {
namespace {

TEST(Memo, ComputesOncePerDistinctKeyAndEvictsTheOldest) {
  Memo<double, double> memo(2);
  int calls = 0;
  auto square = [&calls](double x) { ++calls; return x * x; };
  EXPECT_EQ(*memo.Get(3.0, square), 9.0);
  EXPECT_EQ(memo.Get(3.0, square), memo.Get(3.0, square));  // the same kept value
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(*memo.Get(4.0, square), 16.0);
  EXPECT_EQ(*memo.Get(5.0, square), 25.0);  // capacity 2: 3 is evicted
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(*memo.Get(3.0, square), 9.0);
  EXPECT_EQ(calls, 4);
  // NaN never equals itself: computed every time, never a wrong hit.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(*memo.Get(nan, square)));
  EXPECT_TRUE(std::isnan(*memo.Get(nan, square)));
  EXPECT_EQ(calls, 6);
}

TEST(Memo, ThreadsShareOneValuePerKey) {
  Memo<int, int> memo(8);
  std::atomic<int> calls{0};
  std::vector<std::thread> threads;
  std::vector<int> seen(16, 0);
  for (int t = 0; t < 16; ++t)
    threads.emplace_back([&, t] { seen[static_cast<std::size_t>(t)] = *memo.Get(t % 2, [&calls](int k) { ++calls; return 10 + k; }); });
  for (auto& t : threads) t.join();
  for (int t = 0; t < 16; ++t) EXPECT_EQ(seen[static_cast<std::size_t>(t)], 10 + t % 2);
  EXPECT_GE(calls.load(), 2);  // two keys; a race may compute one twice, but one value is kept
  EXPECT_EQ(memo.Get(0, [](int) { return -1; }), memo.Get(0, [](int) { return -2; }));
}

TEST(Memo, TransportLoopPlantIsTheDelayedZohAndFollowsThePlant) {
  PlantParams plant;
  for (int round = 0; round < 2; ++round) {
    design::DiscreteTransferFunction fresh = design::Discretize(TransportModel(plant), 3.125e-3);
    fresh.delay_samples += 1;
    for (int repeat = 0; repeat < 2; ++repeat) {
      const design::DiscreteTransferFunction kept = TransportLoopPlant(plant, 3.125e-3, 1);
      EXPECT_EQ(kept.num, fresh.num);
      EXPECT_EQ(kept.den, fresh.den);
      EXPECT_EQ(kept.delay_samples, fresh.delay_samples);
      EXPECT_EQ(kept.sample_time_s, fresh.sample_time_s);
    }
    plant.coupling.stiffness_N_per_m *= 2.0;
  }
}

TEST(Memo, DragFitIsTheFreshFitAndFollowsTheDrag) {
  DragParams drag;
  const DragFitParams grid;
  for (int round = 0; round < 2; ++round) {
    const DragModel fresh = FitDragModel([&drag](double w, double t) { return drag.TorqueAt(w, t); }, grid);
    const DragModel kept = FitDragModel(drag, grid);
    EXPECT_EQ(kept.c_k, fresh.c_k);
    EXPECT_EQ(kept.c_m, fresh.c_m);
    drag.static_torque_N_m *= 1.5;
  }
}

}  // namespace
}  // namespace dctsync::sim
