// Transport feedback options (issue 15) in the closed loop: each engages both gears of the normal
// case, and the Kalman predictor's feedback is nearer to the fork's position T_ad + T_cd later
// than the measurement is, also with sensor noise (not with the 0.2 mm backlash of section 5.5:
// there the model without backlash predicts worse than the measurement, see README).

#include <gtest/gtest.h>

#include <cmath>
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
};

// RMS over the samples with the transport PID active; the future fork position is interpolated
// linearly between trace rows (one per controller sample).
PredictionErrors ErrorsAhead(const plant::TraceRecorder& trace, double delay_s) {
  const auto column = [&trace](const char* name) {
    std::vector<double> v(trace.rows());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = trace.Value(i, name);
    return v;
  };
  const std::vector<double> t = column("t_s"), fork = column("fork_position_m"),
                            feedback = column("position_feedback_m"), measured = column("measured_position_m"),
                            sw = column("controller_switch");
  double sf = 0.0, sm = 0.0;
  int n = 0;
  std::size_t j = 1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ahead = t[i] + delay_s;
    while (j < t.size() && t[j] < ahead) ++j;
    if (j >= t.size()) break;
    if (sw[i] != 1.0) continue;
    const double a = (ahead - t[j - 1]) / (t[j] - t[j - 1]);
    const double future = fork[j - 1] + a * (fork[j] - fork[j - 1]);
    sf += std::pow(feedback[i] - future, 2);
    sm += std::pow(measured[i] - future, 2);
    ++n;
  }
  return {std::sqrt(sf / n), std::sqrt(sm / n)};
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
    const PredictionErrors e = ErrorsAhead(*r.trace, delay);
    EXPECT_LT(e.feedback_rms_m, e.measured_rms_m) << scenario;
  }
}

}  // namespace
}  // namespace dctsync::sim::closed_loop
