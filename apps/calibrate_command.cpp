// `dctsync calibrate`: fit plant leaves to measured logs (calibrate section); write calibrate.json,
// calibrated_config.json and calibrate.html.

#include <cmath>
#include <cstdio>
#include <memory>

#include "apps/cli_common.hpp"
#include "apps/entry/progress_line.hpp"
#include "optimize/solver/algorithms.hpp"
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
optimize::ProgressCallback StderrProgress(int budget, std::shared_ptr<ProgressLine> line) {
  auto last_shown_s = std::make_shared<double>(-1.0);
  return [=](const optimize::Progress& p) {
    if (p.elapsed_s - *last_shown_s < 0.5 && p.elapsed_s >= *last_shown_s) return true;
    *last_shown_s = p.elapsed_s;
    const std::string best = std::isfinite(p.best_objective) ? config::FormatNumber(p.best_objective, 4) : "-";
    char text[160];
    std::snprintf(text, sizeof text, "dctsync calibrate: %d/%d evaluations, best chi2 %s, %.0f s", p.evaluations, budget,
                  best.c_str(), p.elapsed_s);
    line->Show(text);
    return true;
  };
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
      const auto line = std::make_shared<ProgressLine>();
      CalibrateProgressFactory progress;
      if (ShowProgress(*options))
        progress = [line](const config::Config& base) { return StderrProgress(base.calibrate.solver.max_evaluations, line); };
      const auto folder = OutputFolder(*options, "calibrate");
      RunOutput output = RunCalibrateCommand(Request(with_flags), folder, progress);
      line->End();
      return Finish(folder, output);
    };
  });
}

}  // namespace dctsync::apps
