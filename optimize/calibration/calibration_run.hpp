#pragma once
// `dctsync calibrate`: weighted least squares of the simulation error over all fitted
// experiments at once, solved by optimize/solver (seeded multi-start) and polished by
// Levenberg–Marquardt steps on the finite-difference Jacobian, then the Gauss–Newton
// uncertainty at the optimum and the error of every experiment (held-out ones included)
// before (the base plant) and after (the calibrated plant).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "optimize/calibration/calibration_parameters.hpp"
#include "optimize/calibration/experiment_simulation.hpp"
#include "optimize/calibration/uncertainty.hpp"
#include "optimize/solver/options.hpp"
#include "optimize/solver/summary.hpp"

namespace dctsync::optimize::calibration {

/// One signal of one experiment: its RMS error (SI) with the base and the calibrated plant.
struct SignalFit {
  std::string signal;
  bool fitted = false;
  int samples = 0;
  double rms_before = std::numeric_limits<double>::quiet_NaN();
  double rms_after = std::numeric_limits<double>::quiet_NaN();
};

/// One experiment's outcome, with its simulations for the plots.
struct ExperimentFit {
  Experiment experiment;
  std::vector<SignalFit> signals;
  SimulatedRun before, after;
};

/// One parameter's estimate; the interval is the bounds (and std_error NaN) when not identifiable.
struct ParameterEstimate {
  std::string path;
  bool is_factor = false;
  double nominal = 0.0;
  double value = 0.0;
  double std_error = std::numeric_limits<double>::quiet_NaN();
  double ci95_low = 0.0, ci95_high = 0.0;
  bool identifiable = false;
  bool at_bound = false;  // within 1e-6 of the box (scaled) at the optimum: the interval is one-sided in truth
};

/// Everything a calibration found.
struct CalibrationResult {
  std::vector<ParameterEstimate> estimates;
  std::vector<std::vector<double>> correlation;  // NaN where a parameter is not identifiable
  Uncertainty uncertainty;
  optimize::Summary solver;
  int polish_steps = 0;           // accepted Levenberg–Marquardt steps after the solver
  double objective_before = 0.0;  // χ² = Σ r² at the base plant
  double objective_after = 0.0;
  int residuals = 0;
  std::vector<ExperimentFit> experiments;  // in calibrate.experiments order
  config::Json calibrated_leaves;          // calibrated_config.json
  std::uint64_t seed = 0;
  double wall_s = 0.0;
};

/// Reads every experiment of `base.calibrate` (ReadMeasuredLog) and resolves its temperature;
/// throws config::InputError for bad logs or when no experiment is fitted.
std::vector<Experiment> LoadExperiments(const config::Config& base);

/// Returns calibrate.parameters, or the default set of the experiments' kinds when it is empty.
std::vector<sim::CalibrateParameterParams> ParametersToFit(const config::Config& base,
                                                           const std::vector<Experiment>& experiments);

/// Calibrates `parameters` (bound to `base`) on `experiments` (those not holdout are fitted)
/// with `base.calibrate.solver`; `progress` sees every evaluation. Throws config::InputError for
/// bad input; a failed solve or analysis is a status in the result.
CalibrationResult RunCalibration(const config::Config& base, const CalibrationParameters& parameters,
                                 const std::vector<Experiment>& experiments, const optimize::ProgressCallback& progress = {});

}  // namespace dctsync::optimize::calibration
