#include "optimize/tuning/design_vector.hpp"

#include <cmath>

#include "sim/config/config_loader.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/json_path.hpp"

namespace dctsync::optimize {

using config::FormatNumber;
using config::InputError;
using config::Json;
using config::PointerOfPath;

DesignVector::DesignVector(std::vector<DesignVariable> variables, const config::Config& base, const std::string& field)
    : variables_(std::move(variables)), base_(base) {
  const Json base_json = config::WriteJson(base);
  for (std::size_t i = 0; i < variables_.size(); ++i) {
    auto& v = variables_[i];
    const std::string where = field + "[" + std::to_string(i) + "]";
    Json::json_pointer pointer;
    try {
      pointer = PointerOfPath(v.path);
    } catch (const Json::exception&) {
      throw InputError(where + ".path = \"" + v.path + "\"; is not a configuration path");
    }
    if (!base_json.contains(pointer))
      throw InputError(where + ".path = \"" + v.path + "\"; no such configuration field (see `dctsync config --dump`)");
    const Json& value = base_json.at(pointer);
    if (!value.is_number_float() && !value.is_number_integer())
      throw InputError(where + ".path = \"" + v.path + "\"; the field is not numeric (" + value.dump() + ")");
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper))
      throw InputError(where + ": bounds [" + FormatNumber(v.lower) + ", " + FormatNumber(v.upper) + "]; must be finite");
    if (v.lower > v.upper)
      throw InputError(where + ".lower = " + FormatNumber(v.lower) + " > upper = " + FormatNumber(v.upper) +
                       "; must be <= upper");
    const double start = value.get<double>();
    if (start < v.lower || start > v.upper)
      throw InputError(where + ": the start value of " + v.path + " = " + FormatNumber(start) + " is outside [" +
                       FormatNumber(v.lower) + ", " + FormatNumber(v.upper) + "]");
    if (v.scale == 0.0) v.scale = v.upper - v.lower;
    std::vector<config::FieldStep> steps;
    config::Config probe = base;
    try {
      steps = config::SplitPath(v.path, where);
    } catch (const InputError&) {
      throw InputError(where + ".path = \"" + v.path + "\"; is not a configuration path");
    }
    if (!config::SetNumber(probe, steps, start, v.path))
      throw InputError(where + ".path = \"" + v.path + "\"; no such numeric configuration field");
    pointers_.push_back(pointer);
    steps_.push_back(std::move(steps));
    start_.push_back(start);
  }
  for (const auto& v : variables_) sources_[v.path] = "design vector";
}

config::Config DesignVector::ApplyTo(const config::Config& base, const std::vector<double>& x) const {
  config::ResolvedConfig resolved{base, sources_};
  for (std::size_t i = 0; i < steps_.size(); ++i) config::SetNumber(resolved.config, steps_[i], x[i], variables_[i].path);
  // Only the variables count as given: derived fields (e.g. the transport gains) follow them.
  config::Validate(resolved.config, "", resolved.sources);
  config::ResolveDerivedFields(resolved);
  return resolved.config;
}

std::vector<double> DesignVector::Read(const config::Config& config) const {
  const Json j = config::WriteJson(config);
  std::vector<double> x;
  for (const auto& p : pointers_) x.push_back(j.at(p).get<double>());
  return x;
}

}  // namespace dctsync::optimize
