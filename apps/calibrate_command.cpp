// `dctsync calibrate`: fit plant leaves to measured logs (calibrate section); write calibrate.json,
// calibrated_config.json and calibrate.html.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "optimize/calibration/calibration_run.hpp"
#include "optimize/solver/algorithms.hpp"
#include "reports/calibrate/calibrate_html.hpp"
#include "reports/calibrate/calibrate_json.hpp"
#include "reports/io/atomic_file.hpp"
#include "sim/config/format.hpp"

namespace dctsync::apps {

namespace {

// The command-line flags of `calibrate`; each becomes a --set so the configuration rules check it.
struct CalibrateFlags {
  std::optional<std::string> solver;
  std::optional<int> max_evaluations;
  std::optional<std::uint64_t> seed;

  std::vector<std::string> AsSets() const {
    std::vector<std::string> sets;
    if (solver) sets.push_back("calibrate.solver.algorithm=\"" + *solver + "\"");
    if (max_evaluations) sets.push_back("calibrate.solver.max_evaluations=" + std::to_string(*max_evaluations));
    if (seed) sets.push_back("calibrate.seed=" + std::to_string(*seed));
    return sets;
  }
};

// Shows the evaluations, the best χ² and the elapsed time on one stderr line, at most twice a second.
optimize::ProgressCallback StderrProgress(int budget) {
  auto last_shown_s = std::make_shared<double>(-1.0);
  return [=](const optimize::Progress& p) {
    if (p.elapsed_s - *last_shown_s < 0.5 && p.elapsed_s >= *last_shown_s) return true;
    *last_shown_s = p.elapsed_s;
    const std::string best = std::isfinite(p.best_objective) ? config::FormatNumber(p.best_objective) : "-";
    std::fprintf(stderr, "\rdctsync calibrate: %d/%d evaluations, best chi2 %s, %.0f s\033[K", p.evaluations, budget,
                 best.c_str(), p.elapsed_s);
    return true;
  };
}

int RunCalibrateCommand(const CommonOptions& common) {
  namespace cal = optimize::calibration;
  const auto base = LoadConfig(common).config;
  const auto experiments = cal::LoadExperiments(base);
  const cal::CalibrationParameters parameters(cal::ParametersToFit(base, experiments), base, "calibrate.parameters");
  const auto progress = ShowProgress(common) ? StderrProgress(base.calibrate.solver.max_evaluations) : optimize::ProgressCallback{};
  const auto result = cal::RunCalibration(base, parameters, experiments, progress);
  if (progress) std::cerr << "\n";
  const auto folder = OutputFolder(common, "calibrate");
  reports::WriteOutputs(folder, {{"calibrate.json", reports::CalibrateJson(base, result).dump(2) + "\n"},
                                 {"calibrated_config.json", result.calibrated_leaves.dump(2) + "\n"},
                                 {"calibrate.html", reports::CalibrateHtml(result)}});
  for (const auto& e : result.estimates)
    std::cerr << "dctsync calibrate: " << e.path << " = " << config::FormatNumber(e.value)
              << (e.identifiable ? " [" + config::FormatNumber(e.ci95_low) + ", " + config::FormatNumber(e.ci95_high) + "] (95 %)"
                                 : std::string(" (not identifiable)"))
              << (e.at_bound ? " at a bound" : "") << "\n";
  for (const auto& u : result.uncertainty.unidentifiable) std::cerr << "dctsync calibrate: " << u << "\n";
  std::cerr << "dctsync calibrate: " << result.solver.algorithm << " " << optimize::ToString(result.solver.status)
            << ", chi2 " << config::FormatNumber(result.objective_before) << " -> "
            << config::FormatNumber(result.objective_after) << ", " << result.solver.evaluations << " evaluations in "
            << config::FormatNumber(result.wall_s) << " s; wrote " << (folder / "calibrate.json").string()
            << ", calibrated_config.json, calibrate.html\n";
  const bool usable = optimize::IsUsable(result.solver.status) && result.uncertainty.ok;
  if (!usable) std::cerr << "dctsync calibrate: the fit is not usable: " << result.solver.message << "; " << result.uncertainty.message << "\n";
  return usable ? kSuccess : kResultFailure;
}

}  // namespace

void RegisterCalibrateCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  auto flags = std::make_shared<CalibrateFlags>();
  CLI::App* command = app.add_subcommand(
      "calibrate", "Fit plant parameters to measured logs (calibrate section), with their uncertainty");
  AddCommonOptions(*command, *options);
  std::string algorithms;
  for (const auto& name : optimize::SupportedAlgorithms()) algorithms += (algorithms.empty() ? "" : ", ") + name;
  command->add_option("--solver", flags->solver, "Optimizer (calibrate.solver.algorithm): " + algorithms)->type_name("NAME");
  command->add_option("--max-evals", flags->max_evaluations, "Evaluation budget (calibrate.solver.max_evaluations)")
      ->type_name("N");
  command->add_option("--seed", flags->seed, "The seed of the multi-start draws (calibrate.seed)")->type_name("S");
  command->callback([options, flags, &selected] {
    selected = [options, flags] {
      CommonOptions with_flags = *options;
      for (const auto& s : flags->AsSets()) with_flags.sets.push_back(s);
      return RunCalibrateCommand(with_flags);
    };
  });
}

}  // namespace dctsync::apps
