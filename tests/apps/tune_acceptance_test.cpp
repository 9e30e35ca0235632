// Issue 5's acceptance, run as a user would: the default `dctsync tune` on the default tuning set
// beats the thesis baseline by at least 20% on the objective, is no worse on any of the four
// worst-case metrics, engages every gear and keeps every margin. (Release only: the sanitizer pass
// of scripts/test.sh excludes TuneAcceptance, it would take ten times as long there.)

#include <gtest/gtest.h>

#include <limits>

#include <nlohmann/json.hpp>

#include "tests/apps/run_dctsync.hpp"

namespace dctsync::testing {
namespace {

double OrInfinity(const nlohmann::json& v) {
  return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
}

TEST(TuneAcceptance, DefaultTuneBeatsTheThesisBaseline) {
  const std::string out = MakeTempFolder("dctsync_tune_default");
  const auto run = RunDctsync({"tune", "--out", out});
  ASSERT_EQ(run.status, 0) << run.err;
  const auto tune = nlohmann::json::parse(ReadText(out + "/tune.json"));
  const double baseline = tune["baseline"]["objective"], tuned = tune["tuned"]["objective"];
  EXPECT_LE(tuned, 0.8 * baseline) << "baseline " << baseline << ", tuned " << tuned;
  const auto& b = tune["baseline"]["aggregate"];
  const auto& t = tune["tuned"]["aggregate"];
  EXPECT_TRUE(t["all_engaged"].get<bool>());
  for (const char* metric : {"worst_sync_time_s", "worst_engagement_time_s", "worst_sleeve_speed_at_sync_m_per_s",
                             "worst_sleeve_speed_at_end_stop_m_per_s"})
    EXPECT_LE(OrInfinity(t[metric]), OrInfinity(b[metric])) << metric;
  EXPECT_GE(t["min_gain_margin_dB"].get<double>(), 6.0);
  EXPECT_GE(t["min_phase_margin_deg"].get<double>(), 45.0);
}

}  // namespace
}  // namespace dctsync::testing
