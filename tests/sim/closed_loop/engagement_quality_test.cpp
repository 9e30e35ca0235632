// Engagement quality in closed loop: the input shaft's momentum through the dogging zone and the
// lock, initial conditions that do not move with the controller, clash detection, step convergence
// of the new metrics, and every chapter-5 gear engaged.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

#include "sim/analysis/tooth_offsets.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim::closed_loop {
namespace {

config::Config ScenarioConfig(const std::string& name, const std::vector<std::string>& sets = {}) {
  config::ConfigRequest request;
  request.scenario_name = name;
  request.sets = sets;
  return config::ResolveConfig(request, BuiltinScenarioPatch).config;
}

ClosedLoopResult Traced(const config::Config& config) {
  ClosedLoopOptions options;
  options.record_trace = true;
  return RunClosedLoop(config, options);
}

// J_i·Δω_i = ∫(sync + drag + dogging) dt + Δimpact_impulse from t = 0 to every trace row before the
// first lock, chamfer touches included (trapezoidal rule on a 2 µs trace; the impulses are jumps).
void ExpectMomentumBalanceUntilTheLock(const std::string& scenario) {
  SCOPED_TRACE(scenario);
  const config::Config config = ScenarioConfig(scenario, {"simulation.trace_interval_s=2e-6"});
  const ClosedLoopResult r = Traced(config);
  ASSERT_EQ(r.status, RunStatus::kOk) << r.message;
  ASSERT_TRUE(r.engagements.at(0).engaged);
  const plant::TraceRecorder& t = *r.trace;
  const double j = plant::TruePlantParams(config).shafts.input_inertia_kg_m2;
  const double lock_s = r.engagements[0].engaged_at_s;
  double integral = 0.0, worst = 0.0, dogging_seen = 0.0, scale = 0.0;
  auto torque = [&t](std::size_t i) {
    return t.Value(i, "sync_torque_Nm") + t.Value(i, "drag_torque_Nm") + t.Value(i, "dogging_torque_Nm");
  };
  for (std::size_t i = 1; i < t.rows() && t.Value(i, "t_s") < lock_s; ++i) {
    integral += 0.5 * (torque(i - 1) + torque(i)) * (t.Value(i, "t_s") - t.Value(i - 1, "t_s"));
    const double momentum = j * (t.Value(i, "input_speed_rad_per_s") - t.Value(0, "input_speed_rad_per_s"));
    const double impulses = t.Value(i, "impact_impulse_N_m_s") - t.Value(0, "impact_impulse_N_m_s");
    worst = std::max(worst, std::abs(momentum - integral - impulses));
    scale = std::max(scale, std::abs(momentum));
    dogging_seen = std::max(dogging_seen, std::abs(t.Value(i, "dogging_torque_Nm")));
  }
  EXPECT_GT(r.engagements[0].chamfer_contacts, 0);  // the window does include the dogging zone
  EXPECT_GT(dogging_seen, 0.0);
  EXPECT_LT(worst, 1e-3 * scale);
}

TEST(EngagementQuality, InputShaftMomentumBalancesThroughTheDoggingZone) {
  ExpectMomentumBalanceUntilTheLock("normal");
  ExpectMomentumBalanceUntilTheLock("cold_positive_slip");
}

TEST(EngagementQuality, TheLockImpulseTakesTheResidualSlip) {
  const config::Config config = ScenarioConfig("normal");
  const ClosedLoopResult r = RunClosedLoop(config);
  const double j = config.plant.shafts.input_inertia_kg_m2;
  for (const EngagementMetrics& e : r.engagements) {
    ASSERT_TRUE(e.engaged);
    EXPECT_NEAR(e.lock_impulse_N_m_s, -j * e.slip_at_lock_rad_per_s, 1e-12);
  }
}

TEST(EngagementQuality, ScenarioInitialConditionDoesNotMoveWithTheController) {
  const config::Config thesis = ScenarioConfig("cold_positive_slip");
  const config::Config slow = ScenarioConfig(
      "cold_positive_slip", {"controller.transport.derive_from_model=false", "controller.transport.before_sync.K_N_per_m=3000"});
  const ClosedLoopResult a = Traced(thesis), b = Traced(slow);
  EXPECT_EQ(a.trace->Value(0, "input_speed_rad_per_s"), b.trace->Value(0, "input_speed_rad_per_s"));
  // The slower controller meets more drag loss before the sleeve arrives: the slip it synchronizes differs.
  ASSERT_TRUE(std::isfinite(b.engagements.at(0).sync_start_s));
  EXPECT_GT(b.engagements[0].sync_start_s, a.engagements.at(0).sync_start_s + 0.01);
  EXPECT_GT(std::abs(b.engagements[0].slip_at_sync_start_rad_per_s - a.engagements[0].slip_at_sync_start_rad_per_s), 1.0);
}

TEST(EngagementQuality, SlipAtSyncStartOptionIsSolvedAgainstTheThesisController) {
  // The option fixes ω_i(0) so that the *thesis* controller meets the slip at l_synch; a candidate
  // starts from the same ω_i(0) whatever its gains.
  for (double slip : {30.0, -30.0}) {
    const std::string set = "scenario.slip_at_sync_start_rad_per_s=" + std::to_string(slip);
    const config::Config thesis = ScenarioConfig("cold_positive_slip", {set});
    const ClosedLoopResult r = RunClosedLoop(thesis);
    EXPECT_NEAR(r.engagements.at(0).slip_at_sync_start_rad_per_s, slip, 1e-3);
    const config::Config other = ScenarioConfig(
        "cold_positive_slip", {set, "controller.transport.derive_from_model=false",
                               "controller.transport.before_sync.K_N_per_m=3000"});
    EXPECT_EQ(InitialSlipForSlipAtSyncStart(thesis), InitialSlipForSlipAtSyncStart(other));
  }
}

TEST(EngagementQuality, TheStoredColdInitialSlipsGiveThirtyRadPerSecondUnderTheThesisController) {
  for (const auto& [name, slip] : {std::pair{"cold_positive_slip", 30.0}, std::pair{"cold_negative_slip", -30.0}}) {
    const ClosedLoopResult r = RunClosedLoop(ScenarioConfig(name));
    ASSERT_FALSE(r.engagements.empty()) << name;
    EXPECT_TRUE(r.engagements[0].blocked) << name;
    // The scenario stores ω_i(0) to 0.01 rad/s; the drag changes the slip on the way by > 10 rad/s.
    EXPECT_NEAR(r.engagements[0].slip_at_sync_start_rad_per_s, slip, 0.02) << name;
    EXPECT_GT(std::abs(r.engagements[0].slip_at_request_rad_per_s - std::abs(slip)), 10.0) << name;
  }
}

TEST(EngagementQuality, AnEarlyReleaseClashesAndSaysWhy) {
  const ClosedLoopResult r = RunClosedLoop(ScenarioConfig("normal", {"controller.sync.omega_end_rad_per_s=28"}));
  bool clash_seen = false;
  for (const EngagementMetrics& e : r.engagements) {
    if (!e.engaged || e.engaged_cleanly) continue;
    clash_seen = true;
    EXPECT_FALSE(e.unclean_reason.empty());
    EXPECT_NE(e.unclean_reason.find("simulation.clean_engagement."), std::string::npos) << e.unclean_reason;
  }
  EXPECT_TRUE(clash_seen);
}

// Without drag the slip stays zero from the release to the first touch, so the sleeve tooth comes
// straight in at its drawn offset y₀: it touches nothing iff |y₀| < c/2 (a share c/p of the offsets),
// the tip land iff |y₀| > c/2 + w (a share f/p), else the flank on y₀'s side at the depth
// h − (|y₀| − c/2)/tan α below the tips, so that the depth is uniform over the roof.
TEST(EngagementQuality, AtZeroSlipTheFirstTouchFollowsTheToothGeometry) {
  const config::Config config = ScenarioConfig(
      "normal", {"plant.shafts.drag.static_torque_N_m=0", "plant.shafts.drag.viscous_coefficient_N_m_s=0",
                 "plant.shafts.drag.churning_coefficient=0"});
  const DogTeethParams& g = config.plant.sleeve.dog_teeth;
  const double p = g.pitch_m(), c = g.backlash_m, h = g.roof_length_m(), edge = 0.5 * c + g.chamfer_width_m();
  const double tan_alpha = std::tan(g.chamfer_angle_from_axial_deg * M_PI / 180.0);
  constexpr int kOffsets = 256;
  const ToothOffsetStudy study = RunToothOffsets(config, kOffsets);
  ASSERT_TRUE(study.all_runs_ok) << study.failed;
  const ToothOffsetGear& positive = study.per_gear.at(0);
  ASSERT_EQ(positive.gear, Gear::kPositive);
  int untouched = 0, on_land = 0;
  std::vector<double> depths;
  for (int i = 0; i < kOffsets; ++i) {
    const EngagementMetrics& e = positive.runs[i];
    const double y0 = ((i + 0.5) / kOffsets - 0.5) * p;
    SCOPED_TRACE("y0 = " + std::to_string(y0));
    EXPECT_NEAR(e.tooth_offset_at_release_m, y0, 1e-15);
    if (std::abs(y0) < 0.5 * c) {
      ++untouched;
      EXPECT_EQ(e.chamfer_contacts, 0);
      continue;
    }
    ASSERT_TRUE(e.touched);
    EXPECT_NEAR(e.first_touch_slip_rad_per_s, 0.0, 1e-6);
    if (std::abs(y0) > edge) {
      ++on_land;
      EXPECT_EQ(e.first_touch_flank, 0);
      EXPECT_NEAR(e.first_touch_depth_m, 0.0, 1e-12);
      continue;
    }
    EXPECT_EQ(e.first_touch_flank, y0 > 0.0 ? 1 : -1);
    const double depth = h - (std::abs(y0) - 0.5 * c) / tan_alpha;
    EXPECT_NEAR(e.first_touch_depth_m, depth, 1e-9);
    depths.push_back(e.first_touch_depth_m / h);
  }
  EXPECT_LE(std::abs(untouched - kOffsets * c / p), 1.0);
  EXPECT_LE(std::abs(on_land - kOffsets * g.tip_flat_m / p), 2.0);
  // Kolmogorov–Smirnov against the uniform law on the roof (5 % critical value 1.36/√n).
  std::sort(depths.begin(), depths.end());
  double ks = 0.0;
  for (std::size_t k = 0; k < depths.size(); ++k)
    ks = std::max({ks, std::abs(depths[k] - static_cast<double>(k) / depths.size()),
                   std::abs(depths[k] - static_cast<double>(k + 1) / depths.size())});
  EXPECT_LT(ks, 1.36 / std::sqrt(static_cast<double>(depths.size())));
}

TEST(EngagementQuality, HalvingTheStepKeepsTheQualityMetrics) {
  for (const char* scenario : {"normal", "cold_positive_slip"}) {
    SCOPED_TRACE(scenario);
    const ClosedLoopResult coarse = RunClosedLoop(ScenarioConfig(scenario));
    const double half_step_s = config::Config{}.simulation.max_step_s / 2.0;
    const ClosedLoopResult fine =
        RunClosedLoop(ScenarioConfig(scenario, {"simulation.max_step_s=" + std::to_string(half_step_s)}));
    ASSERT_EQ(coarse.engagements.size(), fine.engagements.size());
    for (std::size_t i = 0; i < fine.engagements.size(); ++i) {
      const EngagementMetrics &a = coarse.engagements[i], &b = fine.engagements[i];
      ASSERT_EQ(a.engaged, b.engaged);
      auto near = [](double x, double y) { return std::abs(x - y) <= 2e-3 * std::abs(y) + 1e-9; };
      EXPECT_TRUE(near(a.slip_at_lock_rad_per_s, b.slip_at_lock_rad_per_s))
          << a.slip_at_lock_rad_per_s << " vs " << b.slip_at_lock_rad_per_s;
      EXPECT_EQ(a.teeth_ratcheted, b.teeth_ratcheted);
      EXPECT_EQ(a.bounces, b.bounces);
      EXPECT_TRUE(near(a.peak_chamfer_force_N, b.peak_chamfer_force_N))
          << a.peak_chamfer_force_N << " vs " << b.peak_chamfer_force_N;
      EXPECT_LE(std::abs(a.chamfer_contacts - b.chamfer_contacts), 1);
      EXPECT_LE(std::abs(a.end_stop_bounces - b.end_stop_bounces), 1);
    }
  }
}

// Scenarios in which a requested gear honestly does not engage with the thesis controller on the
// geometric dog teeth, with the reason (measured at the seed's tooth offsets;
// docs/studies/2026-12-24-dog-teeth-geometry.md); engaging it (a fix, or a change that breaks it) must
// update this list.
//   detent_none: the negative gear synchronizes only at 1.075 s (released and re-blocked under the
//   uncompensated detent) and is 4.1 mm short when the run ends.
//   sample_time_double: the negative gear synchronizes at 1.02 s, then its sleeve meets the teeth at
//   3–5 rad/s of regrown slip and bounces off the flanks 5 times; 0.9 mm short at 1.2 s.
//   param_variation_2: table 5.1's case 2 (μ_cone × 0.52) synchronizes the positive gear at 0.54 s
//   (V1 allows it not to engage); bouncing at 10 rad/s it has not meshed by 0.7 s, and the negative
//   gear, synchronized at 1.07 s, bounces at 7 rad/s until the end.
//   prediction: the positive gear reaches the synchronization position below the 20 rad/s blocking
//   limit, so it is never synchronized, and rattles on the teeth at 19 rad/s (30 touches, 7 bounces).
const std::set<std::string> kScenariosWithAnUnengagedGear = {"detent_none", "sample_time_double", "param_variation_2",
                                                             "prediction"};

class EveryBuiltinScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBuiltinScenario, EngagesEveryRequestedGearUnlessListed) {
  const ClosedLoopResult r = RunClosedLoop(ScenarioConfig(GetParam()));
  ASSERT_EQ(r.status, RunStatus::kOk) << r.message;
  EXPECT_EQ(r.AllEngaged(), kScenariosWithAnUnengagedGear.count(GetParam()) == 0)
      << "update kScenariosWithAnUnengagedGear and its reason";
  for (const EngagementMetrics& e : r.engagements)
    if (!e.engaged)
      std::cout << GetParam() << ": the " << (e.gear == Gear::kPositive ? "positive" : "negative")
                << " gear requested at " << e.requested_at_s << " s does not engage\n";
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenarios, EveryBuiltinScenario, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const auto& s : BuiltinScenarios()) names.push_back(s.name);
                           return names;
                         }()));

}  // namespace
}  // namespace dctsync::sim::closed_loop
