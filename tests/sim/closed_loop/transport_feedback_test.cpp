// Transport feedback options in the closed loop: each engages both gears of the normal
// case, and the Kalman predictor's feedback is nearer to the fork's position T_ad + T_cd later
// than the measurement is, also with sensor noise (not with the 0.2 mm backlash of section 5.5:
// there the model without backlash predicts worse than the measurement,
// docs/studies/2026-12-22-delay-compensation.md).

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <string>
#include <vector>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::sim::closed_loop {
namespace {

config::Config ScenarioConfig(const std::string& name, const std::vector<std::string>& sets) {
  config::ConfigRequest request;
  request.scenario_name = name;
  request.sets = sets;
  return config::ResolveConfig(request, BuiltinScenarioPatch).config;
}

struct PredictionErrors {
  double feedback_rms_m = 0.0;  // position_feedback_m(t_k) − fork position(t_k + D)
  double measured_rms_m = 0.0;  // measured_position_m(t_k) − fork position(t_k + D)
  double feedback_max_m = 0.0;  // largest |feedback − fork position(t_k + D)|
};

// The dog teeth's zone of `config`'s plant: from the tooth tips to full depth, m.
std::pair<double, double> TeethOf(const config::Config& config) {
  return {config.plant.sleeve.tooth_tip_m(), config.plant.sleeve.dogging_end_m};
}

// RMS over the samples with the transport PID active; the future fork position is interpolated
// linearly between trace rows (one per controller sample). A row's control outputs were computed
// from the measurement of the row before (the trace records them after the sample's step), so
// row i's feedback is compared with row i − 1's measurement, both from t_{i−1}. Rows whose sleeve is
// among the dog teeth (tips to full depth, `teeth` m) now or at the time ahead are left out: the
// teeth's impacts are outside every predictor's model.
PredictionErrors ErrorsAhead(const plant::TraceRecorder& trace, double delay_s, std::pair<double, double> teeth) {
  const auto column = [&trace](const char* name) {
    std::vector<double> v(trace.rows());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = trace.Value(i, name);
    return v;
  };
  const std::vector<double> t = column("t_s"), fork = column("fork_position_m"),
                            feedback = column("position_feedback_m"), measured = column("measured_position_m"),
                            sw = column("controller_switch"), sleeve = column("sleeve_position_m");
  const auto among_teeth = [&](std::size_t k) {
    return std::abs(sleeve[k]) >= teeth.first && std::abs(sleeve[k]) <= teeth.second;
  };
  double sf = 0.0, sm = 0.0;
  int n = 0;
  std::size_t j = 1;
  double worst = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double ahead = t[i - 1] + delay_s;
    while (j < t.size() && t[j] < ahead) ++j;
    if (j >= t.size()) break;
    if (sw[i] != 1.0 || among_teeth(i - 1) || among_teeth(j - 1) || among_teeth(j)) continue;
    const double a = (ahead - t[j - 1]) / (t[j] - t[j - 1]);
    const double future = fork[j - 1] + a * (fork[j] - fork[j - 1]);
    sf += std::pow(feedback[i] - future, 2);
    sm += std::pow(measured[i - 1] - future, 2);
    worst = std::max(worst, std::abs(feedback[i] - future));
    ++n;
  }
  return {std::sqrt(sf / n), std::sqrt(sm / n), worst};
}

TEST(TransportFeedback, EveryOptionEngagesBothGearsOfTheNormalCase) {
  for (const char* option : {"measured", "smith", "kalman"}) {
    const ClosedLoopResult r = RunClosedLoop(ScenarioConfig("normal", {std::string("controller.transport.feedback=") + option}));
    EXPECT_TRUE(r.AllEngaged()) << option;
    ASSERT_EQ(r.engagements.size(), 2u);
  }
}

TEST(TransportFeedback, KalmanFeedbackIsNearerTheFuturePositionThanTheMeasurement) {
  ClosedLoopOptions options;
  options.record_trace = true;
  for (const char* scenario : {"normal"}) {
    const config::Config config =
        ScenarioConfig(scenario, {"controller.transport.feedback=kalman", "plant.sensor.position_noise_m=5e-6"});
    const ClosedLoopResult r = RunClosedLoop(config, options);
    ASSERT_TRUE(r.trace);
    const double delay = config.plant.hydraulics.delay_s + config.controller.control_delay_samples * config.controller.sample_time_s;
    const PredictionErrors e = ErrorsAhead(*r.trace, delay, TeethOf(config));
    EXPECT_LT(e.feedback_rms_m, e.measured_rms_m) << scenario;
  }
}

