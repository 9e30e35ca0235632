#include "design/frequency_response.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

TEST(FrequencyResponse, LogGridEndpointsAndValidation) {
  const auto g = LogGrid(0.1, 1000.0, 5);
  EXPECT_DOUBLE_EQ(g.front(), 0.1);
  EXPECT_DOUBLE_EQ(g.back(), 1000.0);
  EXPECT_NEAR(g[1], 1.0, 1e-12);
  EXPECT_THROW(LogGrid(0.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(LogGrid(2.0, 1.0, 10), std::invalid_argument);
  EXPECT_THROW(LogGrid(1.0, 2.0, 1), std::invalid_argument);
}

TEST(FrequencyResponse, DelayedIntegratorPhaseIsUnwrappedAnalytically) {
  // b/s·e^{−sL}: |G| = b/ω, phase = −90° − ωL (deg), continuing below −180° without jumps.
  const double b = 2.0, L = 0.5;
  const auto grid = LogGrid(0.01, 100.0, 400);
  const auto r = ComputeFrequencyResponse(TransferFunction{{b}, {1.0, 0.0}, L}, grid);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_NEAR(r.magnitude[i], b / grid[i], 1e-12 * b / grid[i]);
    EXPECT_NEAR(r.magnitude_dB[i], 20 * std::log10(b / grid[i]), 1e-10);
    EXPECT_NEAR(r.phase_deg[i], -90.0 - grid[i] * L * 180 / std::numbers::pi, 1e-9);
  }
}

TEST(FrequencyResponse, DiscreteResponseAndSensitivitiesSumToOne) {
  const DiscreteTransferFunction l{{0.4}, {1.0, -1.0}, 0.1, 1};
  const auto grid = LogGrid(0.01, std::numbers::pi / 0.1, 50);
  const auto r = ComputeFrequencyResponse(l, grid);
  const auto st = ComputeSensitivities(ToFrequencyFunction(l), grid);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    EXPECT_NEAR(std::abs(r.value[i] - EvaluateAtFrequency(l, grid[i])), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(st.sensitivity.value[i] + st.complementary.value[i] - 1.0), 0.0, 1e-13);
  }
  // Integrator: |S| → 0 at low frequency (≈ ω T/0.4), |T| → 1.
  EXPECT_NEAR(st.sensitivity.magnitude.front(), 0.01 * 0.1 / 0.4, 1e-4);
  EXPECT_NEAR(st.complementary.magnitude.front(), 1.0, 1e-3);
}

}  // namespace
}  // namespace dctsync::design
