#pragma once
// Replays one measured log on the plant: the open-loop plant driven by the logged pressure
// requests from the run's initial state, or the input shaft coasting down, sampled at the log's times.
//
// Requests are timed by the experiment's request_timing: by default as trace.csv writes them (a
// row's request is the one in force over the interval that ends at the row, so it is issued at
// the previous row's time), or "from_row" (issued at the row's own time); a missing request holds
// the last one. The plant delays each request by exactly T_ad and ends an integration
// step at its arrival, with the valve lag solved exactly inside steps: the simulated signals,
// and so the fit's objective, are continuous in the delay however coarse the log's rows are.
// The simulated y1 carries the sensor's backlash offset but not its quantisation: the log's
// quantisation is measurement error (its step²/12 joins the noise variance), and a quantised
// model would make the objective a staircase in every parameter.

#include <array>
#include <string>
#include <vector>

#include "optimize/calibration/measured_log.hpp"
#include "sim/config/config.hpp"

namespace dctsync::optimize::calibration {

/// A log with what the fit needs to replay it.
struct Experiment {
  sim::ExperimentParams params;
  std::string field;  // "calibrate.experiments[i]"
  MeasuredLog log;
  double oil_temperature_C = 60.0;
  double initial_input_speed_rad_per_s = 0.0;  // NaN: the log has no input speed (the config's is used)
};

/// The simulated signals at the log's times (NaN after a failure and for signals not simulated).
struct SimulatedRun {
  bool ok = true;
  std::string message = "reached the end of the log";
  std::array<std::vector<double>, sim::kLogSignals.size()> signals;

  /// Returns the values of `signal` (NaN where not simulated).
  const std::vector<double>& Signal(const std::string& signal) const;
};

/// Returns `experiment` with its oil temperature resolved (the given value, else the mean of the
/// log's oil_temperature_C column, else `base.scenario.oil_temperature_C`) and its initial input
/// speed: a quadratic least-squares fit over the first tenth of the logged speeds (3 to 50
/// samples) taken at the first time, so one noisy sample does not offset the whole run.
Experiment MakeExperiment(const sim::ExperimentParams& params, const std::string& field, MeasuredLog log,
                          const config::Config& base);

/// Simulates `experiment` with the true plant of `config`; never throws for numerical outcomes.
SimulatedRun SimulateExperiment(const config::Config& config, const Experiment& experiment);

}  // namespace dctsync::optimize::calibration
