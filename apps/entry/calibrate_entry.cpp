#include "apps/entry/entry_points.hpp"
#include "optimize/calibration/calibration_run.hpp"
#include "reports/calibrate/calibrate_html.hpp"
#include "reports/calibrate/calibrate_json.hpp"
#include "sim/config/format.hpp"

namespace dctsync::apps {
namespace {

using config::FormatNumber;

// The closing lines: each estimate with its interval, the unidentifiable ones, the solve.
std::vector<std::string> CalibrateMessages(const optimize::calibration::CalibrationResult& result,
                                           const std::filesystem::path& folder) {
  std::vector<std::string> lines;
  for (const auto& e : result.estimates)
    lines.push_back("dctsync calibrate: " + e.path + " = " + FormatNumber(e.value) +
                    (e.identifiable ? " [" + FormatNumber(e.ci95_low) + ", " + FormatNumber(e.ci95_high) + "] (95 %)"
                                    : std::string(" (not identifiable)")) +
                    (e.at_bound ? " at a bound" : ""));
  for (const auto& u : result.uncertainty.unidentifiable) lines.push_back("dctsync calibrate: " + u);
  lines.push_back("dctsync calibrate: " + result.solver.algorithm + " " + std::string(optimize::ToString(result.solver.status)) +
                  ", chi2 " + FormatNumber(result.objective_before) + " -> " + FormatNumber(result.objective_after) + ", " +
                  std::to_string(result.solver.evaluations) + " evaluations in " + FormatNumber(result.wall_s) +
                  " s; wrote " + (folder / "calibrate.json").string() + ", calibrated_config.json, calibrate.html");
  return lines;
}

}  // namespace

RunOutput RunCalibrateCommand(const config::ConfigRequest& request, const std::filesystem::path& folder,
                              const CalibrateProgressFactory& progress) {
  namespace cal = optimize::calibration;
  const auto base = ResolveRequest(request).config;
  const auto experiments = cal::LoadExperiments(base);
  const cal::CalibrationParameters parameters(cal::ParametersToFit(base, experiments), base, "calibrate.parameters");
  const auto result = cal::RunCalibration(base, parameters, experiments,
                                          progress ? progress(base) : optimize::ProgressCallback{});
  RunOutput output;
  output.documents = {{"calibrate.json", reports::CalibrateJson(base, result)},
                      {"calibrated_config.json", result.calibrated_leaves}};
  output.files = {{"calibrate.html", reports::CalibrateHtml(result)}};
  output.messages = CalibrateMessages(result, folder);
  const bool usable = optimize::IsUsable(result.solver.status) && result.uncertainty.ok;
  if (!usable)
    output.messages.push_back("dctsync calibrate: the fit is not usable: " + result.solver.message + "; " +
                              result.uncertainty.message);
  output.status = usable ? kSuccess : kResultFailure;
  return output;
}

}  // namespace dctsync::apps
