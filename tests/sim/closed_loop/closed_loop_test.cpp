// Closed-loop simulator: invariants on every built-in scenario, angular momentum along the trace,
// the control delay, step-size convergence, event chatter, and the scenario example files.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim::closed_loop {
namespace {

using plant::SleeveMode;

config::Config ScenarioConfig(const std::string& name, const std::vector<std::string>& sets = {}) {
  config::ConfigRequest request;
  request.scenario_name = name;
  request.sets = sets;
  return config::ResolveConfig(request, BuiltinScenarioPatch).config;
}

// One traced run per scenario, shared by the tests below.
const ClosedLoopResult& TracedRun(const std::string& name) {
  static std::map<std::string, ClosedLoopResult> runs;
  auto it = runs.find(name);
  if (it == runs.end()) {
    ClosedLoopOptions options;
    options.record_trace = true;
    it = runs.emplace(name, RunClosedLoop(ScenarioConfig(name), options)).first;
  }
  return it->second;
}

class EveryScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryScenario, KeepsThePhysicalInvariants) {
  const config::Config config = ScenarioConfig(GetParam());
  const ClosedLoopResult& r = TracedRun(GetParam());
  ASSERT_EQ(r.status, RunStatus::kOk) << r.message;
  EXPECT_NEAR(r.end_time_s, config.scenario.duration_s, 1e-12);
  EXPECT_LT(r.max_end_stop_penetration_m, 0.05e-3);
  const PlantParams truth = plant::TruePlantParams(config);
  const double l_synch = truth.sleeve.sync_position_m, end_stop = truth.sleeve.end_stop_m;
  const double p_max = truth.hydraulics.max_pressure_Pa;
  const plant::TraceRecorder& trace = *r.trace;
  ASSERT_GT(trace.rows(), 100u);
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    for (const std::string& column : trace.columns())
      ASSERT_TRUE(std::isfinite(trace.Value(i, column))) << column << " at row " << i;
    const double x = trace.Value(i, "sleeve_position_m");
    if (static_cast<SleeveMode>(trace.Value(i, "sleeve_mode")) == SleeveMode::kBlocked) {
      ASSERT_NEAR(std::abs(x), l_synch, 1e-12) << "blocked sleeve off the synchronization position at row " << i;
    }
    ASSERT_LE(std::abs(x), end_stop + 1e-12) << "row " << i;
    for (const char* p : {"p1_Pa", "p2_Pa"}) {  // within [0, p_max]
      ASSERT_GE(trace.Value(i, p), 0.0) << p << " at row " << i;
      ASSERT_LE(trace.Value(i, p), p_max * (1.0 + 1e-12)) << p << " at row " << i;
    }
  }
  // A blocked sleeve never passes l_synch: between an arrival and its synchronization or release
  // the located events show no other sleeve event on that side.
  int blocked_side = 0;
  for (const plant::PlantEvent& e : r.events) {
    using K = plant::PlantEventKind;
    if (e.kind == K::kSyncArrival) blocked_side = e.side;
    else if (e.kind == K::kSynchronized || e.kind == K::kSyncReleased) blocked_side = 0;
    else if (blocked_side != 0 && e.kind != K::kForkStick && e.kind != K::kForkSlip)
      ADD_FAILURE() << "event " << plant::EventKindName(e.kind) << " at " << e.t_s << " s while blocked";
    EXPECT_LE(r.max_pressure_Pa, p_max * (1.0 + 1e-12));
  }
}

// Untraced, the control software skips what only the trace reads: the thesis prediction wherever
// neither the feedback nor the detent estimation uses it (every scenario but `prediction`). The run
// is the same, event by event.
TEST_P(EveryScenario, RunsTheSameWithoutATrace) {
  const ClosedLoopResult& traced = TracedRun(GetParam());
  const ClosedLoopResult plain = RunClosedLoop(ScenarioConfig(GetParam()));
  EXPECT_FALSE(plain.trace);
  EXPECT_EQ(plain.integration_steps, traced.integration_steps);
  ASSERT_EQ(plain.events.size(), traced.events.size());
  for (std::size_t i = 0; i < plain.events.size(); ++i) {
    EXPECT_EQ(plain.events[i].kind, traced.events[i].kind) << i;
    EXPECT_EQ(plain.events[i].t_s, traced.events[i].t_s) << i;
    EXPECT_EQ(plain.events[i].value, traced.events[i].value) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltinScenarios, EveryScenario, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const auto& s : BuiltinScenarios()) names.push_back(s.name);
                           return names;
                         }()));

