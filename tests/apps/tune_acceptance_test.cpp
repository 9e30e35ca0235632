// Issue 12's acceptance, run as a user would: the default `dctsync tune` generalises. On the
// held-out validation set (every built-in scenario and tune.validation_draws draws the tuner never
// saw) the tuned controller engages every case the baseline engages, cleanly in every built-in
// scenario and in at least 95 % of the draws, is no worse on the worst sync time, engagement time
// and both sleeve speeds, at least 20 % better on the mean objective, and keeps every transport
// margin. Recomputed here from the cases, not read from the tuner's own verdicts. (Release only:
// the sanitizer pass of scripts/test.sh excludes TuneAcceptance, it would take ten times as long.)

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

double Worst(const nlohmann::json& cases, const char* key) {
  double worst = 0.0;
  for (const auto& c : cases) worst = std::max(worst, c[key].get<double>());
  return worst;
}

TEST(TuneAcceptance, DefaultTuneGeneralisesToTheHeldOutCases) {
  const std::string out = MakeTempFolder("dctsync_tune_default");
  const auto run = RunDctsync({"tune", "--out", out});
  const auto tune = nlohmann::json::parse(ReadText(out + "/tune.json"));
  EXPECT_EQ(run.status, 0) << run.err;
  const auto& v = tune["validation"];
  const auto& baseline = v["baseline"]["cases"];
  const auto& tuned = v["tuned"]["cases"];
  ASSERT_EQ(baseline.size(), tuned.size());
  ASSERT_EQ(v["validation_draws"].get<int>(), 200);
  int draws = 0, clean_draws = 0;
  double baseline_sum = 0.0, tuned_sum = 0.0;
  for (std::size_t i = 0; i < tuned.size(); ++i) {
    const std::string name = tuned[i]["name"];
    if (baseline[i]["all_engaged"].get<bool>()) {
      EXPECT_TRUE(tuned[i]["all_engaged"].get<bool>()) << name;
    }
    const bool draw = name.rfind("validation_", 0) == 0;
    if (draw) {
      ++draws;
      clean_draws += tuned[i]["all_engaged_cleanly"].get<bool>() ? 1 : 0;
    } else {
      EXPECT_TRUE(tuned[i]["all_engaged_cleanly"].get<bool>()) << name << ": " << tuned[i]["unclean_reason"];
    }
    baseline_sum += baseline[i]["objective"].get<double>();
    tuned_sum += tuned[i]["objective"].get<double>();
  }
  EXPECT_EQ(draws, 200);
  EXPECT_GE(clean_draws, 190) << "of " << draws;
  for (const char* metric : {"worst_sync_time_s", "worst_engagement_time_s", "worst_sleeve_speed_at_sync_m_per_s",
                             "worst_sleeve_speed_at_end_stop_m_per_s"})
    EXPECT_LE(Worst(tuned, metric), Worst(baseline, metric)) << metric;
  EXPECT_LE(tuned_sum, 0.8 * baseline_sum) << "mean objective baseline " << baseline_sum / tuned.size() << ", tuned "
                                           << tuned_sum / tuned.size();
  EXPECT_GE(tune["tuned"]["aggregate"]["min_gain_margin_dB"].get<double>(), 6.0);
  EXPECT_GE(tune["tuned"]["aggregate"]["min_phase_margin_deg"].get<double>(), 45.0);
}

}  // namespace
}  // namespace dctsync::testing
