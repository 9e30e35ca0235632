#pragma once
// The fitted plant leaves, bound to a base configuration by their config paths.

#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::optimize::calibration {

/// One bound parameter: a numeric plant leaf, or a numeric list scaled by a factor (nominal 1).
struct BoundParameter {
  sim::CalibrateParameterParams spec;
  bool is_factor = false;            // the path names a list: the value multiplies every element
  double nominal = 0.0;              // the leaf's value in the base (1 for a factor)
  std::vector<double> list_nominal;  // the list's elements in the base (factor only)
  std::vector<std::vector<config::FieldStep>> steps;  // one per leaf the value sets
};

/// Maps parameter values θ (one per fitted parameter, in the leaves' units) to configurations.
class CalibrationParameters {
 public:
  /// Binds `specs` to `base`; throws config::InputError naming "<field>[i]" for a path that is not
  /// a plant leaf, does not exist or is not numeric, or bounds that exclude the nominal value.
  CalibrationParameters(std::vector<sim::CalibrateParameterParams> specs, const config::Config& base,
                        const std::string& field);

  /// Returns the number of parameters.
  std::size_t size() const { return parameters_.size(); }
  /// Returns the bound parameters in order.
  const std::vector<BoundParameter>& parameters() const { return parameters_; }
  /// Returns the nominal values (the base configuration's).
  std::vector<double> Nominal() const;
  /// Returns `base` with the parameters set to `theta`, validated, derived fields resolved; throws
  /// config::InputError when a value breaks a configuration rule.
  config::Config Apply(const config::Config& base, const std::vector<double>& theta) const;
  /// Returns the fitted leaves of `calibrated` as a JSON patch (a list leaf whole), for --config.
  config::Json LeavesJson(const config::Config& calibrated) const;

 private:
  std::vector<BoundParameter> parameters_;
  config::SourceMap sources_;
};

}  // namespace dctsync::optimize::calibration