TEST(ClosedLoop, InputShaftMomentumMatchesTheTorquesAlongTheTrace) {
  // J_i·Δω_i = ∫ (M_sync + M_drag) dt from t = 0 to the end of the first synchronization (before
  // any dogging contact or gear lock), by the trapezoidal rule on a 5 µs trace.
  config::Config config = ScenarioConfig("normal", {"simulation.trace_interval_s=5e-6", "scenario.duration_s=0.6"});
  ClosedLoopOptions options;
  options.record_trace = true;
  const ClosedLoopResult r = RunClosedLoop(config, options);
  ASSERT_EQ(r.status, RunStatus::kOk);
  ASSERT_TRUE(std::isfinite(r.engagements.at(0).sync_end_s));
  const plant::TraceRecorder& trace = *r.trace;
  const double t_end = r.engagements[0].sync_end_s;
  double impulse = 0.0, max_sync_torque = 0.0;
  std::size_t last = 0;
  for (std::size_t i = 1; i < trace.rows() && trace.Value(i, "t_s") <= t_end; ++i) {
    auto torque = [&trace](std::size_t row) {
      return trace.Value(row, "sync_torque_Nm") + trace.Value(row, "drag_torque_Nm");
    };
    impulse += 0.5 * (torque(i - 1) + torque(i)) * (trace.Value(i, "t_s") - trace.Value(i - 1, "t_s"));
    max_sync_torque = std::max(max_sync_torque, std::abs(trace.Value(i, "sync_torque_Nm")));
    last = i;
  }
  const double momentum = config.plant.shafts.input_inertia_kg_m2 *
                          (trace.Value(last, "input_speed_rad_per_s") - trace.Value(0, "input_speed_rad_per_s"));
  EXPECT_GT(max_sync_torque, 1.0);
  EXPECT_NEAR(impulse, momentum, 2e-4 * std::abs(momentum));
}

TEST(ClosedLoop, RequestComputedAtSampleKReachesTheValvesAtTkPlusTcdPlusTad) {
  for (int delay_samples : {0, 1, 2}) {
    SCOPED_TRACE("control_delay_samples = " + std::to_string(delay_samples));
    config::Config config =
        ScenarioConfig("normal", {"controller.control_delay_samples=" + std::to_string(delay_samples)});
    ClosedLoop loop(config);
    loop.Start();
    const double T_s = config.controller.sample_time_s;
    const double T_cd = delay_samples * T_s, T_ad = config.plant.hydraulics.delay_s;
    const double p_max = config.plant.hydraulics.max_pressure_Pa;
    std::vector<ControlOutputs> computed;
    bool saw_nonzero = false;
    for (int k = 0; k < 160; ++k) {
      ASSERT_EQ(loop.StepSample(nullptr, nullptr).status, plant::AdvanceStatus::kOk);
      computed.push_back(loop.last_outputs());
      const plant::PlantState& s = loop.plant_state();
      // The latest request issued (at t_k) is the one computed d samples earlier.
      const int issued = k - delay_samples;
      EXPECT_DOUBLE_EQ(s.p1_request_Pa, issued >= 0 ? computed[issued].p1_req_Pa : 0.0);
      // The valve now acts on the newest request with t_j + T_cd + T_ad <= t_now.
      const double t_now = s.x.t_s;
      int j = -1;
      for (int i = 0; i <= issued; ++i)
        if (i * T_s + T_cd + T_ad <= t_now + 1e-12) j = i;
      const double expected = j >= 0 ? std::clamp(computed[j].p1_req_Pa, 0.0, p_max) : 0.0;
      EXPECT_DOUBLE_EQ(s.p1_valve_request_Pa, expected) << "k = " << k;
      saw_nonzero = saw_nonzero || expected > 0.0;
      // Requests still on their way arrive exactly at t_j + T_cd + T_ad.
      for (std::size_t q = s.pending_head; q < s.pending.size(); ++q) {
        const double j_pending = std::round((s.pending[q].arrival_s - T_cd - T_ad) / T_s);
        if (j_pending < 0.0) continue;  // the zero requests issued before the first computed one
        EXPECT_NEAR(s.pending[q].arrival_s, j_pending * T_s + T_cd + T_ad, 1e-15);
        EXPECT_DOUBLE_EQ(s.pending[q].p1_Pa, std::clamp(computed.at(j_pending).p1_req_Pa, 0.0, p_max));
      }
    }
    EXPECT_TRUE(saw_nonzero);
  }
}

