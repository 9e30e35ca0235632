#pragma once
// The weighted residuals of the fit: (simulated − measured)/σ for every fitted signal sample of
// every fitted experiment, then one row (θ − mean)/std per parameter with a prior.
//
// σ² = noise² + resolution²/12 (a quantiser's error is uniform over one step). The objective is
// Σ r², the χ² of the fit; missing samples (NaN) are left out.

#include <cstddef>
#include <string>
#include <vector>

#include "optimize/calibration/calibration_parameters.hpp"
#include "optimize/calibration/experiment_simulation.hpp"

namespace dctsync::optimize::calibration {

/// Which residual rows one fitted signal of one experiment gives.
struct ResidualBlock {
  std::size_t experiment = 0;
  std::string signal;
  double sigma = 0.0;                 // effective σ in the signal's SI unit
  std::vector<std::size_t> samples;   // log rows with a finite measurement
};

/// Returns the effective σ of `signal` in `e`: sqrt(noise² + resolution²/12).
double EffectiveSigma(const sim::ExperimentParams& e, const std::string& signal);

/// Returns the root mean square of simulated − measured over the rows where both are finite (NaN if none).
double RmsError(const std::vector<double>& simulated, const std::vector<double>& measured);

/// The residual vector of a calibration as a function of the parameter values θ.
class ResidualModel {
 public:
  /// Lays out the rows of `experiments` (all fitted) for `parameters` bound to `base`.
  ResidualModel(const config::Config& base, std::vector<Experiment> experiments, const CalibrationParameters& parameters);

  /// Returns the number of residual rows.
  std::size_t size() const { return rows_; }
  /// Returns the experiments.
  const std::vector<Experiment>& experiments() const { return experiments_; }
  /// Returns the blocks of rows in order (the prior rows follow them).
  const std::vector<ResidualBlock>& blocks() const { return blocks_; }
  /// Returns the residuals at `theta` (size() values); false (values NaN) when a value breaks a
  /// configuration rule or a simulation fails. Thread-safe.
  bool Residuals(const std::vector<double>& theta, std::vector<double>& r) const;

 private:
  const config::Config& base_;
  std::vector<Experiment> experiments_;
  const CalibrationParameters& parameters_;
  std::vector<ResidualBlock> blocks_;
  std::size_t rows_ = 0;
};

}  // namespace dctsync::optimize::calibration
