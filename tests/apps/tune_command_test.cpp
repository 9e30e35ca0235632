// `dctsync tune`, run as a user would: bad input exits 2 before any work, every back end writes
// the gain tables, the same seed gives the same result on 1 and 2 threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "optimize/tuning/tune_run.hpp"
#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

// A small, fast tuning set: the normal scenario and one Monte Carlo draw, a screening pool of 4
// draws; 3 validation draws.
std::vector<std::string> Small(std::vector<std::string> args) {
  for (const char* s : {"tune.scenarios=[\"normal\"]", "tune.monte_carlo_draws=1", "tune.screening_draws=4",
                        "tune.line_scan_points=3", "tune.validation_draws=3", "tune.ensemble=2",
                        "tune.selection_draws=3"}) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

struct BadInput {
  std::vector<std::string> args;
  std::string named;  // what the message must name
};

TEST(TuneCommand, BadInputExitsTwoNamingTheFieldAndWritesNothing) {
  const std::vector<BadInput> cases = {
      {{"--set", "tune.variables=[{\"path\":\"controller.sync.f_maxx_N\",\"lower\":100,\"upper\":300}]"},
       "tune.variables[0].path"},
      {{"--set", "tune.variables=[{\"path\":\"controller.sync.f_max_N\",\"lower\":300,\"upper\":100}]"},
       "tune.variables[0].lower"},
      {{"--set", "tune.variables=[{\"path\":\"controller.sync.f_max_N\",\"lower\":200,\"upper\":300}]"},
       "outside [200, 300]"},
      {{"--solver", "nlopt:LN_BOBYQAA"}, "tune.solver"},
      {{"--max-evals", "0"}, "tune.max_evaluations"},
      {{"--set", "tune.scenarios=[\"nromal\"]"}, "nromal"},
      {{"--set", "tune.schedule.sample_times_s=[-0.001]"}, "tune.schedule.sample_times_s"},
  };
  for (const auto& c : cases) {
    const std::string out = MakeTempFolder("dctsync_tune_bad");
    std::vector<std::string> args = {"tune", "--out", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto run = RunDctsync(args);
    EXPECT_EQ(run.status, 2) << c.named << ": " << run.err;
    EXPECT_NE(run.err.find(c.named), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out + "/tune.json")) << c.named;
    EXPECT_FALSE(std::filesystem::exists(out + "/gain_table.csv")) << c.named;
  }
}

nlohmann::json WithoutTimings(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [key, value] : j.items())
      if (key.size() < 6 || key.substr(key.size() - 6) != "wall_s") out[key] = WithoutTimings(value);
    return out;
  }
  if (j.is_array())
    for (auto& v : j) v = WithoutTimings(v);
  return j;
}

TEST(TuneCommand, EveryBackEndFinishesAndWritesTheGainTables) {
  for (const char* solver : {"nlopt:LN_BOBYQA", "nlopt:GN_ISRES", "ipopt"}) {
    const std::string out = MakeTempFolder("dctsync_tune");
    const auto run = RunDctsync(Small({"tune", "--solver", solver, "--max-evals", "30", "--out", out}));
    ASSERT_TRUE(run.status == 0 || run.status == 1) << solver << ": " << run.err;
    const auto tune = nlohmann::json::parse(ReadText(out + "/tune.json"));
    EXPECT_EQ(tune["solver"], solver);
    for (const char* key : {"status", "evaluations", "seed", "wall_s", "baseline", "tuned", "config"})
      EXPECT_TRUE(tune.contains(key)) << solver << " " << key;
    for (const char* key : {"all_engaged", "worst_sync_time_s", "worst_engagement_time_s",
                            "worst_sleeve_speed_at_sync_m_per_s", "worst_sleeve_speed_at_end_stop_m_per_s",
                            "mean_engagement_time_s", "min_gain_margin_dB", "min_phase_margin_deg"})
      EXPECT_TRUE(tune["tuned"]["aggregate"].contains(key)) << solver << " " << key;
    EXPECT_TRUE(tune["tuned"]["parameters"].contains("controller.sync.f_max_N"));
    // The budget, and per tune of the ensemble its baseline, tuned point and line scan.
    EXPECT_LE(tune["evaluations"].get<int>(), 30 + 2 * 10) << solver;
    const std::string csv = ReadText(out + "/gain_table.csv");
    EXPECT_NE(csv.find("before_sync.K_N_per_m.baseline"), std::string::npos);
    EXPECT_NE(ReadText(out + "/gain_table.md").find("f_max"), std::string::npos);
    EXPECT_TRUE(nlohmann::json::parse(ReadText(out + "/gain_table.json")).contains("points"));
    EXPECT_NE(ReadText(out + "/gain_table.h").find("static const dctsync_gain_point dctsync_gain_points[1]"),
              std::string::npos);
    EXPECT_EQ(tune["validation"]["tuned"]["cases"].size(), tune["validation"]["baseline"]["cases"].size());
    EXPECT_EQ(tune["validation"]["validation_draws"], 3);
  }
}

