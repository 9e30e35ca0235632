// Held-out validation: a scenario keeps its own controller settings under the tuned leaves, the
// baseline against itself shows no change, and the criteria read the numbers they state.

#include "optimize/tuning/validation.hpp"

#include <gtest/gtest.h>

#include <map>

#include "optimize/tuning/default_design_vector.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize {
namespace {

config::Config Resolve(const std::optional<std::string>& scenario, const std::vector<std::string>& sets) {
  return config::ResolveConfig({scenario, std::nullopt, sets}, sim::BuiltinScenarioPatch).config;
}

DesignVector DefaultVector(config::Config& base) {
  base.controller.transport.derive_from_model = false;
  return DesignVector(DefaultDesignVariables(base), base, "tune.variables");
}

TEST(HeldOutValidation, TunedLeavesKeepEachScenariosOwnControllerSettings) {
  config::Config base = Resolve(std::nullopt, {});
  const DesignVector vector = DefaultVector(base);
  std::vector<double> x = vector.start();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 0.5 * (vector.variables()[i].lower + vector.variables()[i].upper);
  for (const char* name : {"prediction", "sample_time_half", "detent_none", "cold_negative_slip"}) {
    const config::Config own = Resolve(name, {});
    const config::Config tuned = WithTunedLeaves(vector, own, x);
    EXPECT_EQ(tuned.controller.sample_time_s, own.controller.sample_time_s) << name;
    EXPECT_EQ(tuned.controller.observer.prediction_for_detent, own.controller.observer.prediction_for_detent) << name;
    EXPECT_EQ(config::WriteJson(tuned.controller.observer), config::WriteJson(own.controller.observer)) << name;
    EXPECT_EQ(config::WriteJson(tuned.scenario), config::WriteJson(own.scenario)) << name;
    EXPECT_EQ(config::WriteJson(tuned.plant), config::WriteJson(own.plant)) << name;
    EXPECT_EQ(vector.Read(tuned), x) << name;  // every tuned leaf applied
  }
}

TEST(HeldOutValidation, TheBaselineAgainstItselfChangesNothing) {
  config::Config base = Resolve(std::nullopt, {});
  base.tune.validation_draws = 2;
  base.tune.scenarios = {};
  const DesignVector vector = DefaultVector(base);
  std::vector<TuningCase> cases = {{"normal", Resolve("normal", {}), false, {}}};
  for (auto& c : DrawnCases(base, DrawStream::kValidation, 2, "validation_")) cases.push_back(std::move(c));
  const auto r = RunValidation(cases, vector, vector.start(), base.tune.weights, {}, {}, 2);
  ASSERT_EQ(r.cases.size(), 3u);
  for (const auto& c : r.cases) {
    EXPECT_EQ(c.baseline.score.objective, c.tuned.score.objective) << c.name;
    EXPECT_EQ(EngagementGrade(c.baseline.score), EngagementGrade(c.tuned.score)) << c.name;
  }
  EXPECT_TRUE(r.regressions.empty());
  EXPECT_EQ(r.baseline_mean_objective, r.tuned_mean_objective);
  // Figures: `normal` and the worst other case, each with both traces of figs. 5.1/5.2.
  ASSERT_EQ(r.figures.size(), 2u);
  EXPECT_EQ(r.figures[0].case_name, "normal");
  EXPECT_EQ(r.figures[0].baseline.values, r.figures[0].tuned.values);
  EXPECT_EQ(r.figures[0].baseline.columns.size(), 7u);
  EXPECT_GT(r.figures[0].baseline.values[0].size(), 500u);  // 1.2 s at 2 ms
}

CaseOutcome Outcome(bool engaged, bool clean, double objective) {
  CaseOutcome o;
  o.score.run_ok = true;
  o.score.all_engaged = engaged;
  o.score.all_engaged_cleanly = engaged && clean;
  o.score.objective = objective;
  return o;
}

std::map<std::string, bool> Verdicts(const ValidationResult& v) {
  std::map<std::string, bool> out;
  for (const auto& c : ValidationCriteria(v, 6.0, 45.0)) out[c.name] = c.pass;
  return out;
}

// A case that ends between the baseline's and a slower tuned controller's second engagement is a
// lost case; run again for longer it engages, as late as a direct run of the longer case says.
TEST(HeldOutValidation, ALostEngagementIsRerunLongerToTellLateFromNever) {
  config::Config base = Resolve(std::nullopt, {});
  const DesignVector vector = DefaultVector(base);
  std::vector<double> slow = vector.start();  // the slowest engaging ramp: every gear engages later
  for (std::size_t i = 0; i < slow.size(); ++i)
    if (vector.variables()[i].path == "controller.state_machine.ramp_rate_m_per_s") slow[i] = vector.variables()[i].lower;
  const config::Config normal = Resolve("normal", {});
  const auto last_engaged_at_s = [](const config::Config& c) {
    return sim::closed_loop::RunClosedLoop(c).engagements.back().engaged_at_s;
  };
  const double baseline_s = last_engaged_at_s(normal);
  const double tuned_s = last_engaged_at_s(WithTunedLeaves(vector, normal, slow));
  ASSERT_GT(tuned_s, baseline_s + 2e-3);
  TuningCase short_case{"short_normal", normal, false, {}};
  short_case.config.scenario.duration_s = 0.5 * (baseline_s + tuned_s);
  const auto r = RunValidation({short_case}, vector, slow, base.tune.weights, {}, {}, 2);
  ASSERT_EQ(r.regressions, std::vector<std::string>{"short_normal"});
  ASSERT_EQ(r.lost_reruns.size(), 1u);
  const LostCaseRerun& rerun = r.lost_reruns[0];
  EXPECT_EQ(rerun.name, "short_normal");
  EXPECT_DOUBLE_EQ(rerun.duration_s, short_case.config.scenario.duration_s + kLostCaseExtension_s);
  EXPECT_TRUE(rerun.all_engaged);
  ASSERT_TRUE(rerun.after_end_s.has_value());
  EXPECT_NEAR(*rerun.after_end_s, tuned_s - short_case.config.scenario.duration_s, 1e-9);
  // The baseline against itself loses nothing, so nothing is rerun.
  EXPECT_TRUE(RunValidation({short_case}, vector, vector.start(), base.tune.weights, {}, {}, 2).lost_reruns.empty());
}

TEST(HeldOutValidation, CriteriaFollowTheirDefinitions) {
  ValidationResult v;
  v.cases.push_back({"normal", false, {}, Outcome(true, true, 2.0), Outcome(true, true, 1.5)});
  for (int k = 0; k < 20; ++k)  // 19 of 20 draws clean: exactly 95 %
    v.cases.push_back({"validation_" + std::to_string(k), true, {}, Outcome(true, true, 2.0), Outcome(true, k > 0, 1.5)});
  v.baseline_mean_objective = 2.0;
  v.tuned_mean_objective = 1.6;  // exactly 20 % better
  v.tuned_aggregate.min_gain_margin_dB = 6.0;
  v.tuned_aggregate.min_phase_margin_deg = 45.0;
  auto verdict = Verdicts(v);
  for (const auto& [name, pass] : verdict) EXPECT_TRUE(pass) << name;
  v.tuned_mean_objective = 1.61;
  v.cases[3].tuned.score.all_engaged_cleanly = false;  // 18 of 20
  v.cases[0].tuned = Outcome(false, false, 9.0);       // loses a gear the baseline engages
  v.tuned_aggregate.worst_sleeve_speed_at_end_stop_m_per_s = 0.5;
  v.baseline_aggregate.worst_sleeve_speed_at_end_stop_m_per_s = 0.4;
  v.tuned_aggregate.min_phase_margin_deg = 44.9;
  verdict = Verdicts(v);
  EXPECT_FALSE(verdict.at("mean_objective_20_pct_better"));
  EXPECT_FALSE(verdict.at("clean_in_95_pct_of_draws"));
  EXPECT_FALSE(verdict.at("engages_where_baseline_engages"));
  EXPECT_FALSE(verdict.at("clean_in_every_builtin_scenario"));
  EXPECT_FALSE(verdict.at("no_worse.worst_sleeve_speed_at_end_stop_m_per_s"));
  EXPECT_TRUE(verdict.at("no_worse.worst_sync_time_s"));
  EXPECT_FALSE(verdict.at("margins"));
}

}  // namespace
}  // namespace dctsync::optimize
