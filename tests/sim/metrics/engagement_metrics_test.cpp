// The engagement-metrics rule on hand-made event logs: every figure worked out from the events.

#include "sim/metrics/engagement_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dctsync::sim::metrics {
namespace {

using plant::PlantEvent;
using plant::PlantEventKind;

PlantEvent Event(PlantEventKind kind, double t_s, int side, double velocity = 0.0, double slip = 0.0,
                 double value = 0.0, int flank = 0, double detail = 0.0) {
  PlantEvent e{kind, t_s, side, side * 3e-3, velocity, slip, value};
  e.flank = flank;
  e.detail = detail;
  return e;
}

// A positive engagement that clashes: offset −1 mm drawn at release, a first touch on the − flank
// 0.4 mm deep at 0.3 m/s and 2 rad/s, a retreat behind the tips at 0.2 m/s (a bounce), a touch of the
// tip land, two teeth ratcheted, the mesh with 1.5 of its 6 rad/s imposed by the flank, 300 N peak sync
// force, 150 N tooth force peak, the lock at 6 rad/s after 0.02 J dissipated, three end-stop impacts.
std::vector<PlantEvent> ClashingPositive() {
  return {Event(PlantEventKind::kSyncArrival, 0.15, 1, 0.05, 250.0),
          Event(PlantEventKind::kSynchronized, 0.40, 1, 0.0, 0.0, 300.0),
          Event(PlantEventKind::kToothOffsetDrawn, 0.40, 1, 0.0, 0.0, -1e-3),
          Event(PlantEventKind::kToothTouch, 0.41, 1, 0.3, 2.0, 0.01, -1, 0.4e-3),
          Event(PlantEventKind::kToothRetreat, 0.412, 1, -0.2, 4.0, 120.0),
          Event(PlantEventKind::kToothTouch, 0.42, 1, 0.2, 5.0, 0.02, 0, 0.0),
          Event(PlantEventKind::kToothRatchet, 0.421, 1, 0.0, 5.0),
          Event(PlantEventKind::kToothRatchet, 0.422, 1, 0.0, 5.0),
          Event(PlantEventKind::kTeethMeshed, 0.425, 1, 0.1, 6.0, 150.0, 1, 1.5),
          Event(PlantEventKind::kGearLocked, 0.425, 1, 0.1, 6.0, -0.018, 0, 0.02),
          Event(PlantEventKind::kEndStopImpact, 0.44, 1, 0.45),
          Event(PlantEventKind::kEndStopImpact, 0.441, 1, 0.1),
          Event(PlantEventKind::kEndStopImpact, 0.4415, 1, 0.02),
          // The other side's events and events after the window are not this engagement's.
          Event(PlantEventKind::kToothTouch, 0.45, -1, -0.3, 2.0, 0.9, 1, 0.1e-3),
          Event(PlantEventKind::kEndStopImpact, 0.8, 1, 0.9)};
}

EngagementWindow PositiveWindow() {
  EngagementWindow w;
  w.gear = Gear::kPositive;
  w.requested_at_s = w.from_s = 0.1;
  w.until_s = 0.7;
  return w;
}

TEST(EngagementMetrics, ClashingEngagementFromItsEvents) {
  const auto m = Summarize(ClashingPositive(), {PositiveWindow()}, CleanEngagementParams{})[0];
  EXPECT_TRUE(m.engaged);
  EXPECT_TRUE(m.blocked);
  EXPECT_DOUBLE_EQ(m.sync_time_s(), 0.25);
  EXPECT_DOUBLE_EQ(m.engagement_time_s(), 0.325);
  EXPECT_DOUBLE_EQ(m.sleeve_speed_at_sync_m_per_s, 0.05);
  EXPECT_DOUBLE_EQ(m.peak_sync_force_N, 300.0);
  EXPECT_EQ(m.chamfer_contacts, 2);
  EXPECT_DOUBLE_EQ(m.max_throw_back_speed_m_per_s, 0.2);  // the retreat's speed
  EXPECT_DOUBLE_EQ(m.peak_chamfer_force_N, 150.0);
  EXPECT_DOUBLE_EQ(m.tooth_offset_at_release_m, -1e-3);
  EXPECT_EQ(m.teeth_ratcheted, 2);
  EXPECT_EQ(m.bounces, 1);
  EXPECT_DOUBLE_EQ(m.first_touch_depth_m, 0.4e-3);
  EXPECT_EQ(m.first_touch_flank, -1);
  EXPECT_DOUBLE_EQ(m.first_touch_slip_rad_per_s, 2.0);
  EXPECT_DOUBLE_EQ(m.first_touch_sleeve_speed_m_per_s, 0.3);
  EXPECT_DOUBLE_EQ(m.indexing_slip_rad_per_s, 1.5);
  EXPECT_DOUBLE_EQ(m.slip_at_mesh_rad_per_s, 4.5);
  EXPECT_DOUBLE_EQ(m.tooth_energy_dissipated_J, 0.02);
  EXPECT_DOUBLE_EQ(m.second_force_peak_ratio, 0.5);
  EXPECT_DOUBLE_EQ(m.slip_at_lock_rad_per_s, 6.0);
  EXPECT_DOUBLE_EQ(m.lock_impulse_N_m_s, -0.018);
  EXPECT_DOUBLE_EQ(m.sleeve_speed_at_end_stop_m_per_s, 0.45);
  EXPECT_EQ(m.end_stop_bounces, 2);
  EXPECT_FALSE(m.engaged_cleanly);
  // Every exceeded tolerance is named with its value and its config field.
  EXPECT_NE(m.unclean_reason.find("|slip at lock| 6 rad/s > simulation.clean_engagement.max_slip_at_lock_rad_per_s = 3 rad/s"),
            std::string::npos) << m.unclean_reason;
  EXPECT_NE(m.unclean_reason.find("2 teeth ratcheted"), std::string::npos) << m.unclean_reason;
  EXPECT_NE(m.unclean_reason.find("1 bounce behind the tooth tips"), std::string::npos) << m.unclean_reason;
  EXPECT_NE(m.unclean_reason.find("second force peak ratio 0.5 > simulation.clean_engagement.max_second_force_peak_ratio"),
            std::string::npos) << m.unclean_reason;
}

TEST(EngagementMetrics, LooserTolerancesLeaveOnlyTheToothFaults) {
  CleanEngagementParams loose;
  loose.max_slip_at_lock_rad_per_s = 6.0;
  loose.max_second_force_peak_ratio = 0.5;
  const auto m = Summarize(ClashingPositive(), {PositiveWindow()}, loose)[0];
  EXPECT_FALSE(m.engaged_cleanly);
  EXPECT_EQ(m.unclean_reason, "2 teeth ratcheted; 1 bounce behind the tooth tips");
  // Without the retreat and the ratchets the same engagement is clean: a touch that indexes is normal.
  std::vector<PlantEvent> events;
  for (const PlantEvent& e : ClashingPositive())
    if (e.kind != PlantEventKind::kToothRetreat && e.kind != PlantEventKind::kToothRatchet) events.push_back(e);
  const auto clean = Summarize(events, {PositiveWindow()}, loose)[0];
  EXPECT_TRUE(clean.engaged_cleanly) << clean.unclean_reason;
  EXPECT_TRUE(clean.unclean_reason.empty());
}

TEST(EngagementMetrics, AGearThatNeverLocksIsNotClean) {
  std::vector<PlantEvent> events = ClashingPositive();
  events.resize(4);  // arrival, synchronized, the draw, one touch
  const auto m = Summarize(events, {PositiveWindow()}, CleanEngagementParams{})[0];
  EXPECT_FALSE(m.engaged);
  EXPECT_FALSE(m.engaged_cleanly);
  EXPECT_EQ(m.unclean_reason, "not engaged");
  EXPECT_TRUE(std::isnan(m.slip_at_lock_rad_per_s));
  EXPECT_TRUE(std::isnan(m.engagement_time_s()));
}

TEST(EngagementMetrics, PassingWithoutBlockingHasNoForceRatio) {
  const std::vector<PlantEvent> events = {Event(PlantEventKind::kSyncPassed, 0.15, 1, 0.05, 10.0),
                                          Event(PlantEventKind::kGearLocked, 0.16, 1, 0.05, 10.0, -0.03)};
  const auto m = Summarize(events, {PositiveWindow()}, CleanEngagementParams{})[0];
  EXPECT_TRUE(m.engaged);
  EXPECT_FALSE(m.blocked);
  EXPECT_DOUBLE_EQ(m.sync_time_s(), 0.0);  // nothing to synchronize
  EXPECT_TRUE(std::isnan(m.second_force_peak_ratio));
  EXPECT_EQ(m.chamfer_contacts, 0);
}

TEST(EngagementMetrics, ArrivalWindowsSplitAtTheOtherSide) {
  const auto windows = ArrivalWindows(ClashingPositive());
  ASSERT_EQ(windows.size(), 1u);  // the negative side has no arrival
  EXPECT_EQ(windows[0].gear, Gear::kPositive);
  EXPECT_DOUBLE_EQ(windows[0].from_s, 0.15);
  EXPECT_TRUE(std::isnan(windows[0].requested_at_s));
  std::vector<PlantEvent> both = ClashingPositive();
  both.push_back(Event(PlantEventKind::kSyncArrival, 0.9, -1, -0.05, -120.0));
  both.push_back(Event(PlantEventKind::kSyncArrival, 0.95, -1, -0.05, -100.0));
  const auto two = ArrivalWindows(both);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(two[0].until_s, 0.9);
  EXPECT_DOUBLE_EQ(two[1].from_s, 0.9);
  // The impact at 0.8 s falls in the first window but after three others: one more bounce.
  EXPECT_EQ(Summarize(both, two, CleanEngagementParams{})[0].end_stop_bounces, 3);
}

TEST(EngagementMetrics, RequestWindowsFollowTheSchedule) {
  ScenarioParams scenario;
  scenario.gear_requests = {{0.1, Gear::kPositive}, {0.5, Gear::kNeutral}, {0.7, Gear::kNegative}};
  const auto windows = RequestWindows(scenario);
  ASSERT_EQ(windows.size(), 2u);
  EXPECT_DOUBLE_EQ(windows[0].until_s, 0.5);
  EXPECT_EQ(windows[1].gear, Gear::kNegative);
  EXPECT_DOUBLE_EQ(windows[1].requested_at_s, 0.7);
  EXPECT_TRUE(std::isinf(windows[1].until_s));
}

}  // namespace
}  // namespace dctsync::sim::metrics
