#include "design/loop_analysis.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "dct_like_plant.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

TEST(LoopAnalysis, PControlGainLimitEqualsGainMargin) {
  // For a single phase crossover, k_max of K·L0 is the gain margin of L0 (Octave reference 2.50
  // continuous, 1.412 after ZOH at 0.3 s).
  const TransferFunction plant{{24.0}, {1.0, 6.0, 11.0, 6.0}, 0.0};
  const LoopAnalysis c = AnalyzeLoop(plant, {1.0, 0.0, 0.0});
  ASSERT_TRUE(c.gain_limit.k_max && c.margins.gain_margin);
  EXPECT_NEAR(*c.gain_limit.k_max, 2.5, 1e-10);
  EXPECT_NEAR(*c.margins.gain_margin, 2.5, 1e-10);
  EXPECT_TRUE(c.closed_loop_stable);
  const LoopAnalysis d = AnalyzeLoop(Discretize(plant, 0.3), {1.0, 0.0, 0.0}, 0);
  ASSERT_TRUE(d.gain_limit.k_max && d.margins.gain_margin);
  EXPECT_NEAR(*d.gain_limit.k_max, 1.412, 0.005 * 1.412);
  EXPECT_NEAR(*d.gain_limit.k_max, *d.margins.gain_margin, 1e-8);
  // 200 log points plus the loop's own frequencies (crossovers, peaks).
  EXPECT_GE(d.sensitivities.sensitivity.frequency_rad_per_s.size(), 200u);
  EXPECT_LE(d.sensitivities.sensitivity.frequency_rad_per_s.size(), 206u);
}

// The margins come from crossovers found by root finding, so the number of reported points
// changes nothing in them; the reported grid passes through every crossover.
TEST(LoopAnalysis, MarginsDoNotDependOnFrequencyPoints) {
  const TransferFunction plant = testing::FifthOrderPlant();
  const double T = 3.125e-3;
  const PidController pid{1.1e4, 52.0, 4.81e-3};
  LoopAnalysisOptions coarse, fine;
  coarse.frequency_points = 10;
  fine.frequency_points = 20000;
  for (const bool discrete : {true, false}) {
    const LoopAnalysis a = discrete ? AnalyzeLoop(Discretize(plant, T), pid, 1, coarse) : AnalyzeLoop(plant, pid, coarse);
    const LoopAnalysis b = discrete ? AnalyzeLoop(Discretize(plant, T), pid, 1, fine) : AnalyzeLoop(plant, pid, fine);
    ASSERT_TRUE(a.margins.gain_margin && a.margins.phase_margin_deg);
    EXPECT_EQ(*a.margins.gain_margin, *b.margins.gain_margin);
    EXPECT_EQ(*a.margins.phase_margin_deg, *b.margins.phase_margin_deg);
    EXPECT_EQ(*a.margins.delay_margin_s, *b.margins.delay_margin_s);
    EXPECT_EQ(a.margins.ms, b.margins.ms);
    EXPECT_EQ(a.margins.disk.alpha, b.margins.disk.alpha);
    const auto& grid = a.open_loop_response.frequency_rad_per_s;
    EXPECT_TRUE(std::find(grid.begin(), grid.end(), *a.margins.gain_crossover_rad_per_s) != grid.end());
    EXPECT_TRUE(std::find(grid.begin(), grid.end(), *a.margins.phase_crossover_rad_per_s) != grid.end());
  }
}

TEST(LoopAnalysis, DiscretePidVersusPdOnFifthOrderPlant) {
  // Table 4.5 tuning on b/s·e^{−sL} with L = delay + one control sample; K = 0.3·K̃.
  const double T = 3.125e-3, L = 6.5e-3 + T, b = 1.0 / 300;
  const double k_zn = 1.2 / (b * L);
  const DiscreteTransferFunction plant = Discretize(testing::FifthOrderPlant(), T);
  const LoopAnalysis pid = AnalyzeLoop(plant, {0.3 * k_zn, 1.0 / (2 * L), L / 2}, 1);
  const LoopAnalysis pd = AnalyzeLoop(plant, {0.3 * k_zn, 0.0, L / 2}, 1);
  ASSERT_TRUE(pid.gain_limit.k_max && pd.gain_limit.k_max);
  // Adding the integrator lowers the largest stable gain and raises the overshoot.
  EXPECT_LT(*pid.gain_limit.k_max, *pd.gain_limit.k_max);
  EXPECT_LT(*pid.gain_limit.k_max, k_zn);  // K̃ itself is too large for the discrete loop
  ASSERT_TRUE(pid.step.info.overshoot_pct && pd.step.info.overshoot_pct);
  EXPECT_GT(*pid.step.info.overshoot_pct, *pd.step.info.overshoot_pct + 10.0);
  EXPECT_NEAR(*pid.step.info.final_value, 1.0, 1e-12);
  EXPECT_TRUE(pid.closed_loop_stable && pd.closed_loop_stable);
  EXPECT_TRUE(pid.margins.phase_margin_deg && pid.margins.delay_margin_samples);
  EXPECT_THROW(AnalyzeLoop(plant, {1.0, 0.0, 0.0}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::design
