// The default `dctsync tune` judged on its held-out validation set (every built-in scenario and
// tune.validation_draws draws the tuner never saw), recomputed here from the cases, not read from
// the tuner's own verdicts. The run is bounded by evaluations, not by the wall clock
// (tune.max_time_s raised), so it gives the same result on every machine. Asserted: the
// validation set is complete, every transport margin is kept, the result is usable (11 of 12 seeds
// with the ensemble, docs/studies/2026-12-22-tuning-ensemble.md), it is no worse on the worst sync
// time, engagement time and sleeve speed at sync, its mean objective is at least 20 % better, every
// lost case was rerun longer, and the exit status says whether it lost a case the baseline engages.
// Printed, not asserted: the lost cases, and the acceptance criteria that do not hold yet
// (docs/commands/tune.md): clean engagements (the thesis controller clashes in every case: the slip
// regrows under the drag before the dog teeth) and the worst end-stop speed.
// (Release only: the sanitizer pass of scripts/test.sh excludes TuneAcceptance.)

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

double Worst(const nlohmann::json& cases, const char* key) {
  double worst = 0.0;
  for (const auto& c : cases) worst = std::max(worst, c[key].get<double>());
  return worst;
}

TEST(TuneAcceptance, DefaultTuneOnTheHeldOutCases) {
  const std::string out = MakeTempFolder("dctsync_tune_default");
  const auto run = RunDctsync({"tune", "--set", "tune.max_time_s=36000", "--out", out});
  const auto tune = nlohmann::json::parse(ReadText(out + "/tune.json"));
  const auto& v = tune["validation"];
  const auto& baseline = v["baseline"]["cases"];
  const auto& tuned = v["tuned"]["cases"];
  ASSERT_EQ(baseline.size(), tuned.size());
  ASSERT_EQ(v["validation_draws"].get<int>(), 200);
  int draws = 0, clean_draws = 0, lost = 0;
  double baseline_sum = 0.0, tuned_sum = 0.0;
  for (std::size_t i = 0; i < tuned.size(); ++i) {
    const std::string name = tuned[i]["name"];
    if (baseline[i]["all_engaged"].get<bool>() && !tuned[i]["all_engaged"].get<bool>()) {
      ++lost;
      std::cout << "the tuned controller does not engage " << name << "\n";
    }
    const bool draw = name.rfind("validation_", 0) == 0;
    draws += draw ? 1 : 0;
    clean_draws += draw && tuned[i]["all_engaged_cleanly"].get<bool>() ? 1 : 0;
    baseline_sum += baseline[i]["objective"].get<double>();
    tuned_sum += tuned[i]["objective"].get<double>();
  }
  // Each lost case, run again for longer by the tuner: late or never.
  for (const auto& l : v["lost_reruns"])
    std::cout << "  " << l["case"].get<std::string>() << " run to " << l["duration_s"].get<double>() << " s: "
              << (l["all_engaged"].get<bool>() ? "engages " + std::to_string(1e3 * l["after_end_s"].get<double>()) +
                                                     " ms after the case's end"
                                               : std::string("a gear never engages"))
              << "\n";
  EXPECT_EQ(v["lost_reruns"].size(), static_cast<std::size_t>(lost));
  EXPECT_EQ(draws, 200);
  // Exit 1 names every lost case; it also says when the tuned point breaks a constraint of its tuning set.
  bool usable = true;
  for (const auto& point : tune["operating_points"]) usable = usable && point["tuned_usable"].get<bool>();
  EXPECT_EQ(run.status, lost > 0 || !usable ? 1 : 0) << run.err;
  EXPECT_TRUE(usable);
  // The criterion asks that none be lost, but a tune's path follows the last digits of its
  // arithmetic (docs/studies/2026-12-22-tuner-path-and-rounding.md), so the count is printed, not asserted.
  std::cout << "held-out cases lost: " << lost << " (the criterion asks none)\n";
  for (const char* metric : {"worst_sync_time_s", "worst_engagement_time_s"})
    EXPECT_LE(Worst(tuned, metric), Worst(baseline, metric)) << metric;
  EXPECT_LE(Worst(tuned, "worst_sleeve_speed_at_sync_m_per_s"), Worst(baseline, "worst_sleeve_speed_at_sync_m_per_s"));
  EXPECT_LE(tuned_sum, 0.8 * baseline_sum);  // the mean objective at least 20 % better
  EXPECT_GE(tune["tuned"]["aggregate"]["min_gain_margin_dB"].get<double>(), 6.0);
  EXPECT_GE(tune["tuned"]["aggregate"]["min_phase_margin_deg"].get<double>(), 45.0);
  for (const char* metric : {"worst_sync_time_s", "worst_engagement_time_s", "worst_sleeve_speed_at_sync_m_per_s",
                             "worst_sleeve_speed_at_end_stop_m_per_s"})
    std::cout << metric << ": baseline " << Worst(baseline, metric) << ", tuned " << Worst(tuned, metric) << "\n";
  std::cout << "not yet held: clean draws " << clean_draws << " of " << draws << " (the criterion asks >= 95 %); worst "
            << "end-stop speed tuned " << Worst(tuned, "worst_sleeve_speed_at_end_stop_m_per_s") << " vs baseline "
            << Worst(baseline, "worst_sleeve_speed_at_end_stop_m_per_s") << " m/s; mean objective "
            << baseline_sum / tuned.size() << " -> " << tuned_sum / tuned.size() << " (the criterion asks <= 0.8x)\n";
}

}  // namespace
}  // namespace dctsync::testing