// The leaves of a JSON document as "a.b.c" paths.
void Leaves(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (!j.is_object()) {
    out.push_back(prefix);
    return;
  }
  for (auto& [key, value] : j.items()) Leaves(value, prefix.empty() ? key : prefix + "." + key, out);
}

TEST(TuneCommand, TunedConfigSetsOnlyTheTunedLeavesAndKeepsEachScenariosSettings) {
  const std::string out = MakeTempFolder("dctsync_tune_leaves");
  const auto run = RunDctsync(Small({"tune", "--max-evals", "30", "--out", out}));
  ASSERT_TRUE(run.status == 0 || run.status == 1) << run.err;
  const auto tune = nlohmann::json::parse(ReadText(out + "/tune.json"));
  const auto tuned_config = nlohmann::json::parse(ReadText(out + "/tuned_config.json"));
  EXPECT_EQ(tuned_config, tune["operating_points"][0]["tuned_config"]);
  std::vector<std::string> leaves;
  Leaves(tuned_config, "", leaves);
  std::set<std::string> allowed = {"controller.transport.derive_from_model"};
  for (const auto& v : tune["operating_points"][0]["variables"]) allowed.insert(v["path"].get<std::string>());
  EXPECT_EQ(std::set<std::string>(leaves.begin(), leaves.end()), allowed);
  // With the tuned file, `prediction` still predicts (5.6): it differs from `normal` with it.
  std::vector<nlohmann::json> metrics;
  for (const char* scenario : {"normal", "prediction"}) {
    const std::string sim_out = MakeTempFolder("dctsync_tune_leaves_sim");
    const auto sim = RunDctsync({"simulate", "--scenario", scenario, "--config", out + "/tuned_config.json", "--out", sim_out});
    ASSERT_TRUE(sim.status == 0 || sim.status == 1) << scenario << ": " << sim.err;
    auto m = nlohmann::json::parse(ReadText(sim_out + "/metrics.json"));
    EXPECT_TRUE(m["config"]["controller"]["observer"]["prediction_for_detent"].get<bool>() ==
                (std::string(scenario) == "prediction"));
    metrics.push_back(m["engagements"]);
  }
  EXPECT_NE(metrics[0], metrics[1]);
}

// The tuning set grows by the screened draws that joined it, each a tuning-stream draw after the
// tuning set's own, named among the round's regressions, and the final evaluation runs them all.
TEST(TuneCommand, CaseGenerationAddsScreenedTuningDrawsToTheTuningSet) {
  const std::string out = MakeTempFolder("dctsync_tune_generation");
  const auto run = RunDctsync(Small({"tune", "--max-evals", "60", "--set", "tune.cases_added_per_round=2", "--out", out}));
  ASSERT_TRUE(run.status == 0 || run.status == 1) << run.err;
  const auto tune = nlohmann::json::parse(ReadText(out + "/tune.json"));
  const auto& point = tune["operating_points"][0];
  const auto& rounds = point["generation"];
  ASSERT_GE(rounds.size(), 1u);
  ASSERT_LE(rounds.size(), tune["config"]["tune"]["generation_rounds"].get<std::size_t>() + 1);  // after the first solve
  EXPECT_EQ(rounds[0]["tuning_cases"], 2);
  std::set<std::string> added;
  for (std::size_t k = 0; k < rounds.size(); ++k) {
    const auto& g = rounds[k];
    EXPECT_LE(g["added"].size(), 2u);
    const auto& regressions = g["regressions"];
    for (const auto& name : g["added"]) {
      EXPECT_NE(std::find(regressions.begin(), regressions.end(), name), regressions.end()) << name;
      const std::string text = name.get<std::string>();
      ASSERT_EQ(text.rfind("monte_carlo_", 0), 0u) << text;
      const int index = std::stoi(text.substr(12));
      EXPECT_GE(index, 2);  // draw 1 is the tuning set's own
      EXPECT_LE(index, 5);  // tune.screening_draws = 4 after it
      EXPECT_TRUE(added.insert(text).second) << text << " added twice";
    }
    if (k + 1 < rounds.size()) EXPECT_EQ(rounds[k + 1]["tuning_cases"], g["tuning_cases"].get<int>() + g["added"].size());
    else EXPECT_TRUE(g["added"].empty());
  }
  std::set<std::string> final_cases;
  for (const auto& c : point["tuned"]["cases"]) final_cases.insert(c["name"].get<std::string>());
  EXPECT_EQ(final_cases.size(), 2 + added.size());
  for (const auto& name : added) EXPECT_TRUE(final_cases.count(name)) << name;
}