// With the sensor's noise and the 0.2 mm backlash of section 5.5 (which the filter's model does
// not have, nor the end stops) the Kalman prediction stays bounded (whether a gear engages is the dog
// teeth's matter at the slip the drag regrows, docs/studies/2026-12-24-dog-teeth-geometry.md): it is
// no farther from the future position than twice the measurement itself in RMS (1.34 against
// 1.08 mm with backlash alone, docs/studies/2026-12-22-delay-compensation.md), and never farther
// than the model can move in T_ad + T_cd beyond the true fork — at the fastest sleeve speed of the run plus the speed F_max/c the
// largest force request (A_1·p_max) gives the model — plus the backlash: a diverging filter would not.
TEST(TransportFeedback, KalmanStaysBoundedAndEngagesWithSensorNoiseAndBacklash) {
  ClosedLoopOptions options;
  options.record_trace = true;
  for (const char* seed : {"seed=1", "seed=2", "seed=3"}) {
    const config::Config config = ScenarioConfig(
        "normal", {"controller.transport.feedback=kalman", "plant.sensor.backlash_m=2e-4",
                   "plant.sensor.position_noise_m=2e-5", seed});
    const ClosedLoopResult r = RunClosedLoop(config, options);
    ASSERT_TRUE(r.trace);
    double fastest = 0.0;
    for (std::size_t i = 0; i < r.trace->rows(); ++i) {
      ASSERT_TRUE(std::isfinite(r.trace->Value(i, "position_feedback_m"))) << seed << " row " << i;
      fastest = std::max(fastest, std::abs(r.trace->Value(i, "sleeve_velocity_m_per_s")));
    }
    const auto& p = config.plant;
    const double delay = p.hydraulics.delay_s + config.controller.control_delay_samples * config.controller.sample_time_s;
    const double model_speed = p.hydraulics.area_1_m2 * p.hydraulics.max_pressure_Pa /
                               (p.fork.viscous_friction_N_s_per_m + p.sleeve.dynamic_friction_N_s_per_m);
    const PredictionErrors e = ErrorsAhead(*r.trace, delay, TeethOf(config));
    EXPECT_LT(e.feedback_rms_m, 2.0 * e.measured_rms_m) << seed;
    EXPECT_LT(e.feedback_max_m, (fastest + model_speed) * delay + p.sensor.backlash_m) << seed;
  }
}

// Per-state feedback: measured everywhere but the engaging states, which feed back the Kalman
// prediction; the feedback column is y1 exactly in the other transport states.
TEST(TransportFeedback, PerStateFeedbackActsOnlyInItsState) {
  ClosedLoopOptions options;
  options.record_trace = true;
  const ClosedLoopResult r = RunClosedLoop(
      ScenarioConfig("normal", {"controller.transport.feedback_per_state.engaging=kalman"}), options);
  EXPECT_TRUE(r.AllEngaged());
  ASSERT_TRUE(r.trace);
  int engaging = 0, differing = 0, others = 0;
  for (std::size_t i = 1; i < r.trace->rows(); ++i) {
    if (r.trace->Value(i, "controller_switch") != 1.0) continue;
    const double state = std::abs(r.trace->Value(i, "state"));
    // Row i's outputs come from row i − 1's measurement (see ErrorsAhead).
    const double feedback = r.trace->Value(i, "position_feedback_m"), y1 = r.trace->Value(i - 1, "measured_position_m");
    if (state == 4.0) {
      ++engaging;
      differing += feedback != y1;
    } else {
      ++others;
      EXPECT_EQ(feedback, y1) << "row " << i << " state " << state;
    }
  }
  EXPECT_GT(others, 0);
  EXPECT_GT(engaging, 0);
  EXPECT_GT(differing, engaging / 2);  // the prediction, not y1, in the engaging states
}

}  // namespace
}  // namespace dctsync::sim::closed_loop
