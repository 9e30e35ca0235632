// The tuning problem: margin constraints from the linear design, bad design points as statuses.

#include "optimize/tuning/tuning_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "optimize/tuning/default_design_vector.hpp"
#include "sim/analysis/transport_margins.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize {
namespace {

config::Config Frozen() {
  config::Config c = config::ResolveConfig({}, sim::BuiltinScenarioPatch).config;
  c.controller.transport.derive_from_model = false;
  return c;
}

std::vector<TuningCase> NormalOnly(const config::Config& c) { return {{"normal", c, false, {}}}; }

TEST(TuningProblem, MarginConstraintRejectsAnUnstableGainSet) {
  const config::Config base = Frozen();
  const std::vector<DesignVariable> vars = {{"controller.transport.before_sync.K_N_per_m", 1.0e3, 2.0e5}};
  const TuningProblem problem(base, NormalOnly(base), vars, GoalOf(base.tune), 1);
  // T4: the largest stable K of the PID loop is ≈3.1e4 N/m (docs/reference.md); 1e5 is far beyond it.
  const auto unstable = problem.MarginConstraints({1.0e5});
  EXPECT_GT(unstable[0], 0.0);  // before_sync.gain_margin violated
  EXPECT_GT(unstable[1], 0.0);  // before_sync.phase_margin violated
  // A small gain on the same loop keeps a gain margin of more than 6 dB.
  EXPECT_LT(problem.MarginConstraints({2.0e3})[0], 0.0);
  const auto names = problem.ConstraintNames();
  // 4 states × (GM, PM), the reachable force and the 4 clean-engagement constraints (no baseline, no cap).
  ASSERT_EQ(names.size(), 13u);
  EXPECT_EQ(names[0], "before_sync.gain_margin");
  EXPECT_EQ(names[8], "sync_force_reachable");
  EXPECT_EQ(names[9], "clean_engagement.all_engaged");
  EXPECT_EQ(names[12], "clean_engagement.second_force_peak");
}

TEST(TuningProblem, GainMarginConstraintIsZeroAtSixDecibelsBelowTheLargestStableGain) {
  const config::Config base = Frozen();
  const std::vector<DesignVariable> vars = {{"controller.transport.before_sync.K_N_per_m", 1.0e3, 2.0e5}};
  TuningGoal goal = GoalOf(base.tune);
  const TuningProblem problem(base, NormalOnly(base), vars, goal, 1);
  // The gain margin of a loop K·L0 is k_max/K: at K = k_max/2 it is 20·log10(2) = 6.02 dB.
  double lo = 1.0e3, hi = 1.0e5;  // bisection on where the solves accept the gain-margin constraint
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (problem.MarginConstraints({mid})[0] <= kTuneConstraintTolerance ? lo : hi) = mid;
  }
  const double k_at_6dB = lo;
  // Accepted means met: the largest accepted gain keeps the 6 dB itself, not 6 dB minus the tolerance.
  const config::Config at = problem.vector().Apply({k_at_6dB});
  const auto margins = sim::TransportLoopMargins(at.plant, at.controller);
  ASSERT_TRUE(margins[0].gain_margin_dB);
  EXPECT_GE(*margins[0].gain_margin_dB, 6.0);
  EXPECT_LT(*margins[0].gain_margin_dB, 6.0 + 1e-4);
  // Independent: the root locus' exact k_max of the same loop (REFERENCE T4 ≈ 3.1e4 N/m).
  EXPECT_GT(k_at_6dB, 0.45 * 3.1e4);
  EXPECT_LT(k_at_6dB, 0.55 * 3.1e4);
}

TEST(TuningProblem, ObjectiveFromTheSimulationAndBadPointsAsStatus) {
  config::Config base = Frozen();
  base.tune.scenarios = {"normal"};
  const std::vector<DesignVariable> vars = {{"controller.sync.f_max_N", 100.0, 500.0},
                                            {"controller.sync.f_ss_N", 50.0, 200.0}};
  const TuningProblem problem(base, NormalOnly(base), vars, GoalOf(base.tune), 2);
  const TuningEvaluation e = problem.Evaluate(problem.vector().start());
  ASSERT_TRUE(e.valid) << e.error;
  ASSERT_EQ(e.cases.size(), 1u);
  EXPECT_TRUE(std::isfinite(e.objective));
  EXPECT_GT(e.objective, 0.0);
  EXPECT_EQ(e.constraints.size(), problem.ConstraintNames().size());
  // f_ss above f_max breaks a configuration rule: no simulation, a status instead.
  const TuningEvaluation bad = problem.Evaluate({120.0, 150.0});
  EXPECT_FALSE(bad.valid);
  EXPECT_NE(bad.error.find("f_ss_N"), std::string::npos) << bad.error;
  EXPECT_TRUE(std::isnan(bad.objective));
  // Beyond what the actuator reaches with the back pressure (387 N): refused, named.
  const TuningEvaluation unreachable = problem.Evaluate({450.0, 75.0});
  EXPECT_FALSE(unreachable.valid);
  EXPECT_NE(unreachable.error.find("design vector: controller.sync.f_max_N = 450 N"), std::string::npos)
      << unreachable.error;
  EXPECT_NE(unreachable.error.find("saturate"), std::string::npos) << unreachable.error;
}

}  // namespace
}  // namespace dctsync::optimize
