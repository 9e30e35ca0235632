// The per-case objective: censoring of what did not happen and the weighted terms, by hand.

#include "optimize/tuning/case_score.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dctsync::optimize {
namespace {

using sim::closed_loop::ClosedLoopResult;
using sim::closed_loop::EngagementMetrics;

EngagementMetrics Engaged(sim::Gear gear, double request_s, double sync_start_s, double sync_end_s, double engaged_s) {
  EngagementMetrics e;
  e.gear = gear;
  e.requested_at_s = request_s;
  e.sync_start_s = sync_start_s;
  e.sync_end_s = sync_end_s;
  e.engaged = std::isfinite(engaged_s);
  e.engaged_at_s = engaged_s;
  e.sleeve_speed_at_sync_m_per_s = 0.05;
  e.sleeve_speed_at_end_stop_m_per_s = e.engaged ? -0.2 : NAN;
  return e;
}

ClosedLoopResult TwoGears(bool second_engages) {
  ClosedLoopResult r;
  r.status = sim::closed_loop::RunStatus::kOk;
  r.end_time_s = 1.2;
  r.engagements = {Engaged(sim::Gear::kPositive, 0.1, 0.15, 0.39, 0.5),
                   Engaged(sim::Gear::kNegative, 0.7, 0.75, second_engages ? 0.9 : NAN, second_engages ? 1.0 : NAN)};
  return r;
}

TEST(CaseScore, CensorsWhatDidNotHappenAtTheEndOfItsInterval) {
  const auto c = CensorEngagements(TwoGears(false), 1.2, 5.0e-3);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].engagement_time_s, 0.4, 1e-12);
  EXPECT_NEAR(c[0].sync_time_s, 0.24, 1e-12);
  EXPECT_DOUBLE_EQ(c[0].sleeve_speed_at_end_stop_m_per_s, 0.2);  // magnitude
  EXPECT_FALSE(c[1].engaged);
  EXPECT_FALSE(c[1].synchronized);
  EXPECT_NEAR(c[1].engagement_time_s, 0.5, 1e-12);  // request at 0.7 s, run ends at 1.2 s
  EXPECT_NEAR(c[1].sync_time_s, 0.45, 1e-12);       // from the sync start at 0.75 s
  EXPECT_DOUBLE_EQ(c[1].sleeve_speed_at_end_stop_m_per_s, 0.0);
  EXPECT_DOUBLE_EQ(c[0].work_left, 0.0);
  EXPECT_DOUBLE_EQ(c[1].work_left, 1.0);  // the run did not record what was left: all of it
}

TEST(CaseScore, WorkLeftIsTheMeanOfSlipAndTravelLeft) {
  ClosedLoopResult r = TwoGears(false);
  auto& e = r.engagements[1];
  e.slip_at_request_rad_per_s = 200.0;
  e.slip_left_rad_per_s = 50.0;    // a quarter of the slip is left
  e.sleeve_travel_left_m = 2.5e-3;  // half of the way to l_dogg,end = 5 mm
  EXPECT_DOUBLE_EQ(CensorEngagements(r, 1.2, 5.0e-3)[1].work_left, 0.5 * (0.25 + 0.5));
  // Nearly engaged: the penalty nearly vanishes, so engaging just in time is no jump.
  e.slip_left_rad_per_s = 0.0;
  e.sleeve_travel_left_m = 1.0e-6;
  EXPECT_NEAR(CensorEngagements(r, 1.2, 5.0e-3)[1].work_left, 1.0e-4, 1e-12);
}

TEST(CaseScore, WeightedTermsAveragedOverEngagementsPlusPenalties) {
  config::Config config;
  config.scenario.duration_s = 1.2;
  sim::TuneWeights w;
  w.engagement_time = 1.0;
  w.sync_time = 0.5;
  w.sleeve_speed_at_sync = 0.5;
  w.sleeve_speed_at_end_stop = 1.0;
  w.not_engaged_penalty = 10.0;
  // First gear: 0.4/0.4 + 0.5·0.24/0.24 + 0.5·0.05/0.1 + 1·0.2/0.4 = 1 + 0.5 + 0.25 + 0.5 = 2.25.
  // Second (engaged, 0.3 s, sync 0.15 s): 0.75 + 0.3125 + 0.25 + 0.5 = 1.8125.
  const CaseScore both = ScoreCase(TwoGears(true), config, w);
  EXPECT_TRUE(both.all_engaged);
  EXPECT_NEAR(both.objective, (2.25 + 1.8125) / 2.0, 1e-12);
  // Second not engaged, nothing known of what was left: 0.5/0.4 + 0.5·0.45/0.24 + 0.25 + 0 + 10·1,
  // and the saturated clash of its three metrics at weight 1.
  const CaseScore missed = ScoreCase(TwoGears(false), config, w);
  EXPECT_FALSE(missed.all_engaged);
  EXPECT_NEAR(missed.objective, (2.25 + 1.25 + 0.9375 + 0.25 + 10.0 + 3.0 * ScoreReferences::kClashSaturation) / 2.0,
              1e-12);
  // A run that stalled adds the penalty once more.
  ClosedLoopResult stalled = TwoGears(true);
  stalled.status = sim::closed_loop::RunStatus::kStalled;
  EXPECT_NEAR(ScoreCase(stalled, config, w).objective, both.objective + 10.0, 1e-12);
}

