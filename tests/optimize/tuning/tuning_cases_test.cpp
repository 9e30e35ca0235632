// The tuning set: named scenarios, then seeded Monte Carlo draws of the table 5.1 parameters.

#include "optimize/tuning/tuning_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/config/config_loader.hpp"
#include "sim/config/input_error.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize {
namespace {

config::Config Resolve(const std::optional<std::string>& scenario, const std::vector<std::string>& sets) {
  config::ConfigRequest request{scenario, std::nullopt, sets};
  return config::ResolveConfig(request, sim::BuiltinScenarioPatch).config;
}

std::vector<double> FactorsOf(const sim::TruthFactors& f) {
  return {f.actuator_delay,       f.valve_time_constant, f.fork_viscous_friction,
          f.fork_coulomb_friction, f.fork_static_friction, f.coupling_stiffness,
          f.coupling_damping,     f.sleeve_dynamic_friction, f.cone_friction};
}

TEST(TuningCases, DrawsAreSeededInsideTheRangeAndStopShortOfSelfLocking) {
  const sim::PlantParams nominal;
  const double self_locking =
      0.95 * std::sin(nominal.synchronizer.cone_half_angle_deg * M_PI / 180.0) / nominal.synchronizer.cone_friction;
  ASSERT_LT(self_locking, 1.5);  // with the nominal cone, the upper end is cut
  double largest_cone = 0.0;
  for (int k = 0; k < 200; ++k) {
    const auto f = FactorsOf(DrawTruthFactors(7, k, 0.5, 1.5, nominal));
    for (double v : f) {
      EXPECT_GE(v, 0.5);
      EXPECT_LT(v, 1.5);
    }
    EXPECT_LT(f[8], self_locking);
    largest_cone = std::max(largest_cone, f[8]);
  }
  EXPECT_GT(largest_cone, 0.9 * self_locking);  // the cut range is still covered
  EXPECT_EQ(FactorsOf(DrawTruthFactors(7, 3, 0.5, 1.5, nominal)), FactorsOf(DrawTruthFactors(7, 3, 0.5, 1.5, nominal)));
  EXPECT_NE(FactorsOf(DrawTruthFactors(7, 3, 0.5, 1.5, nominal)), FactorsOf(DrawTruthFactors(7, 4, 0.5, 1.5, nominal)));
  EXPECT_NE(FactorsOf(DrawTruthFactors(7, 3, 0.5, 1.5, nominal)), FactorsOf(DrawTruthFactors(8, 3, 0.5, 1.5, nominal)));
}

TEST(TuningCases, ScenariosThenDrawsOnTheBaseScenario) {
  config::Config base = Resolve(std::nullopt, {});
  base.tune.scenarios = {"normal", "cold_negative_slip"};
  base.tune.monte_carlo_draws = 3;
  const auto cases = BuildTuningCases(base, Resolve, {"scenario.oil_temperature_C=40"});
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(cases[0].name, "normal");
  EXPECT_EQ(cases[1].name, "cold_negative_slip");
  EXPECT_EQ(cases[4].name, "monte_carlo_3");
  EXPECT_TRUE(cases[2].monte_carlo);
  EXPECT_FALSE(cases[1].monte_carlo);
  for (const auto& c : cases) EXPECT_DOUBLE_EQ(c.config.scenario.oil_temperature_C, 40.0);  // the operating point wins
  const auto drawn = DrawTruthFactors(base.seed, 0, 0.5, 1.5, base.plant);
  EXPECT_EQ(FactorsOf(cases[2].config.scenario.truth.factors), FactorsOf(drawn));
  base.tune.scenarios = {"norml"};
  EXPECT_THROW(BuildTuningCases(base, Resolve, {}), config::InputError);
}

}  // namespace
}  // namespace dctsync::optimize
