// Aggregation over the tuning set: mean, worst, CVaR by hand, and honest worst-case metrics.

#include "optimize/tuning/aggregate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

namespace dctsync::optimize {
namespace {

TEST(AggregateValues, MeanWorstAndCvarByHand) {
  const std::vector<double> v = {1.0, 4.0, 2.0, 8.0, 5.0};
  EXPECT_DOUBLE_EQ(AggregateValues(v, sim::Aggregation::kMean, 0.8), 4.0);
  EXPECT_DOUBLE_EQ(AggregateValues(v, sim::Aggregation::kWorst, 0.8), 8.0);
  // CVaR at 0.8 of 5 values: the worst ceil(0.2·5) = 1 value.
  EXPECT_DOUBLE_EQ(AggregateValues(v, sim::Aggregation::kCvar, 0.8), 8.0);
  // At 0.5: the worst ceil(2.5) = 3 values: (8 + 5 + 4)/3.
  EXPECT_DOUBLE_EQ(AggregateValues(v, sim::Aggregation::kCvar, 0.5), 17.0 / 3.0);
  // At level 0 CVaR is the mean.
  EXPECT_DOUBLE_EQ(AggregateValues(v, sim::Aggregation::kCvar, 0.0), 4.0);
  EXPECT_DOUBLE_EQ(AggregateValues({}, sim::Aggregation::kMean, 0.8), 0.0);
}

CensoredEngagement Engagement(bool engaged, double t_eng, double t_sync, double v_sync, double v_end) {
  CensoredEngagement e;
  e.engaged = engaged;
  e.synchronized = true;
  e.engagement_time_s = t_eng;
  e.sync_time_s = t_sync;
  e.sleeve_speed_at_sync_m_per_s = v_sync;
  e.sleeve_speed_at_end_stop_m_per_s = v_end;
  return e;
}

// A stable loop with K = 1 N/m and the given margins (a margin not found: nullopt).
sim::StateLoopMargins Margins(const std::string& state, std::optional<double> gain_margin_dB, double phase_margin_deg) {
  sim::StateLoopMargins m;
  m.state = state;
  m.K_N_per_m = 1.0;
  m.stable = true;
  m.gain_margin_dB = gain_margin_dB;
  m.phase_margin_deg = phase_margin_deg;
  return m;
}

TEST(Aggregate, WorstCasesOverEveryEngagementAndInfinityForAMissingOne) {
  CaseScore a{true, true, 1.0, {Engagement(true, 0.3, 0.2, 0.05, 0.3), Engagement(true, 0.25, 0.15, 0.08, 0.2)}, false, "positive: not clean"};
  CaseScore b{true, false, 9.0, {Engagement(false, 0.6, 0.4, 0.02, 0.0)}, false, "positive: not engaged"};
  const sim::StateLoopMargins m1 = Margins("before_sync", 9.0, 50.0);
  const sim::StateLoopMargins m2 = Margins("engaging", std::nullopt, 47.0);
  const AggregateMetrics all = Aggregate({a}, {m1, m2});
  EXPECT_TRUE(all.all_engaged);
  EXPECT_DOUBLE_EQ(all.worst_engagement_time_s, 0.3);
  EXPECT_DOUBLE_EQ(all.worst_sync_time_s, 0.2);
  EXPECT_DOUBLE_EQ(all.worst_sleeve_speed_at_sync_m_per_s, 0.08);
  EXPECT_DOUBLE_EQ(all.worst_sleeve_speed_at_end_stop_m_per_s, 0.3);
  EXPECT_DOUBLE_EQ(all.mean_engagement_time_s, 0.275);
  EXPECT_DOUBLE_EQ(all.min_gain_margin_dB, 9.0);  // the engaging loop has no phase crossover
  EXPECT_DOUBLE_EQ(all.min_phase_margin_deg, 47.0);
  const AggregateMetrics with_missing = Aggregate({a, b}, {m1});
  EXPECT_FALSE(with_missing.all_engaged);
  EXPECT_TRUE(std::isinf(with_missing.worst_engagement_time_s));
  EXPECT_TRUE(std::isinf(with_missing.mean_engagement_time_s));
  EXPECT_DOUBLE_EQ(with_missing.censored_worst_engagement_time_s, 0.6);
  EXPECT_NEAR(with_missing.censored_mean_engagement_time_s, (0.3 + 0.25 + 0.6) / 3.0, 1e-15);
}

}  // namespace
}  // namespace dctsync::optimize