TEST(CaseScore, ClashPenaltyGradesTheExcessOverEachToleranceAndSaturates) {
  sim::CleanEngagementParams clean;  // 3 rad/s, 1/3; no tooth fault
  sim::TuneWeights w;
  w.slip_at_lock_excess = 1.0;
  w.tooth_fault_excess = 2.0;
  w.second_force_peak_excess = 0.5;
  const double c = ScoreReferences::kClashSaturation;
  const auto saturating = [c](double units) { return c * std::tanh(units / c); };
  CensoredEngagement e;
  e.engaged = true;
  e.slip_at_lock_rad_per_s = 3.0;
  e.tooth_faults = 0.0;
  e.second_force_peak_ratio = 1.0 / 3.0;
  EXPECT_DOUBLE_EQ(ClashPenalty(e, clean, w), 0.0);  // on every tolerance: clean, no penalty
  // Units of excess by hand: (8 − 3)/5 = 1, two tooth faults = 2, (1 − 1/3)/(1/3) = 2.
  e.slip_at_lock_rad_per_s = 8.0;
  e.tooth_faults = 2.0;
  e.second_force_peak_ratio = 1.0;
  EXPECT_NEAR(ClashPenalty(e, clean, w), saturating(1.0) + 2.0 * saturating(2.0) + 0.5 * saturating(2.0), 1e-12);
  // Near the tolerance it is the plain excess: 0.001 units, 0.001.
  EXPECT_NEAR(saturating(1e-3), 1e-3, 1e-9);
  // Graded: a little less clash, a little less penalty.
  const double more = ClashPenalty(e, clean, w);
  e.tooth_faults = 1.0;
  EXPECT_LT(ClashPenalty(e, clean, w), more);
  // A hard clash (20 units of each) stays below what a gear that did not engage pays.
  e.slip_at_lock_rad_per_s = 103.0;
  e.tooth_faults = 20.0;
  e.second_force_peak_ratio = 7.0;
  const double worst = ClashPenalty(e, clean, w);
  e.engaged = false;
  EXPECT_DOUBLE_EQ(ClashPenalty(e, clean, w), (1.0 + 2.0 + 0.5) * c);
  EXPECT_LT(worst, ClashPenalty(e, clean, w));
}

TEST(CaseScore, TheObjectiveCarriesTheClashOfEachEngagement) {
  config::Config config;
  config.scenario.duration_s = 1.2;
  sim::TuneWeights w;
  const double c = ScoreReferences::kClashSaturation;
  ClosedLoopResult clean = TwoGears(true);
  ClosedLoopResult clashing = clean;
  clashing.engagements[0].teeth_ratcheted = 2;  // 3 tooth faults: 3 units of excess
  clashing.engagements[0].bounces = 1;
  clashing.engagements[1].slip_at_lock_rad_per_s = -13.0;       // 2 units, the sign does not matter
  const double a = ScoreCase(clean, config, w).objective, b = ScoreCase(clashing, config, w).objective;
  const double faults = w.tooth_fault_excess * c * std::tanh(3.0 / c);
  EXPECT_NEAR(b - a, (faults + w.slip_at_lock_excess * c * std::tanh(2.0 / c)) / 2.0, 1e-12);
  // The slip tolerance is the configuration's: loosened past the clash, its penalty is gone; a tooth
  // fault has no tolerance (clean means none).
  config.simulation.clean_engagement.max_slip_at_lock_rad_per_s = 20.0;
  EXPECT_NEAR(ScoreCase(clashing, config, w).objective, a + faults / 2.0, 1e-12);
}

}  // namespace
}  // namespace dctsync::optimize
