// `dctsync tune`: tune the transport PID and the manual synchronization controller over the
// tuning set; write tune.json and the gain tables.

#include <cmath>
#include <cstdio>
#include <memory>

#include "apps/cli_common.hpp"
#include "apps/entry/progress_line.hpp"
#include "optimize/solver/algorithms.hpp"
#include "sim/config/format.hpp"

namespace dctsync::apps {

namespace {

// The command-line flags of `tune`; each becomes a --set so the configuration rules check it.
struct TuneFlags {
  std::optional<std::string> solver;
  std::optional<int> max_evaluations;
  std::optional<std::uint64_t> seed;
  std::optional<int> pareto_points;

  std::vector<std::string> AsSets() const {
    std::vector<std::string> sets;
    if (solver) sets.push_back("tune.solver=\"" + *solver + "\"");
    if (max_evaluations) sets.push_back("tune.max_evaluations=" + std::to_string(*max_evaluations));
    if (seed) sets.push_back("seed=" + std::to_string(*seed));
    if (pareto_points) sets.push_back("tune.pareto_points=" + std::to_string(*pareto_points));
    return sets;
  }
};

// Shows the operating point, the tune of the ensemble, the solve of the case generation, its evaluations
// and time (each tune's budget: `budget` evaluations, `time_limit_s`), best objective, the
// best point's worst case (and its first unclean engagement), elapsed time and an estimate of the
// rest on one stderr line, at most twice a second.
optimize::TuneProgressCallback StderrProgress(int budget, double time_limit_s, std::shared_ptr<ProgressLine> line) {
  auto last_shown_s = std::make_shared<double>(-1.0);
  return [=](const optimize::TuneProgress& t) {
    const optimize::Progress& p = t.solver;
    const double elapsed_s = t.elapsed_before_s + p.elapsed_s;
    if (elapsed_s - *last_shown_s < 0.5 && elapsed_s >= *last_shown_s) return true;
    *last_shown_s = elapsed_s;
    const int evaluations = t.evaluations_before + p.evaluations;
    const double rate = evaluations / std::max(elapsed_s, 1e-9);
    const double left_s = std::min(time_limit_s - elapsed_s, (budget - evaluations) / std::max(rate, 1e-9));
    const std::string best = std::isfinite(p.best_objective) ? config::FormatNumber(p.best_objective, 4) : "-";
    const std::string worst = t.worst_case.empty()
                                  ? "-"
                                  : t.worst_case + " " + config::FormatNumber(t.worst_case_objective, 4) +
                                        (t.unclean.empty() ? ", all clean" : ", unclean: " + t.unclean);
    char text[256];
    std::snprintf(text, sizeof text,
                  "dctsync tune: point %d/%d, tune %d/%d, solve %d/%d on %d cases, %d/%d evaluations, %.0f s, "
                  "~%.0f s left, best %s, worst case ",
                  t.point + 1, t.points, t.member + 1, t.members, t.round + 1, t.rounds, t.tuning_cases, evaluations,
                  budget, elapsed_s, std::max(0.0, left_s), best.c_str());
    line->Show(text + worst);
    return true;
  };
}

}  // namespace

void RegisterTuneCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  auto flags = std::make_shared<TuneFlags>();
  CLI::App* command = app.add_subcommand(
      "tune", "Tune the transport PID gains and the manual synchronization controller over simulated scenarios");
  AddCommonOptions(*command, *options);
  std::string algorithms;
  for (const auto& name : optimize::SupportedAlgorithms()) algorithms += (algorithms.empty() ? "" : ", ") + name;
  command->add_option("--solver", flags->solver, "Optimizer (tune.solver): " + algorithms)->type_name("NAME");
  command->add_option("--max-evals", flags->max_evaluations,
                      "Evaluation budget, shared by the ensemble's tunes (tune.max_evaluations)")
      ->type_name("N");
  command->add_option("--seed", flags->seed, "The seed of every random draw (seed)")->type_name("S");
  command->add_option("--pareto", flags->pareto_points,
                      "Points of the front engagement time vs end-stop speed (tune.pareto_points)")
      ->type_name("N");
  command->callback([options, flags, &selected] {
    selected = [options, flags] {
      CommonOptions with_flags = *options;
      for (const auto& set : flags->AsSets()) with_flags.sets.push_back(set);
      const auto line = std::make_shared<ProgressLine>();
      TuneProgressFactory progress;
      if (ShowProgress(*options))
        progress = [line](const config::Config& base) {
          return StderrProgress(base.tune.max_evaluations / base.tune.ensemble, base.tune.max_time_s / base.tune.ensemble, line);
        };
      const auto folder = OutputFolder(*options, "tune");
      RunOutput output = RunTuneCommand(Request(with_flags), folder, progress);
      line->End();
      return Finish(folder, output);
    };
  });
}

}  // namespace dctsync::apps
