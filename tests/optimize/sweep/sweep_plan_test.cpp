// Case generation: grid order, seeded draws that depend on the case index alone, Latin-hypercube
// strata, the one-at-a-time layout, and bad sweeps refused before any case runs.

#include "optimize/sweep/sweep_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "optimize/sweep/sweep_case.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize::sweep {
namespace {

config::ResolvedConfig Resolve(const std::string& json) {
  config::ResolvedConfig r;
  config::ApplyPatch(config::Json::parse(json), "test", r);
  config::Validate(r.config, "", r.sources);
  config::ResolveDerivedFields(r);
  return r;
}

SweepPlan Plan(const std::string& json) {
  const auto r = Resolve(json);
  return MakeSweepPlan(r.config, {r});
}

std::string ErrorOf(const std::string& json) {
  try {
    Plan(json);
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepPlan, GridVariesTheLastAxisFastestAndHitsTheRangeEnds) {
  const auto plan = Plan(R"({"sweep": {"axes": [{"path": "plant.hydraulics.delay_s", "values": [0.005, 0.008]},
      {"path": "scenario.oil_temperature_C", "min": 10, "max": 90, "count": 5}]}})");
  ASSERT_EQ(plan.cases, 10u);
  EXPECT_EQ(plan.CasePoint(0)[0].value, 0.005);
  EXPECT_EQ(plan.CasePoint(0)[1].value, 10.0);
  EXPECT_EQ(plan.CasePoint(1)[1].value, 30.0);
  EXPECT_EQ(plan.CasePoint(4)[1].value, 90.0);
  EXPECT_EQ(plan.CasePoint(5)[0].value, 0.008);
  EXPECT_EQ(plan.CasePoint(5)[1].value, 10.0);
}

TEST(SweepPlan, MonteCarloDrawsDependOnTheCaseIndexAndSeedOnly) {
  const std::string spec = R"({"seed": SEED, "sweep": {"mode": "monte_carlo", "cases": 500,
      "axes": [{"path": "plant.fork.mass_kg", "factor_min": 0.5, "factor_max": 1.5},
               {"path": "plant.hydraulics.delay_s", "min": 0.004, "max": 0.009}]}})";
  auto with_seed = [&](const char* seed) { return std::regex_replace(spec, std::regex("SEED"), seed); };
  const auto a = Plan(with_seed("7")), b = Plan(with_seed("7")), c = Plan(with_seed("8"));
  // Backwards order, as a shard or rank would ask: the same points.
  for (std::size_t i = a.cases; i-- > 0;) {
    EXPECT_EQ(a.CasePoint(i)[0].value, b.CasePoint(i)[0].value);
    EXPECT_TRUE(a.CasePoint(i)[0].factor);
    EXPECT_FALSE(a.CasePoint(i)[1].factor);
  }
  EXPECT_NE(a.CasePoint(3)[0].value, c.CasePoint(3)[0].value);
  // Uniform on the range: mean within 4 standard errors of the midpoint, every draw inside.
  double sum = 0.0;
  for (std::size_t i = 0; i < a.cases; ++i) {
    const double v = a.CasePoint(i)[1].value;
    EXPECT_GE(v, 0.004);
    EXPECT_LT(v, 0.009);
    sum += v;
  }
  const double se = 0.005 / std::sqrt(12.0 * a.cases);
  EXPECT_NEAR(sum / a.cases, 0.0065, 4 * se);
}

TEST(SweepPlan, LatinHypercubePutsOneCaseInEveryStratumOfEveryAxis) {
  const auto plan = Plan(R"({"sweep": {"mode": "latin_hypercube", "cases": 64,
      "axes": [{"path": "plant.fork.mass_kg", "factor_min": 0.5, "factor_max": 1.5},
               {"path": "scenario.oil_temperature_C", "min": 0, "max": 64}]}})");
  for (std::size_t j = 0; j < 2; ++j) {
    std::set<int> strata;
    for (std::size_t i = 0; i < plan.cases; ++i) {
      const auto p = plan.CasePoint(i)[j];
      const double u = j == 0 ? (p.value - 0.5) : p.value / 64.0;
      strata.insert(static_cast<int>(std::floor(u * 64)));
    }
    EXPECT_EQ(strata.size(), 64u) << "axis " << j;
  }
}

