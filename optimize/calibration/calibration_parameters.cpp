#include "optimize/calibration/calibration_parameters.hpp"

#include <algorithm>

#include "optimize/tuning/design_vector.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/json_path.hpp"

namespace dctsync::optimize::calibration {

using config::FormatNumber;
using config::InputError;
using config::Json;

namespace {

// The path without a trailing "[i]": the leaf a JSON patch must carry whole.
std::string LeafOfPath(const std::string& path) {
  const auto bracket = path.rfind('[');
  return bracket != std::string::npos && path.back() == ']' ? path.substr(0, bracket) : path;
}

}  // namespace

CalibrationParameters::CalibrationParameters(std::vector<sim::CalibrateParameterParams> specs, const config::Config& base,
                                             const std::string& field) {
  const Json dump = config::WriteJson(base);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    BoundParameter p;
    p.spec = std::move(specs[i]);
    const std::string where = field + "[" + std::to_string(i) + "]";
    const std::string& path = p.spec.path;
    if (path.rfind("plant.", 0) != 0)
      throw InputError(where + ".path = \"" + path + "\"; must name a plant leaf (plant.…; see `dctsync config --dump`)");
    Json::json_pointer pointer;
    try {
      pointer = config::PointerOfPath(path);
    } catch (const Json::exception&) {
      throw InputError(where + ".path = \"" + path + "\"; is not a configuration path");
    }
    if (!dump.contains(pointer))
      throw InputError(where + ".path = \"" + path + "\"; no such configuration field (see `dctsync config --dump`)");
    const Json& value = dump.at(pointer);
    if (value.is_array() && !value.empty() && std::all_of(value.begin(), value.end(), [](const Json& v) { return v.is_number(); })) {
      p.is_factor = true;
      p.nominal = 1.0;
      for (std::size_t k = 0; k < value.size(); ++k) {
        p.list_nominal.push_back(value[k].get<double>());
        p.steps.push_back(config::SplitPath(path + "[" + std::to_string(k) + "]", where));
      }
    } else if (value.is_number()) {
      p.nominal = value.get<double>();
      p.steps.push_back(config::SplitPath(path, where));
    } else {
      throw InputError(where + ".path = \"" + path + "\"; the field is not numeric (" + value.dump() + ")");
    }
    config::Config probe = base;
    if (!config::SetNumber(probe, p.steps.front(), p.is_factor ? p.list_nominal.front() : p.nominal, path))
      throw InputError(where + ".path = \"" + path + "\"; no such numeric configuration field");
    if (p.nominal < p.spec.min || p.nominal > p.spec.max)
      throw InputError(where + ": the nominal value of " + path + " = " + FormatNumber(p.nominal) +
                       (p.is_factor ? " (a factor on the list)" : "") + " is outside [min, max] = [" +
                       FormatNumber(p.spec.min) + ", " + FormatNumber(p.spec.max) + "]; the bounds must include it");
    for (std::size_t j = 0; j < parameters_.size(); ++j)
      if (parameters_[j].spec.path == path)
        throw InputError(where + ".path = \"" + path + "\"; is already fitted by " + field + "[" + std::to_string(j) + "]");
    sources_[path] = "calibration";
    parameters_.push_back(std::move(p));
  }
}

std::vector<double> CalibrationParameters::Nominal() const {
  std::vector<double> theta;
  for (const auto& p : parameters_) theta.push_back(p.nominal);
  return theta;
}

config::Config CalibrationParameters::Apply(const config::Config& base, const std::vector<double>& theta) const {
  config::ResolvedConfig resolved{base, sources_};
  for (std::size_t i = 0; i < parameters_.size(); ++i) {
    const auto& p = parameters_[i];
    for (std::size_t k = 0; k < p.steps.size(); ++k)
      config::SetNumber(resolved.config, p.steps[k], p.is_factor ? theta[i] * p.list_nominal[k] : theta[i], p.spec.path);
  }
  config::Validate(resolved.config, "", resolved.sources);
  config::ResolveDerivedFields(resolved);
  return resolved.config;
}

Json CalibrationParameters::LeavesJson(const config::Config& calibrated) const {
  const Json dump = config::WriteJson(calibrated);
  Json out = Json::object();
  for (const auto& p : parameters_) {
    const auto pointer = config::PointerOfPath(LeafOfPath(p.spec.path));
    out[pointer] = dump.at(pointer);
  }
  return out;
}

}  // namespace dctsync::optimize::calibration
