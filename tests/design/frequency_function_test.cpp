#include "design/frequency_function.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

TEST(FrequencyFunction, DiscreteDelayBecomesSeconds) {
  const FrequencyFunction f = ToFrequencyFunction(DiscreteTransferFunction{{1.0}, {1.0, -0.5}, 0.01, 3});
  EXPECT_DOUBLE_EQ(f.delay_s, 0.03);
  EXPECT_NEAR(std::abs(f(20.0) - EvaluateAtFrequency(DiscreteTransferFunction{{1.0}, {1.0, -0.5}, 0.01, 3}, 20.0)), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(f.NaturalRange().second, std::numbers::pi / 0.01);
}

TEST(FrequencyFunction, NaturalRangeSpansTheDynamics) {
  const auto [lo, hi] = ToFrequencyFunction(TransferFunction{{1.0}, {1.0, 101.0, 100.0}, 0.0}).NaturalRange();
  EXPECT_DOUBLE_EQ(lo, 1e-2);  // pole at 1 rad/s, two decades below
  EXPECT_NEAR(hi, 1e4, 1e-8);  // pole at 100 rad/s, two decades above
  EXPECT_THROW(ToFrequencyFunction(TransferFunction{{1.0}, {0.0, 1.0}, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::design