TEST(TuneCommand, SameSeedSameResultOnOneAndTwoThreads) {
  std::vector<nlohmann::json> results;
  for (const char* threads : {"tune.threads=1", "tune.threads=2"}) {
    const std::string out = MakeTempFolder("dctsync_tune_threads");
    const auto run =
        RunDctsync(Small({"tune", "--max-evals", "40", "--seed", "17", "--set", threads, "--out", out}));
    ASSERT_TRUE(run.status == 0 || run.status == 1) << run.err;
    auto j = WithoutTimings(nlohmann::json::parse(ReadText(out + "/tune.json")));
    j["config"]["tune"].erase("threads");  // the one input that differs
    results.push_back(j);
  }
  EXPECT_EQ(results[0]["seed"], 17);
  EXPECT_EQ(results[0], results[1]) << results[0].dump().substr(0, 400);
}

// The ensemble: tune.ensemble tunes, the first from `seed` itself, the others from their own seeds;
// exactly one kept, and none of the others is better by the rule; the report is the kept one's.
TEST(TuneCommand, TheEnsembleKeepsTheTuneThatDoesBestOnTheSelectionDraws) {
  const std::string out = MakeTempFolder("dctsync_tune_ensemble");
  std::vector<std::string> args = Small({"tune", "--max-evals", "45", "--seed", "5", "--out", out});
  args.insert(args.end(), {"--set", "tune.ensemble=3"});  // after Small's own ensemble
  const auto run = RunDctsync(args);
  ASSERT_TRUE(run.status == 0 || run.status == 1) << run.err;
  const auto tune = nlohmann::json::parse(ReadText(out + "/tune.json"));
  const auto& point = tune["operating_points"][0];
  const auto& members = point["ensemble"];
  ASSERT_EQ(members.size(), 3u);
  EXPECT_EQ(members[0]["seed"], 5);
  std::set<std::uint64_t> seeds;
  int kept = -1, spent = 0;
  for (int i = 0; i < 3; ++i) {
    const auto& m = members[static_cast<std::size_t>(i)];
    seeds.insert(m["seed"].get<std::uint64_t>());
    spent += m["evaluations"].get<int>();
    EXPECT_LE(m["selection_lost"].get<int>(), 3);  // of tune.selection_draws = 3
    if (m["chosen"].get<bool>()) {
      EXPECT_EQ(kept, -1) << "two tunes kept";
      kept = i;
    }
  }
  EXPECT_EQ(seeds.size(), 3u);
  ASSERT_GE(kept, 0);
  auto as_member = [](const nlohmann::json& m) {
    optimize::EnsembleMember e;
    e.usable = m["usable"].get<bool>();
    e.selection_lost = m["selection_lost"].get<int>();
    e.selection_mean_objective = m["selection_mean_objective"].get<double>();
    return e;
  };
  const auto chosen = as_member(members[static_cast<std::size_t>(kept)]);
  for (int i = 0; i < 3; ++i) {
    if (i == kept) continue;
    const auto other = as_member(members[static_cast<std::size_t>(i)]);
    EXPECT_FALSE(optimize::BetterEnsembleMember(other, chosen)) << "tune " << i << " is better than the kept " << kept;
    if (i < kept) {
      EXPECT_TRUE(optimize::BetterEnsembleMember(chosen, other));  // a tie keeps the earlier one
    }
  }
  EXPECT_EQ(point["tuned_usable"], members[static_cast<std::size_t>(kept)]["usable"]);
  EXPECT_DOUBLE_EQ(point["tuned"]["objective"].get<double>(), members[static_cast<std::size_t>(kept)]["tuning_objective"].get<double>());
  EXPECT_EQ(tune["evaluations"].get<int>(), spent);
  // The held-out validation is the one of `seed`, whichever tune is kept.
  EXPECT_EQ(point["validation"]["validation_draws"], 3);
}

}  // namespace
}  // namespace dctsync::testing
