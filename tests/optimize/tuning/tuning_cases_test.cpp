// The case sets: the uncertainty set's documented ranges, seeded independent streams, the tuning
// set (named scenarios, then draws) and the validation set (every built-in scenario, then draws).

#include "optimize/tuning/tuning_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/config/config_loader.hpp"
#include "sim/config/input_error.hpp"
#include "sim/plant/plant.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize {
namespace {

config::Config Resolve(const std::optional<std::string>& scenario, const std::vector<std::string>& sets) {
  config::ConfigRequest request{scenario, std::nullopt, sets};
  return config::ResolveConfig(request, sim::BuiltinScenarioPatch).config;
}

const UncertainParameter& Named(const std::vector<UncertainParameter>& set, const std::string& name) {
  for (const auto& p : set)
    if (p.name == name) return p;
  throw std::out_of_range(name);
}

TEST(UncertaintySet, RangesAreTheSpreadCutToThePhysicalRanges) {
  const sim::PlantParams nominal;
  const auto set = UncertaintySet(nominal, 0.5, 1.5);
  // Table 5.1's parameters carry the whole spread.
  for (const char* name : {"actuator_delay", "valve_time_constant", "fork_viscous_friction", "coupling_stiffness",
                           "sleeve_dynamic_friction", "drag", "drag_viscosity_100C"}) {
    EXPECT_DOUBLE_EQ(Named(set, name).low, 0.5) << name;
    EXPECT_DOUBLE_EQ(Named(set, name).high, 1.5) << name;
  }
  // The cone stops where mu/sin(theta) = 0.95; masses and J_i stay inside the ranges of docs/reference.md.
  const double sin_theta = std::sin(nominal.synchronizer.cone_half_angle_deg * M_PI / 180.0);
  EXPECT_NEAR(Named(set, "cone_friction").high * nominal.synchronizer.cone_friction / sin_theta, 0.95, 1e-12);
  EXPECT_NEAR(Named(set, "fork_mass").low * nominal.fork.mass_kg, 0.3, 1e-12);         // 0.3 kg is the nominal
  EXPECT_NEAR(Named(set, "fork_mass").high * nominal.fork.mass_kg, 0.45, 1e-12);       // +50 %
  EXPECT_NEAR(Named(set, "sleeve_mass").low * nominal.sleeve.mass_kg, 0.2, 1e-12);     // range floor
  EXPECT_NEAR(Named(set, "input_inertia").high * nominal.shafts.input_inertia_kg_m2, 0.004, 1e-12);
  EXPECT_NEAR(Named(set, "detent_force").high * 120.0, 150.0, 1e-9);                   // peak 120 N, range 30–150
  EXPECT_TRUE(Named(set, "backlash_m").absolute);
  EXPECT_DOUBLE_EQ(Named(set, "backlash_m").high, 2.0e-4);
  for (const auto& p : set) EXPECT_FALSE(p.reason.empty()) << p.name;
}

TEST(UncertaintySet, DrawsAreSeededUniformInsideTheRangesAndTheStreamsIndependent) {
  const auto set = UncertaintySet(sim::PlantParams{}, 0.5, 1.5);
  std::vector<double> largest(set.size(), 0.0), smallest(set.size(), 1e9);
  for (int k = 0; k < 400; ++k) {
    const auto d = Draw(set, 7, DrawStream::kTuning, k);
    ASSERT_EQ(d.values.size(), set.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
      EXPECT_GE(d.values[i], set[i].low);
      EXPECT_LE(d.values[i], set[i].high);
      largest[i] = std::max(largest[i], d.values[i]);
      smallest[i] = std::min(smallest[i], d.values[i]);
    }
  }
  for (std::size_t i = 0; i < set.size(); ++i) {  // 400 uniform draws cover all but ~1 % at each end
    EXPECT_GT(largest[i], set[i].high - 0.03 * (set[i].high - set[i].low)) << set[i].name;
    EXPECT_LT(smallest[i], set[i].low + 0.03 * (set[i].high - set[i].low)) << set[i].name;
  }
  EXPECT_EQ(Draw(set, 7, DrawStream::kTuning, 3).values, Draw(set, 7, DrawStream::kTuning, 3).values);
  EXPECT_NE(Draw(set, 7, DrawStream::kTuning, 3).values, Draw(set, 7, DrawStream::kTuning, 4).values);
  EXPECT_NE(Draw(set, 7, DrawStream::kTuning, 3).values, Draw(set, 8, DrawStream::kTuning, 3).values);
  EXPECT_NE(Draw(set, 7, DrawStream::kTuning, 3).values, Draw(set, 7, DrawStream::kValidation, 3).values);
}

TEST(UncertaintySet, ADrawMovesOnlyTheTruthTheSensorAndTheToothContact) {
  config::Config config = Resolve("param_variation_2", {});
  const config::Config before = config;
  const auto set = UncertaintySetOf(config);
  const auto d = Draw(set, 11, DrawStream::kValidation, 0);
  ApplyDraw(set, d, config);
  const auto& f = config.scenario.truth.factors;
  // Factors multiply the scenario's own (μ_cone × 0.52 of table 5.1's case 2 stays in).
  EXPECT_DOUBLE_EQ(f.cone_friction, 0.52 * d.values[8]);
  EXPECT_DOUBLE_EQ(f.drag, d.values[14]);
  EXPECT_DOUBLE_EQ(config.plant.sensor.backlash_m, d.values[16]);
  // The controller's beliefs (the nominal plant beyond the sensor) and the controller are untouched.
  config::Config nominal_only = config;
  nominal_only.plant.sensor = before.plant.sensor;
  nominal_only.plant.sleeve.dog_teeth = before.plant.sleeve.dog_teeth;
  EXPECT_EQ(config.plant.sleeve.dog_teeth.tooth_count, std::lround(d.values[19]));
  EXPECT_DOUBLE_EQ(config.plant.sleeve.dog_teeth.backlash_m, d.values[20]);
  EXPECT_DOUBLE_EQ(config.plant.sleeve.dog_teeth.chamfer_friction, d.values[21]);
  EXPECT_DOUBLE_EQ(config.plant.sleeve.dog_teeth.restitution, d.values[22]);
  EXPECT_EQ(config::WriteJson(nominal_only.plant), config::WriteJson(before.plant));
  EXPECT_EQ(config::WriteJson(config.controller), config::WriteJson(before.controller));
  // The true plant moves: J_i, the detent table, the drag law.
  const sim::PlantParams truth = sim::plant::TruePlantParams(config);
  EXPECT_DOUBLE_EQ(truth.shafts.input_inertia_kg_m2, before.plant.shafts.input_inertia_kg_m2 * d.values[11]);
  EXPECT_DOUBLE_EQ(truth.sleeve.detent.positions_m.back(), before.plant.sleeve.detent.positions_m.back() * d.values[13]);
  EXPECT_DOUBLE_EQ(truth.sleeve.detent.forces_N.back(), before.plant.sleeve.detent.forces_N.back() * d.values[12]);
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
  const auto set = UncertaintySetOf(base);
  EXPECT_EQ(cases[2].draw.values, Draw(set, base.seed, DrawStream::kTuning, 0).values);
  EXPECT_DOUBLE_EQ(cases[2].config.scenario.truth.factors.cone_friction, cases[2].draw.values[8]);
  base.tune.scenarios = {"norml"};
  EXPECT_THROW(BuildTuningCases(base, Resolve, {}), config::InputError);
}

TEST(TuningCases, TheScreeningPoolContinuesTheTuningStream) {
  config::Config base = Resolve(std::nullopt, {});
  base.tune.monte_carlo_draws = 2;
  base.tune.screening_draws = 3;
  const auto pool = BuildScreeningCases(base, Resolve, {});
  ASSERT_EQ(pool.size(), 3u);
  EXPECT_EQ(pool.front().name, "monte_carlo_3");  // after the tuning set's own two draws
  EXPECT_EQ(pool.back().name, "monte_carlo_5");
  // The same draws a larger tuning set would hold, none of the validation stream's.
  base.tune.monte_carlo_draws = 5;
  const auto tuning = BuildTuningCases(base, Resolve, {});
  EXPECT_EQ(pool.back().draw.values, tuning.back().draw.values);
  const auto set = UncertaintySetOf(base);
  for (int k = 0; k < 10; ++k)
    for (const auto& c : pool) EXPECT_NE(c.draw.values, Draw(set, base.seed, DrawStream::kValidation, k).values);
}

TEST(TuningCases, ValidationIsEveryBuiltinScenarioThenIndependentDraws) {
  config::Config base = Resolve(std::nullopt, {});
  base.tune.validation_draws = 2;
  base.tune.monte_carlo_draws = 2;
  const auto cases = BuildValidationCases(base, Resolve, {});
  const auto& builtin = sim::BuiltinScenarios();
  ASSERT_EQ(cases.size(), builtin.size() + 2);
  for (std::size_t i = 0; i < builtin.size(); ++i) {
    EXPECT_EQ(cases[i].name, builtin[i].name);
    // Each scenario keeps its own settings (e.g. sample_time_half's T_s).
    EXPECT_EQ(config::WriteJson(cases[i].config), config::WriteJson(Resolve(builtin[i].name, {})));
  }
  EXPECT_EQ(cases.back().name, "validation_2");
  const auto tuning = BuildTuningCases(base, Resolve, {});
  EXPECT_NE(cases.back().draw.values, tuning.back().draw.values);
}

TEST(TuningCases, TheSelectionDrawsAreNeitherTuningNorValidationDraws) {
  config::Config base = Resolve(std::nullopt, {});
  base.tune.selection_draws = 4;
  const auto selection = BuildSelectionCases(base, Resolve, {"scenario.oil_temperature_C=40"});
  ASSERT_EQ(selection.size(), 4u);
  EXPECT_EQ(selection.front().name, "selection_1");
  const auto set = UncertaintySetOf(base);
  for (int i = 0; i < 4; ++i) {
    const auto& c = selection[static_cast<std::size_t>(i)];
    EXPECT_TRUE(c.monte_carlo);
    EXPECT_DOUBLE_EQ(c.config.scenario.oil_temperature_C, 40.0);
    EXPECT_EQ(c.draw.values, Draw(set, base.seed, DrawStream::kSelection, i).values);
    for (int k = 0; k < 50; ++k) {
      EXPECT_NE(c.draw.values, Draw(set, base.seed, DrawStream::kTuning, k).values);
      EXPECT_NE(c.draw.values, Draw(set, base.seed, DrawStream::kValidation, k).values);
    }
  }
}

}  // namespace
}  // namespace dctsync::optimize
