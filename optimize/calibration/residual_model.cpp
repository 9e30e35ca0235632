#include "optimize/calibration/residual_model.hpp"

#include <cmath>
#include <limits>

#include "sim/config/input_error.hpp"

namespace dctsync::optimize::calibration {

double EffectiveSigma(const sim::ExperimentParams& e, const std::string& signal) {
  const auto i = static_cast<std::size_t>(sim::LogSignalIndex(signal));
  const double noise = e.noise.value[i], step = e.resolution.value[i];
  return std::sqrt(noise * noise + step * step / 12.0);
}

double RmsError(const std::vector<double>& simulated, const std::vector<double>& measured) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < std::min(simulated.size(), measured.size()); ++k)
    if (std::isfinite(simulated[k]) && std::isfinite(measured[k])) {
      const double d = simulated[k] - measured[k];
      sum += d * d;
      ++n;
    }
  return n > 0 ? std::sqrt(sum / n) : std::numeric_limits<double>::quiet_NaN();
}

ResidualModel::ResidualModel(const config::Config& base, std::vector<Experiment> experiments,
                             const CalibrationParameters& parameters)
    : base_(base), experiments_(std::move(experiments)), parameters_(parameters) {
  for (std::size_t e = 0; e < experiments_.size(); ++e)
    for (const auto& signal : experiments_[e].params.fit) {
      ResidualBlock b{e, signal, EffectiveSigma(experiments_[e].params, signal), {}};
      const auto& measured = experiments_[e].log.Signal(signal);
      for (std::size_t k = 0; k < measured.size(); ++k)
        if (std::isfinite(measured[k])) b.samples.push_back(k);
      rows_ += b.samples.size();
      blocks_.push_back(std::move(b));
    }
  for (const auto& p : parameters_.parameters()) rows_ += p.spec.prior_mean ? 1 : 0;
}

bool ResidualModel::Residuals(const std::vector<double>& theta, std::vector<double>& r) const {
  r.assign(rows_, std::numeric_limits<double>::quiet_NaN());
  config::Config config;
  try {
    config = parameters_.Apply(base_, theta);
  } catch (const config::InputError&) {
    return false;  // a value breaks a rule (e.g. Coulomb above static friction): a failed evaluation
  }
  std::vector<SimulatedRun> runs;
  runs.reserve(experiments_.size());
  for (const auto& e : experiments_) {
    runs.push_back(SimulateExperiment(config, e));
    if (!runs.back().ok) return false;
  }
  std::size_t row = 0;
  for (const auto& b : blocks_) {
    const auto& simulated = runs[b.experiment].Signal(b.signal);
    const auto& measured = experiments_[b.experiment].log.Signal(b.signal);
    for (std::size_t k : b.samples) r[row++] = (simulated[k] - measured[k]) / b.sigma;
  }
  const auto& params = parameters_.parameters();
  for (std::size_t i = 0; i < params.size(); ++i)
    if (params[i].spec.prior_mean) r[row++] = (theta[i] - *params[i].spec.prior_mean) / *params[i].spec.prior_std;
  for (double v : r)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace dctsync::optimize::calibration
