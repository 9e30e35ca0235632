#include "optimize/calibration/experiment_simulation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "sim/plant/open_loop.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/position_sensor.hpp"

namespace dctsync::optimize::calibration {

namespace {

using sim::plant::Kinematics;
using sim::plant::Plant;
using sim::plant::PlantState;

std::size_t Index(const char* signal) { return static_cast<std::size_t>(sim::LogSignalIndex(signal)); }

// Samples the plant's signals at the log's times (relative to the log's first time) from the steps of Advance.
class SampleRecorder : public sim::plant::PlantRecorder {
 public:
  SampleRecorder(const std::vector<double>& times_s, const sim::SensorParams& sensor, SimulatedRun& run)
      : times_s_(times_s), sensor_(Unquantised(sensor)), run_(run) {
    for (const char* s : {"p1_Pa", "p2_Pa", "measured_position_m", "fork_position_m", "sleeve_position_m",
                          "input_speed_rad_per_s"})
      run_.signals[Index(s)].assign(times_s.size(), NAN);
  }
  void Record(const Kinematics& x) {
    while (next_ < times_s_.size() && times_s_[next_] <= x.t_s) Put(next_++, x);
  }
  void OnStep(const Plant& plant, const Kinematics& before, const PlantState& after) override {
    while (next_ < times_s_.size() && times_s_[next_] <= after.x.t_s) {
      const double t = times_s_[next_];
      Put(next_++, t >= after.x.t_s ? after.x : plant.Within(before, after, std::max(t, before.t_s)));
    }
  }

 private:
  static sim::SensorParams Unquantised(sim::SensorParams p) {
    p.resolution_m = 0.0;
    p.position_noise_m = 0.0;
    return p;
  }
  void Put(std::size_t k, const Kinematics& x) {
    run_.signals[Index("p1_Pa")][k] = x.p1_Pa;
    run_.signals[Index("p2_Pa")][k] = x.p2_Pa;
    run_.signals[Index("fork_position_m")][k] = x.fork_position_m;
    run_.signals[Index("sleeve_position_m")][k] = x.sleeve_position_m;
    run_.signals[Index("input_speed_rad_per_s")][k] = x.input_speed_rad_per_s;
    run_.signals[Index("measured_position_m")][k] =
        sensor_.Measure(x.fork_position_m, x.fork_velocity_m_per_s, x.sleeve_velocity_m_per_s, nullptr);
  }

  const std::vector<double>& times_s_;
  sim::plant::PositionSensor sensor_;
  SimulatedRun& run_;
  std::size_t next_ = 0;
};

// The value at t[0] of the least-squares quadratic through the first finite samples (NaN if none).
double InitialValue(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<std::size_t> rows;
  const std::size_t wanted = std::clamp<std::size_t>(v.size() / 10, 3, 50);
  for (std::size_t k = 0; k < v.size() && rows.size() < wanted; ++k)
    if (std::isfinite(v[k])) rows.push_back(k);
  if (rows.empty()) return NAN;
  if (rows.size() < 3) return v[rows.front()];
  Eigen::MatrixXd a(rows.size(), 3);
  Eigen::VectorXd b(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double dt = t[rows[i]] - t.front();
    a.row(static_cast<Eigen::Index>(i)) << 1.0, dt, dt * dt;
    b[static_cast<Eigen::Index>(i)] = v[rows[i]];
  }
  return a.colPivHouseholderQr().solve(b)[0];
}

}  // namespace

const std::vector<double>& SimulatedRun::Signal(const std::string& signal) const {
  return signals.at(static_cast<std::size_t>(sim::LogSignalIndex(signal)));
}

Experiment MakeExperiment(const sim::ExperimentParams& params, const std::string& field, MeasuredLog log,
                          const config::Config& base) {
  Experiment e{params, field, std::move(log), base.scenario.oil_temperature_C, NAN};
  if (e.log.Has("input_speed_rad_per_s"))
    e.initial_input_speed_rad_per_s = InitialValue(e.log.t_s, e.log.Signal("input_speed_rad_per_s"));
  if (params.oil_temperature_C) {
    e.oil_temperature_C = *params.oil_temperature_C;
  } else if (e.log.Has("oil_temperature_C")) {
    double sum = 0.0;
    int n = 0;
    for (double v : e.log.Signal("oil_temperature_C"))
      if (std::isfinite(v)) sum += v, ++n;
    if (n > 0) e.oil_temperature_C = sum / n;
  }
  return e;
}

SimulatedRun SimulateExperiment(const config::Config& config, const Experiment& experiment) {
  const MeasuredLog& log = experiment.log;
  sim::plant::PlantSetup setup = sim::plant::PlantSetupOf(config);
  setup.oil_temperature_C = experiment.oil_temperature_C;
  const sim::PlantParams truth = sim::plant::TruePlantParams(config);
  const Plant plant(truth, setup);
  std::vector<double> times(log.t_s.size());
  for (std::size_t k = 0; k < times.size(); ++k) times[k] = log.t_s[k] - log.t_s.front();

  SimulatedRun run;
  SampleRecorder recorder(times, truth.sensor, run);
  const double logged_speed = experiment.initial_input_speed_rad_per_s;
  PlantState state =
      plant.InitialState(std::isfinite(logged_speed) ? logged_speed : sim::plant::InitialInputSpeed(config, plant));
  recorder.Record(state.x);
  Plant::Carry carry;
  const bool driven = experiment.params.kind == sim::ExperimentKind::kOpenLoop;
  const bool until_row = experiment.params.request_timing == sim::RequestTiming::kUntilRow;
  const std::vector<double>& p1 = log.Signal("p1_req_Pa");
  const std::vector<double>& p2 = log.Signal("p2_req_Pa");
  double p1_held = 0.0, p2_held = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto summary = plant.Advance(state, times[k], nullptr, &recorder, &carry);
    if (summary.status != sim::plant::AdvanceStatus::kOk) {
      run.ok = false;
      run.message = summary.message;
      return run;
    }
    const std::size_t row = until_row ? k + 1 : k;  // the row holding the request issued at t_k
    if (driven && row < times.size()) {
      if (std::isfinite(p1[row])) p1_held = p1[row];
      if (std::isfinite(p2[row])) p2_held = p2[row];
      plant.CommandPressures(state, times[k], p1_held, p2_held);
    }
  }
  return run;
}

}  // namespace dctsync::optimize::calibration
