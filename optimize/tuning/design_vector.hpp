#pragma once
// A design vector: numeric configuration fields, named by their paths, with bounds and scales.

#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::optimize {

/// One tuned field: its config path (e.g. "controller.sync.f_max_N"), bounds and scale.
struct DesignVariable {
  std::string path;
  double lower = 0.0;
  double upper = 0.0;
  double scale = 0.0;  // 0: upper − lower
};

/// Maps a point x (one value per variable) to and from a configuration.
class DesignVector {
 public:
  /// Binds `variables` to `base`; throws config::InputError (naming "<field>.variables[i]") for an
  /// unknown or non-numeric path, lower > upper, a non-finite bound, or a start outside the bounds.
  DesignVector(std::vector<DesignVariable> variables, const config::Config& base, const std::string& field);

  /// Returns the number of variables.
  std::size_t size() const { return variables_.size(); }
  /// Returns the variables in order.
  const std::vector<DesignVariable>& variables() const { return variables_; }
  /// Returns the values of the variables in `base` (the start point).
  const std::vector<double>& start() const { return start_; }
  /// Returns the base configuration with the variables set to `x`; throws config::InputError if
  /// the result breaks a configuration rule.
  config::Config Apply(const std::vector<double>& x) const { return ApplyTo(base_, x); }
  /// Returns `base` (a whole configuration, e.g. a scenario's) with the variables set to `x` (an
  /// integer field rounded), validated, derived fields resolved; throws config::InputError if a
  /// rule is broken.
  config::Config ApplyTo(const config::Config& base, const std::vector<double>& x) const;
  /// Returns the values of the variables in `config`.
  std::vector<double> Read(const config::Config& config) const;

 private:
  std::vector<DesignVariable> variables_;
  std::vector<config::Json::json_pointer> pointers_;
  std::vector<std::vector<config::FieldStep>> steps_;  // the same paths, for config::SetNumber
  config::SourceMap sources_;                          // every variable's path: "design vector"
  config::Config base_;
  std::vector<double> start_;
};

}  // namespace dctsync::optimize
