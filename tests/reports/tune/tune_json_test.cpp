// tune.json: the docs/formats.md fields at the top level, every operating point in full, null for
// non-finite numbers, and nothing but the *wall_s fields depending on timing.

#include "reports/tune/tune_json.hpp"

#include <gtest/gtest.h>

#include <map>

#include <stdexcept>

#include "tests/reports/tune/tune_result_fixture.hpp"

namespace dctsync::reports {
namespace {

using config::Json;

// Removes every field whose name ends in "wall_s", at any depth.
Json WithoutTimings(Json j) {
  if (j.is_object()) {
    Json out = Json::object();
    for (auto& [key, value] : j.items())
      if (!(key.size() >= 6 && key.compare(key.size() - 6, 6, "wall_s") == 0)) out[key] = WithoutTimings(value);
    return out;
  }
  if (j.is_array())
    for (auto& item : j) item = WithoutTimings(item);
  return j;
}

TEST(TuneJson, CarriesTheContractFieldsOfTheFirstPoint) {
  const config::Config base = testing::FixtureBase();
  const Json j = TuneJson(testing::FixtureResult({{3.125e-3, 60.0}, {5e-3, 10.0}}), base);
  EXPECT_EQ(j.at("dctsync_version"), DCTSYNC_VERSION);
  EXPECT_EQ(j.at("config"), config::WriteJson(base));
  EXPECT_EQ(j.at("solver"), "nlopt:LN_BOBYQA");
  EXPECT_EQ(j.at("status"), "converged_xtol");
  EXPECT_EQ(j.at("evaluations"), 42);
  EXPECT_EQ(j.at("seed"), base.seed);
  EXPECT_DOUBLE_EQ(j.at("wall_s").get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(j.at("baseline").at("objective").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j.at("tuned").at("objective").get<double>(), 1.5);
  EXPECT_EQ(j.at("tuned").at("parameters"),
            Json({{"controller.sync.f_max_N", 200.0}, {"controller.transport.before_sync.K_N_per_m", 1500.0}}));
  for (const char* side : {"baseline", "tuned"})
    for (const char* name : {"all_engaged", "worst_sync_time_s", "worst_engagement_time_s",
                             "worst_sleeve_speed_at_sync_m_per_s", "worst_sleeve_speed_at_end_stop_m_per_s",
                             "mean_engagement_time_s", "min_gain_margin_dB", "min_phase_margin_deg"})
      EXPECT_TRUE(j.at(side).at("aggregate").contains(name)) << side << " " << name;
  EXPECT_DOUBLE_EQ(j.at("tuned").at("aggregate").at("worst_sleeve_speed_at_end_stop_m_per_s").get<double>(), 0.30);
  ASSERT_EQ(j.at("operating_points").size(), 2u);
  EXPECT_DOUBLE_EQ(j.at("operating_points")[1].at("sample_time_s").get<double>(), 5e-3);
  EXPECT_DOUBLE_EQ(j.at("operating_points")[1].at("oil_temperature_C").get<double>(), 10.0);
}

TEST(TuneJson, NonFiniteNumbersAreNull) {
  const Json j = TuneJson(testing::FixtureResult(), testing::FixtureBase());
  EXPECT_TRUE(j.at("baseline").at("aggregate").at("min_gain_margin_dB").is_null());
  EXPECT_DOUBLE_EQ(j.at("tuned").at("aggregate").at("min_gain_margin_dB").get<double>(), 8.0);
  const Json& point = j.at("operating_points")[0];
  EXPECT_TRUE(point.at("history")[1].at("objective").is_null());
  EXPECT_TRUE(point.at("history")[1].at("max_violation").is_null());
  EXPECT_TRUE(point.at("history")[1].at("failed").get<bool>());
  EXPECT_TRUE(point.at("sync_time_bounds")[1].at("sync_time_s").is_null());
  EXPECT_TRUE(point.at("baseline").at("margins")[2].at("gain_margin_dB").is_null());
  const std::string text = j.dump();
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("Infinity"), std::string::npos);
}

TEST(TuneJson, EachPointHasItsRunInFull) {
  const Json point = TuneJson(testing::FixtureResult(), testing::FixtureBase()).at("operating_points")[0];
  EXPECT_EQ(point.at("operating_point")[0], "controller.sample_time_s=0.003125");
  EXPECT_TRUE(point.at("tuned_usable").get<bool>());
  const Json& s = point.at("summary");
  EXPECT_EQ(s.at("evaluations"), 5);
  EXPECT_EQ(s.at("failed_evaluations"), 1);
  EXPECT_EQ(s.at("best_start"), 0);
  EXPECT_EQ(s.at("starts")[0].at("budget"), 300);
  EXPECT_EQ(s.at("starts")[0].at("x"), Json({200.0, 1500.0}));

  const Json& v = point.at("variables")[1];
  EXPECT_EQ(v.at("path"), "controller.transport.before_sync.K_N_per_m");
  EXPECT_DOUBLE_EQ(v.at("lower").get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(v.at("upper").get<double>(), 5000.0);
  EXPECT_DOUBLE_EQ(v.at("scale").get<double>(), 500.0);
  EXPECT_DOUBLE_EQ(v.at("baseline").get<double>(), 1000.0);
  EXPECT_DOUBLE_EQ(v.at("tuned").get<double>(), 1500.0);
  EXPECT_EQ(point.at("constraints")[1],
            Json({{"name", "phase_margin_before_sync"}, {"baseline", -5.0}, {"tuned", 0.25}}));

  const Json& cases = point.at("tuned").at("cases");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0].at("status"), "ok");
  EXPECT_DOUBLE_EQ(cases[0].at("objective").get<double>(), 1.25);
  EXPECT_FALSE(cases[0].contains("draw"));
  const auto set = optimize::UncertaintySet(sim::PlantParams{}, 0.5, 1.5);
  const auto drawn = optimize::Draw(set, 7, optimize::DrawStream::kTuning, 0);
  ASSERT_EQ(cases[1].at("draw").size(), set.size());
  for (std::size_t i = 0; i < set.size(); ++i)
    EXPECT_DOUBLE_EQ(cases[1].at("draw").at(set[i].path).get<double>(), drawn.values[i]) << set[i].path;
  ASSERT_EQ(point.at("uncertainty_set").size(), set.size());
  EXPECT_EQ(point.at("uncertainty_set")[0].at("path"), "scenario.truth.factors.actuator_delay");
  EXPECT_DOUBLE_EQ(point.at("tuned").at("margins")[0].at("K_N_per_m").get<double>(), 1500.0);
  EXPECT_DOUBLE_EQ(point.at("baseline").at("margins")[3].at("phase_margin_deg").get<double>(), 53.0);

