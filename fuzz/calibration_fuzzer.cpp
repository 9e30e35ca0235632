// The calibration logs: one experiment of the calibrate section (its column map, units, kind,
// fit, noise) and its measured-log CSV, read as `dctsync calibrate` reads them (the --set
// resolve, LoadExperiments, the default parameters bound to the base), then the first step of
// the fit: the residuals at the base plant (the log replayed on the plant).
//
// Input: the experiment's JSON object, a line "====", then the CSV; without that line the input
// is the CSV of an experiment fitting measured_position_m with the default column names. The
// experiment's `file` is always the scratch file holding the CSV.
// Properties: every log kept has strictly increasing finite times and one value per row for each
// signal it has, and every signal the fit or the kind needs; the residuals, when the replay
// succeeds, are finite, one per finite fitted sample and one per prior.

#include <cmath>
#include <fstream>
#include <set>

#include "fuzz/config_round_trip.hpp"
#include "optimize/calibration/calibration_run.hpp"
#include "optimize/calibration/residual_model.hpp"

namespace {

using namespace dctsync;
namespace cal = optimize::calibration;

const char* const kDefaultExperiment = R"({"fit": ["measured_position_m"], "noise": {"measured_position_m": 1e-5}})";

void RequireWellFormed(const cal::Experiment& e) {
  const auto& t = e.log.t_s;
  fuzz::Require(t.size() >= 2, e.field + ": a log of fewer than 2 rows is kept");
  for (std::size_t k = 0; k < t.size(); ++k)
    fuzz::Require(std::isfinite(t[k]) && (k == 0 || t[k] > t[k - 1]), e.field + ": the kept times do not increase strictly");
  for (std::size_t s = 0; s < sim::kLogSignals.size(); ++s) {
    const auto& values = e.log.signals[s];
    fuzz::Require(values.empty() || values.size() == t.size(), e.field + ": signal " + sim::kLogSignals[s] + " has not one value per row");
  }
  for (const auto& signal : e.params.fit) fuzz::Require(e.log.Has(signal), e.field + ": fitted signal " + signal + " is not in the kept log");
  if (e.params.kind == sim::ExperimentKind::kOpenLoop)
    fuzz::Require(e.log.Has("p1_req_Pa") && e.log.Has("p2_req_Pa"), e.field + ": an open-loop log is kept without its requests");
}

}  // namespace

DCTSYNC_FUZZ_TARGET(calibration) {
  const std::string input = fuzz::AsText(data, size);
  const auto separator = input.find("\n====\n");
  const std::string experiment = separator == std::string::npos ? kDefaultExperiment : input.substr(0, separator);
  const std::string csv = separator == std::string::npos ? input : input.substr(separator + 6);
  const auto log_path = fuzz::ScratchFolder() / "log.csv";
  std::ofstream(log_path, std::ios::binary) << csv;

  config::ConfigRequest request;
  request.sets = {"calibrate.experiments=[" + experiment + "]",
                  "calibrate.experiments[0].file=" + config::Json(log_path.string()).dump()};
  const auto resolved = fuzz::TryResolve(request);
  if (!resolved) return 0;
  fuzz::RequireRoundTrip(*resolved);
  const config::Config& base = resolved->config;
  try {
    const auto experiments = cal::LoadExperiments(base);
    for (const auto& e : experiments) RequireWellFormed(e);
    const cal::CalibrationParameters parameters(cal::ParametersToFit(base, experiments), base, "calibrate.parameters");
    const cal::ResidualModel model(base, experiments, parameters);
    // One row per finite sample of each fitted signal, counted from the log, then one per prior.
    std::size_t expected_rows = 0;
    for (const auto& e : model.experiments()) {
      const std::set<std::string> fitted(e.params.fit.begin(), e.params.fit.end());
      for (const auto& signal : fitted)
        for (double v : e.log.Signal(signal)) expected_rows += std::isfinite(v) ? 1 : 0;
    }
    for (const auto& p : parameters.parameters()) expected_rows += p.spec.prior_mean ? 1 : 0;
    fuzz::Require(model.size() == expected_rows, "the residual rows are not one per finite fitted sample and prior");
    std::vector<double> r;
    if (model.Residuals(parameters.Nominal(), r)) {
      fuzz::Require(r.size() == expected_rows, "the replay gives not one residual per row");
      for (double v : r) fuzz::Require(std::isfinite(v), "a residual of a successful replay is not finite");
    }
  } catch (const config::InputError&) {  // a bad log or column map (exit 2 for the user)
  }
  return 0;
}
