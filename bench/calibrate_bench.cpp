// Calibration benchmark: the six-parameter transport fit (T_ad, a_h, the fork's viscous and
// Coulomb friction, the sleeve's friction, the detent magnitude) over two 1.2 s open-loop logs
// (1 ms rows, p1, p2 and y1 fitted) from a hidden truth, with the default solver settings on all
// cores: the target is 30 s on the 2-core machine. One replay of one log alone, too.

#include <benchmark/benchmark.h>

#include "optimize/calibration/calibration_run.hpp"
#include "optimize/calibration/synthetic_log.hpp"

namespace {

using namespace dctsync;
using namespace dctsync::optimize::calibration;

sim::CalibrateParameterParams P(const char* path, double min, double max, bool log) {
  return {path, min, max, log, std::nullopt, std::nullopt};
}

std::vector<sim::CalibrateParameterParams> SixParameters() {
  return {P("plant.hydraulics.delay_s", 0.002, 0.02, true),
          P("plant.hydraulics.valve_time_constant_s", 0.0005, 0.005, true),
          P("plant.fork.viscous_friction_N_s_per_m", 60.0, 600.0, true),
          P("plant.sleeve.dynamic_friction_N_s_per_m", 30.0, 300.0, true),
          P("plant.fork.coulomb_friction_N", 0.0, 8.0, false),
          P("plant.sleeve.detent.forces_N", 0.25, 1.25, false)};
}

// Pulses of p1 and p2 (start s, length s, p1 Pa, p2 Pa) over 1.2 s.
sim::PressureProfile Pulses(const std::vector<std::array<double, 4>>& pulses) {
  sim::PressureProfile p{{0.0}, {0.0}, {0.0}};
  for (const auto& [start, length, p1, p2] : pulses) {
    p.t_s.insert(p.t_s.end(), {start, start + length});
    p.p1_req_Pa.insert(p.p1_req_Pa.end(), {p1, 0.0});
    p.p2_req_Pa.insert(p.p2_req_Pa.end(), {p2, 0.0});
  }
  p.t_s.push_back(1.2);
  p.p1_req_Pa.push_back(0.0);
  p.p2_req_Pa.push_back(0.0);
  return p;
}

std::vector<Experiment> TwoLogs(const config::Config& truth) {
  const auto fit = FitOf(sim::ExperimentKind::kOpenLoop, {{"p1_Pa", 4e3}, {"p2_Pa", 4e3}, {"measured_position_m", 5e-6}});
  config::Config a = OpenLoopTruth(truth, 1.2), b = OpenLoopTruth(truth, 1.2);
  a.scenario.pressure_profile = Pulses({{0.05, 0.020, 2.6e5, 0.0}, {0.25, 0.020, 0.0, 3.4e5}, {0.45, 0.030, 2.2e5, 0.4e5},
                                        {0.65, 0.025, 0.3e5, 3.0e5}, {0.85, 0.040, 1.9e5, 0.0}, {1.02, 0.030, 0.0, 2.8e5}});
  b.scenario.pressure_profile = Pulses({{0.04, 0.030, 0.0, 2.9e5}, {0.22, 0.015, 3.0e5, 0.0}, {0.40, 0.040, 0.5e5, 2.6e5},
                                        {0.62, 0.020, 2.8e5, 0.2e5}, {0.80, 0.035, 0.0, 2.4e5}, {1.00, 0.025, 2.4e5, 0.0}});
  return {SyntheticExperiment(a, fit, 1), SyntheticExperiment(b, fit, 2)};
}

void BM_SixParameterFitTwoLogs(benchmark::State& state) {
  const config::Config base;
  const CalibrationParameters parameters(SixParameters(), base, "calibrate.parameters");
  const config::Config truth = parameters.Apply(base, {0.0080, 0.0022, 260.0, 130.0, 6.5, 0.8});
  const auto logs = TwoLogs(truth);
  CalibrationResult result;
  for (auto _ : state) result = RunCalibration(base, parameters, logs);
  state.counters["wall_s"] = result.wall_s;
  state.counters["evaluations"] = result.solver.evaluations;
  state.counters["chi2_per_residual"] = result.objective_after / result.residuals;
  int identifiable = 0;
  for (const auto& e : result.estimates) identifiable += e.identifiable;
  state.counters["identifiable"] = identifiable;
}
BENCHMARK(BM_SixParameterFitTwoLogs)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_ReplayOneLog(benchmark::State& state) {
  const config::Config base;
  const auto logs = TwoLogs(base);
  for (auto _ : state) benchmark::DoNotOptimize(SimulateExperiment(base, logs.front()).ok);
}
BENCHMARK(BM_ReplayOneLog)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