  const Json& bound = point.at("sync_time_bounds")[0];
  EXPECT_EQ(bound.at("case"), "normal");
  EXPECT_EQ(bound.at("gear"), "negative");
  EXPECT_DOUBLE_EQ(bound.at("min_sync_time_s").get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(bound.at("ratio").get<double>(), 2.5);

  ASSERT_EQ(point.at("history").size(), 5u);
  EXPECT_DOUBLE_EQ(point.at("history")[4].at("best_objective").get<double>(), 1.5);
  ASSERT_EQ(point.at("line_scan").size(), 4u);
  EXPECT_EQ(point.at("line_scan")[3], Json({{"t", 1.5}, {"objective", 1.9}, {"max_violation", 0.3}}));
  const Json& pareto = point.at("pareto")[1];
  EXPECT_DOUBLE_EQ(pareto.at("end_stop_speed_cap_m_per_s").get<double>(), 0.2);
  EXPECT_FALSE(pareto.at("feasible").get<bool>());
  EXPECT_DOUBLE_EQ(pareto.at("worst_sleeve_speed_at_end_stop_m_per_s").get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(pareto.at("mean_engagement_time_s").get<double>(), 0.45);
  EXPECT_DOUBLE_EQ(pareto.at("parameters").at("controller.transport.before_sync.K_N_per_m").get<double>(), 1400.0);
}

TEST(TuneJson, TunedConfigLoadsBackAsTheTunedController) {
  const Json point = TuneJson(testing::FixtureResult(), testing::FixtureBase()).at("operating_points")[0];
  config::Config loaded;
  config::SourceMap sources;
  config::ReadJson(point.at("tuned_config"), loaded, "", "tune.json", sources);
  EXPECT_FALSE(loaded.controller.transport.derive_from_model);
  EXPECT_DOUBLE_EQ(loaded.controller.transport.before_sync.K_N_per_m, 1500.0);
  EXPECT_DOUBLE_EQ(loaded.controller.sync.f_max_N, 200.0);
  // Only the leaves the design vector sets (and derive_from_model, since it sets a transport
  // gain): k_s,hi differs in the tuned configuration but is not a variable, so it is not there,
  // and merged with --config the file leaves a scenario's own controller settings alone.
  EXPECT_DOUBLE_EQ(loaded.controller.sync.k_s_hi_N_per_s, config::Config{}.controller.sync.k_s_hi_N_per_s);
  const Json expected = {{"controller",
                          {{"sync", {{"f_max_N", 200.0}}},
                           {"transport", {{"before_sync", {{"K_N_per_m", 1500.0}}}, {"derive_from_model", false}}}}}};
  EXPECT_EQ(point.at("tuned_config"), expected);
}

TEST(TuneJson, ValidationBlockHasBothSidesTheCriteriaAndTheFigures) {
  const Json tune = TuneJson(testing::FixtureResult(), testing::FixtureBase());
  const Json& v = tune.at("validation");
  EXPECT_EQ(v, tune.at("operating_points")[0].at("validation"));
  for (const char* side : {"baseline", "tuned"}) {
    ASSERT_EQ(v.at(side).at("cases").size(), 2u) << side;
    EXPECT_TRUE(v.at(side).contains("aggregate")) << side;
  }
  EXPECT_DOUBLE_EQ(v.at("tuned").at("mean_objective").get<double>(), 6.6);
  EXPECT_FALSE(v.at("tuned").at("cases")[1].at("all_engaged").get<bool>());
  EXPECT_EQ(v.at("tuned").at("cases")[0].at("unclean_reason"), "positive: slip at lock 7 rad/s > 2 rad/s");
  EXPECT_EQ(v.at("regressions"), Json({"normal", "validation_1"}));
  EXPECT_EQ(v.at("validation_draws"), 1);
  EXPECT_TRUE(v.at("draws").contains("validation_1"));
  // The fixture's tuned controller loses the draw and is unclean in `normal`: those criteria fail.
  std::map<std::string, bool> verdict;
  for (const auto& c : v.at("criteria")) verdict[c.at("name")] = c.at("pass").get<bool>();
  EXPECT_FALSE(verdict.at("engages_where_baseline_engages"));
  EXPECT_FALSE(verdict.at("clean_in_every_builtin_scenario"));
  EXPECT_FALSE(verdict.at("clean_in_95_pct_of_draws"));
  EXPECT_FALSE(verdict.at("mean_objective_20_pct_better"));
  EXPECT_TRUE(verdict.at("no_worse.worst_sleeve_speed_at_end_stop_m_per_s"));
  ASSERT_EQ(v.at("figures").size(), 1u);
  EXPECT_EQ(v.at("figures")[0].at("tuned").at("sync_force_N"), Json({0.0, 300.0, 0.0}));
}

TEST(TuneJson, OnlyTheWallSFieldsDependOnTiming) {
  optimize::TuneResult a = testing::FixtureResult(), b = a;
  b.wall_s = 99.0;
  b.points[0].summary.wall_s = 77.0;
  for (auto& c : b.points[0].tuned.cases) c.result.wall_s = 55.0;
  const Json ja = TuneJson(a, testing::FixtureBase()), jb = TuneJson(b, testing::FixtureBase());
  EXPECT_NE(ja, jb);
  EXPECT_EQ(WithoutTimings(ja), WithoutTimings(jb));
}

TEST(TuneJson, RejectsAResultWithoutOperatingPoints) {
  EXPECT_THROW(TuneJson(optimize::TuneResult{}, testing::FixtureBase()), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::reports