TEST(SweepPlan, OneAtATimeIsNominalThenEachAxisLowAndHigh) {
  const auto plan = Plan(R"({"sweep": {"mode": "one_at_a_time",
      "axes": [{"path": "plant.fork.mass_kg", "factor_min": 0.5, "factor_max": 1.5},
               {"path": "scenario.oil_temperature_C", "values": [80, 20, 50]}]}})");
  ASSERT_EQ(plan.cases, 5u);
  for (std::size_t j = 0; j < 2; ++j) EXPECT_TRUE(plan.CasePoint(0)[j].factor && plan.CasePoint(0)[j].value == 1.0);
  EXPECT_EQ(plan.CasePoint(1)[0].value, 0.5);
  EXPECT_EQ(plan.CasePoint(2)[0].value, 1.5);
  EXPECT_EQ(plan.CasePoint(2)[1].value, 1.0);  // the other axis stays nominal
  EXPECT_EQ(plan.CasePoint(3)[1].value, 20.0);
  EXPECT_EQ(plan.CasePoint(4)[1].value, 80.0);
}

TEST(SweepPlan, BadSweepsNameTheFieldTheValueAndTheRule) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"sweep": {"axes": []}})", "sweep.axes: no axes"},
      {R"({"sweep": {"axes": [{"path": "plant.fork.mas_kg", "values": [1]}]}})", "did you mean 'plant.fork.mass_kg'"},
      {R"({"sweep": {"axes": [{"path": "scenario.name", "values": [1]}]}})", "must be a numeric leaf"},
      {R"({"sweep": {"axes": [{"path": "plant.fork", "values": [1]}]}})", "a group"},
      {R"({"sweep": {"axes": [{"path": "plant.synchronizer.friction_surfaces", "min": 1, "max": 3, "count": 3}]}})",
       "is an integer"},
      {R"({"sweep": {"mode": "monte_carlo", "axes": [{"path": "scenario.slip_at_sync_start_rad_per_s", "factor_min": 0.5, "factor_max": 2}]}})",
       "null in the base"},
  };
  for (const auto& [json, named] : cases) EXPECT_NE(ErrorOf(json).find(named), std::string::npos) << json << "\n" << ErrorOf(json);
}

TEST(SweepPlan, TheConfigRulesRefuseEmptyInvertedAndZeroCaseSweeps) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"sweep": {"axes": [{"path": "plant.fork.mass_kg", "min": 0.5, "max": 0.4, "count": 3}]}})",
       "sweep.axes[0].min = 0.5; must be < max (0.4)"},
      {R"({"sweep": {"axes": [{"path": "plant.fork.mass_kg", "factor_min": 1, "factor_max": 1}]}})",
       "sweep.axes[0].factor_min = 1; must be < factor_max"},
      {R"({"sweep": {"axes": [{"path": "plant.fork.mass_kg", "values": []}]}})", "sweep.axes[0].values: is empty"},
      {R"({"sweep": {"axes": [{"path": "plant.fork.mass_kg", "min": 0.2, "max": 0.4}]}})", "count >= 2"},
      {R"({"sweep": {"mode": "monte_carlo", "cases": 0, "axes": [{"path": "plant.fork.mass_kg", "min": 0.2, "max": 0.4}]}})",
       "sweep.cases = 0"},
  };
  for (const auto& [json, named] : cases) {
    std::string what = "no error";
    try {
      Resolve(json);
    } catch (const config::InputError& e) {
      what = e.what();
    }
    EXPECT_NE(what.find(named), std::string::npos) << json << "\n" << what;
  }
}

}  // namespace
}  // namespace dctsync::optimize::sweep