TEST(ClosedLoop, HalvingTheStepChangesSyncTimeAndImpactSpeedsByLessThanPointTwoPercent) {
  const ClosedLoopResult coarse = RunClosedLoop(ScenarioConfig("normal"));
  const double half_step_s = config::Config{}.simulation.max_step_s / 2.0;
  const ClosedLoopResult fine =
      RunClosedLoop(ScenarioConfig("normal", {"simulation.max_step_s=" + std::to_string(half_step_s)}));
  ASSERT_EQ(coarse.engagements.size(), 2u);
  ASSERT_EQ(fine.engagements.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const EngagementMetrics &a = coarse.engagements[i], &b = fine.engagements[i];
    ASSERT_TRUE(a.engaged && b.engaged) << "gear " << i << ": " << a.engaged << b.engaged;
    EXPECT_NEAR(a.sync_time_s(), b.sync_time_s(), 2e-3 * b.sync_time_s()) << "gear " << i;
    EXPECT_NEAR(a.sleeve_speed_at_sync_m_per_s, b.sleeve_speed_at_sync_m_per_s, 2e-3 * b.sleeve_speed_at_sync_m_per_s)
        << "gear " << i;
    // The negative gear may lock before reaching the end stop within the scenario: then neither
    // step size may show an impact.
    ASSERT_EQ(std::isfinite(a.sleeve_speed_at_end_stop_m_per_s), std::isfinite(b.sleeve_speed_at_end_stop_m_per_s));
    if (std::isfinite(b.sleeve_speed_at_end_stop_m_per_s)) {
      EXPECT_NEAR(a.sleeve_speed_at_end_stop_m_per_s, b.sleeve_speed_at_end_stop_m_per_s,
                  2e-3 * b.sleeve_speed_at_end_stop_m_per_s)
          << "gear " << i;
    }
  }
}

TEST(ClosedLoop, LargeEndForceRunsToTheEndWithoutEventChatter) {
  // The control engineer's case: f_end = 60 N, f_ss = 100 N once produced no output for minutes.
  const config::Config config = ScenarioConfig("normal", {"controller.sync.f_end_N=60", "controller.sync.f_ss_N=100"});
  const ClosedLoopResult r = RunClosedLoop(config);
  ASSERT_EQ(r.status, RunStatus::kOk) << r.message;
  const double regular_steps = config.scenario.duration_s / config.simulation.max_step_s;
  EXPECT_LT(static_cast<double>(r.integration_steps), 1.5 * regular_steps);
  EXPECT_LT(r.events.size(), 500u);
  EXPECT_LT(r.wall_s, 5.0);
}

TEST(ClosedLoop, ReportsAWallClockLimitAsAStatus) {
  ClosedLoopOptions options;
  options.wall_clock_limit_s = 1e-9;
  const ClosedLoopResult r = RunClosedLoop(ScenarioConfig("normal"), options);
  EXPECT_EQ(r.status, RunStatus::kWallClockLimit);
  EXPECT_LT(r.end_time_s, 1.2);
  EXPECT_FALSE(r.AllEngaged());
}

TEST(ClosedLoop, RunIsDeterministicAndRepeatable) {
  const config::Config config = ScenarioConfig("param_variation_1", {"plant.sensor.position_noise_m=5e-6"});
  ClosedLoop loop(config);
  const ClosedLoopResult a = loop.Run();
  const ClosedLoopResult b = loop.Run();
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) EXPECT_EQ(a.events[i].t_s, b.events[i].t_s);
  EXPECT_EQ(a.integration_steps, b.integration_steps);
}

TEST(Scenarios, ExampleFilesEqualTheBuiltins) {
  for (const auto& scenario : BuiltinScenarios()) {
    const std::string path = std::string(DCTSYNC_SOURCE_DIR) + "/examples/scenarios/" + scenario.name + ".json";
    std::ifstream file(path);
    ASSERT_TRUE(file) << path;
    std::stringstream text;
    text << file.rdbuf();
    EXPECT_EQ(config::Json::parse(text.str()), *BuiltinScenarioPatch(scenario.name)) << path;
  }
}

TEST(Scenarios, SampleTimeCasesRecomputeTheTransportGains) {
  const ClosedLoop normal(ScenarioConfig("normal"));
  const ClosedLoop half(ScenarioConfig("sample_time_half"));
  const double K = normal.control().params().transport.before_sync.K_N_per_m;
  const double K_half = half.control().params().transport.before_sync.K_N_per_m;
  // K̃ = 1.2/(bL), L = T_ad + T_s: a shorter sample time shortens L and raises the gain.
  EXPECT_NEAR(K_half / K, (6.5e-3 + 3.125e-3) / (6.5e-3 + 3.125e-3 / 2), 1e-9);
}

}  // namespace
}  // namespace dctsync::sim::closed_loop
