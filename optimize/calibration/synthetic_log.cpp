#include "optimize/calibration/synthetic_log.hpp"

#include <cmath>

#include "optimize/calibration/measured_log.hpp"
#include "optimize/solver/random.hpp"
#include "sim/plant/open_loop.hpp"

namespace dctsync::optimize::calibration {

double Gauss(std::mt19937_64& rng) {
  const double u1 = 1.0 - Uniform01(rng), u2 = Uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

config::Config OpenLoopTruth(config::Config truth, double duration_s, double row_s) {
  truth.simulation.trace_interval_s = row_s;
  truth.plant.sensor.resolution_m = 0.0;
  truth.scenario.gear_requests.clear();
  truth.scenario.duration_s = duration_s;
  auto& p = truth.scenario.pressure_profile;
  p.t_s = {0.0, 0.02, 0.04, 0.15, 0.17, duration_s};
  p.p1_req_Pa = {0.0, 2.6e5, 0.0, 0.0, 0.0, 0.0};
  p.p2_req_Pa = {0.0, 0.0, 0.0, 3.0e5, 0.0, 0.0};
  return truth;
}

config::Config CoastDownTruth(config::Config truth, double temperature_C, double duration_s, double row_s) {
  truth.simulation.trace_interval_s = row_s;
  truth.scenario.gear_requests.clear();
  truth.scenario.duration_s = duration_s;
  truth.scenario.oil_temperature_C = temperature_C;
  truth.scenario.pressure_profile = {{0.0}, {0.0}, {0.0}};
  return truth;
}

Experiment SyntheticExperiment(const config::Config& truth, sim::ExperimentParams experiment, std::uint64_t seed) {
  const auto run = sim::plant::RunOpenLoop(truth, true);
  MeasuredLog log = ParseMeasuredLog(run.trace->ToCsv(), "synthetic.csv", experiment, "test");
  // The request columns from the profile itself: a trace row at a request's own instant may be
  // recorded on either side of it (the row time k·interval and the request time round apart).
  experiment.request_timing = sim::RequestTiming::kUntilRow;
  const auto& profile = truth.scenario.pressure_profile;
  for (std::size_t k = 0; k < log.t_s.size(); ++k) {
    std::size_t held = 0;  // the last profile point issued strictly before the row (1e-9 s apart)
    for (std::size_t j = 0; j < profile.t_s.size() && profile.t_s[j] < log.t_s[k] - 1e-9; ++j) held = j;
    const bool any = !profile.t_s.empty() && profile.t_s.front() < log.t_s[k] - 1e-9;
    if (log.Has("p1_req_Pa")) log.signals[static_cast<std::size_t>(sim::LogSignalIndex("p1_req_Pa"))][k] = any ? profile.p1_req_Pa[held] : 0.0;
    if (log.Has("p2_req_Pa")) log.signals[static_cast<std::size_t>(sim::LogSignalIndex("p2_req_Pa"))][k] = any ? profile.p2_req_Pa[held] : 0.0;
  }
  std::mt19937_64 rng(seed);
  for (const auto& signal : experiment.fit) {
    const auto i = static_cast<std::size_t>(sim::LogSignalIndex(signal));
    for (double& v : log.signals[i]) v += experiment.noise.value[i] * Gauss(rng);
  }
  experiment.oil_temperature_C = truth.scenario.oil_temperature_C;
  return MakeExperiment(experiment, "test", std::move(log), truth);
}

sim::ExperimentParams FitOf(sim::ExperimentKind kind, std::initializer_list<std::pair<const char*, double>> fit) {
  sim::ExperimentParams e;
  e.file = "synthetic.csv";
  e.kind = kind;
  e.fit.clear();
  for (const auto& [signal, sigma] : fit) {
    e.fit.emplace_back(signal);
    e.noise.value[static_cast<std::size_t>(sim::LogSignalIndex(signal))] = sigma;
  }
  return e;
}

}  // namespace dctsync::optimize::calibration
