// Smith predictor loop: with a perfect model the characteristic equation is the delay-free one.
#include <gtest/gtest.h>

#include <cmath>

#include "design/smith_loop.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

// An integrating plant with a lag, b/(s(τs + 1)), b = 1/300 m/(N s), τ = 1.5 ms, delay 9.625 ms
// (3.08 samples of 3.125 ms), and a PID: the transport loop's shape.
constexpr double kTs = 3.125e-3;
const TransferFunction kPlant{{1.0 / 300.0}, {1.5e-3, 1.0, 0.0}, 9.625e-3};

DiscreteTransferFunction Sampled(double delay_s) {
  TransferFunction g = kPlant;
  g.input_delay_s = delay_s;
  return Discretize(g, kTs);
}

TEST(SmithLoop, PerfectModelLeavesTheDelayFreeCharacteristicEquation) {
  const DiscreteTransferFunction p = Sampled(kPlant.input_delay_s), p0 = Sampled(0.0);
  const PidController pid{5.0e4, 50.0, 4.8e-3};
  const SmithLoopAnalysis smith = AnalyzeSmithLoop(p, p, p0, pid);
  const GainLimit delay_free = LargestStableGain(Series(DiscretePid(WithGain(pid, 1.0), kTs), p0));
  const GainLimit delayed = LargestStableGain(Series(DiscretePid(WithGain(pid, 1.0), kTs), p));
  ASSERT_TRUE(smith.gain_limit.k_max && delay_free.k_max && delayed.k_max);
  EXPECT_NEAR(*smith.gain_limit.k_max, *delay_free.k_max, 1e-6 * *delay_free.k_max);
  EXPECT_GT(*delay_free.k_max, 2.0 * *delayed.k_max);  // the delay is what limits the gain
  // Every root of 1 + C·P0 = 0 is a closed-loop pole of the Smith loop.
  const auto smith_poles = ClosedLoopPoles(smith.open_loop);
  for (const auto& root : ClosedLoopPoles(Series(DiscretePid(pid, kTs), p0))) {
    double nearest = 1e9;
    for (const auto& q : smith_poles) nearest = std::min(nearest, std::abs(q - root));
    EXPECT_LT(nearest, 1e-6) << root;
  }
  EXPECT_TRUE(smith.closed_loop_stable);  // K = 5e4 < delay-free k_max, though > the delayed one
  EXPECT_GT(pid.K, *delayed.k_max);
}

}  // namespace
}  // namespace dctsync::design
