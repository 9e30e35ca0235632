#include "reports/calibrate/calibrate_json.hpp"

#include "reports/io/envelope.hpp"
#include "sim/config/json_number.hpp"

namespace dctsync::reports {

using config::NumberOrNull;
namespace cal = optimize::calibration;

namespace {

Json SignalsJson(const std::vector<cal::SignalFit>& signals) {
  Json out = Json::object();
  for (const auto& s : signals)
    out[s.signal] = {{"fitted", s.fitted}, {"samples", s.samples}, {"rms_before", NumberOrNull(s.rms_before)},
                     {"rms_after", NumberOrNull(s.rms_after)}};
  return out;
}

}  // namespace

Json CalibrateJson(const config::Config& config, const cal::CalibrationResult& result) {
  Json out = Envelope(config);
  Json estimates = Json::object();
  for (const auto& e : result.estimates)
    estimates[e.path] = {{"value", e.value},
                         {"nominal", e.nominal},
                         {"factor_on_list", e.is_factor},
                         {"std_error", NumberOrNull(e.std_error)},
                         {"ci95", {e.ci95_low, e.ci95_high}},
                         {"identifiable", e.identifiable},
                         {"at_bound", e.at_bound}};
  out["estimates"] = estimates;
  Json correlation = Json::array();
  for (const auto& row : result.correlation) {
    Json r = Json::array();
    for (double v : row) r.push_back(NumberOrNull(v));
    correlation.push_back(r);
  }
  Json names = Json::array();
  for (const auto& e : result.estimates) names.push_back(e.path);
  out["parameters"] = names;
  out["correlation"] = correlation;
  out["singular_values"] = result.uncertainty.singular_values;
  out["unidentifiable"] = result.uncertainty.unidentifiable;
  out["uncertainty"] = {{"ok", result.uncertainty.ok},
                        {"message", result.uncertainty.message},
                        {"residuals", result.residuals},
                        {"degrees_of_freedom", result.uncertainty.degrees_of_freedom},
                        {"residual_variance", NumberOrNull(result.uncertainty.residual_variance)},
                        {"objective_before", NumberOrNull(result.objective_before)},
                        {"objective_after", NumberOrNull(result.objective_after)}};
  Json experiments = Json::array(), holdout = Json::array();
  for (const auto& f : result.experiments) {
    const auto& e = f.experiment;
    Json item = {{"file", e.params.file},
                 {"kind", e.params.kind == sim::ExperimentKind::kOpenLoop ? "open_loop" : "coast_down"},
                 {"holdout", e.params.holdout},
                 {"oil_temperature_C", e.oil_temperature_C},
                 {"rows", e.log.t_s.size()},
                 {"simulation_before", f.before.ok ? "ok" : f.before.message},
                 {"simulation_after", f.after.ok ? "ok" : f.after.message},
                 {"signals", SignalsJson(f.signals)}};
    (e.params.holdout ? holdout : experiments).push_back(item);
  }
  out["experiments"] = experiments;
  out["holdout"] = holdout;
  const auto& s = result.solver;
  out["solver"] = {{"algorithm", s.algorithm},
                   {"status", std::string(optimize::ToString(s.status))},
                   {"message", s.message},
                   {"evaluations", s.evaluations},
                   {"failed_evaluations", s.failed_evaluations},
                   {"starts", s.starts.size()},
                   {"best_start", s.best_start},
                   {"polish_steps", result.polish_steps},
                   {"wall_s", s.wall_s}};
  out["seed"] = result.seed;
  out["wall_s"] = result.wall_s;
  return out;
}

}  // namespace dctsync::reports
