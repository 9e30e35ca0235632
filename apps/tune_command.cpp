// `dctsync tune`: tune the transport PID and the manual synchronization controller over the
// tuning set; write tune.json and the gain tables.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "optimize/solver/algorithms.hpp"
#include "optimize/tuning/tune_run.hpp"
#include "reports/io/atomic_file.hpp"
#include "reports/tune/gain_table.hpp"
#include "reports/tune/gain_table_header.hpp"
#include "reports/tune/tune_html.hpp"
#include "reports/tune/tune_json.hpp"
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
optimize::TuneProgressCallback StderrProgress(int budget, double time_limit_s) {
  auto last_shown_s = std::make_shared<double>(-1.0);
  return [=](const optimize::TuneProgress& t) {
    const optimize::Progress& p = t.solver;
    const double elapsed_s = t.elapsed_before_s + p.elapsed_s;
    if (elapsed_s - *last_shown_s < 0.5 && elapsed_s >= *last_shown_s) return true;
    *last_shown_s = elapsed_s;
    const int evaluations = t.evaluations_before + p.evaluations;
    const double rate = evaluations / std::max(elapsed_s, 1e-9);
    const double left_s = std::min(time_limit_s - elapsed_s, (budget - evaluations) / std::max(rate, 1e-9));
    const std::string best = std::isfinite(p.best_objective) ? config::FormatNumber(p.best_objective) : "-";
    const std::string worst = t.worst_case.empty()
                                  ? "-"
                                  : t.worst_case + " " + config::FormatNumber(t.worst_case_objective) +
                                        (t.unclean.empty() ? ", all clean" : ", unclean: " + t.unclean);
    std::fprintf(stderr,
                 "\rdctsync tune: point %d/%d, tune %d/%d, solve %d/%d on %d cases, %d/%d evaluations, best %s, "
                 "worst case %s, %.0f s, ~%.0f s left\033[K",
                 t.point + 1, t.points, t.member + 1, t.members, t.round + 1, t.rounds, t.tuning_cases, evaluations,
                 budget, best.c_str(), worst.c_str(), elapsed_s, std::max(0.0, left_s));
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
      for (const auto& s : flags->AsSets()) with_flags.sets.push_back(s);
      const auto base = LoadConfig(with_flags).config;
      const optimize::CaseResolver resolve = [&](const std::optional<std::string>& scenario,
                                                 const std::vector<std::string>& extra_sets) {
        CommonOptions at = with_flags;
        at.sets.insert(at.sets.end(), extra_sets.begin(), extra_sets.end());
        return LoadConfig(at, scenario).config;
      };
      const auto progress = ShowProgress(*options)
                                ? StderrProgress(base.tune.max_evaluations / base.tune.ensemble, base.tune.max_time_s / base.tune.ensemble)
                                : optimize::TuneProgressCallback{};
      const auto result = optimize::RunTune(base, resolve, progress);
      if (progress) std::cerr << "\n";
      const auto json = reports::TuneJson(result, base);
      const auto gain_table = reports::GainTableJson(result, base);
      const auto folder = OutputFolder(*options, "tune");
      const std::string version = json.at("dctsync_version").get<std::string>();
      reports::WriteOutputs(folder, {{"tune.json", json.dump(2) + "\n"},
                                     {"gain_table.csv", reports::GainTableCsv(result)},
                                     {"gain_table.md", reports::GainTableMarkdown(result)},
                                     {"gain_table.json", gain_table.dump(2) + "\n"},
                                     {"gain_table.h", reports::GainTableHeader(result, version)},
                                     {"tuned_config.json", reports::TunedConfigJson(result.points.front()).dump(2) + "\n"},
                                     {"tune.html", reports::TuneHtml(json, gain_table)}});
      for (const auto& p : result.points)
        std::cerr << "dctsync tune: " << p.summary.algorithm << " " << optimize::ToString(p.summary.status)
                  << ": objective " << config::FormatNumber(p.baseline.objective) << " (baseline) -> "
                  << config::FormatNumber(p.tuned.objective) << (p.tuned_usable ? "" : " (NOT usable: see tune.json)")
                  << ", " << p.summary.evaluations << " evaluations\n";
      std::cerr << "dctsync tune: " << result.evaluations << " evaluations in "
                << config::FormatNumber(result.wall_s) << " s ("
                << config::FormatNumber(result.evaluations / std::max(result.wall_s, 1e-9)) << " per s); wrote "
                << (folder / "gain_table.md").string() << ", gain_table.h, tuned_config.json, tune.json, tune.html\n";
      bool regressed = false;
      for (const auto& p : result.points) {
        const auto& v = p.validation;
        std::cerr << "dctsync tune: validation on " << v.cases.size() << " held-out cases: mean objective "
                  << config::FormatNumber(v.baseline_mean_objective) << " (baseline) -> "
                  << config::FormatNumber(v.tuned_mean_objective) << ", " << v.tuned_aggregate.cases_engaged_cleanly
                  << " engaged cleanly (baseline " << v.baseline_aggregate.cases_engaged_cleanly << ")\n";
        for (const auto& name : v.regressions) {
          std::cerr << "dctsync tune: FAILED validation case " << name
                    << ": the tuned controller does worse than the baseline there";
          for (const auto& l : v.lost_reruns)
            if (l.name == name)
              std::cerr << "; run to " << config::FormatNumber(l.duration_s) << " s, "
                        << (l.after_end_s ? "its last gear engages " +
                                                config::FormatNumber(std::round(1e4 * *l.after_end_s) / 10.0) +
                                                " ms after the case's end"
                                          : std::string("a gear still does not engage"));
          std::cerr << " (see tune.json validation)\n";
        }
        regressed = regressed || !v.regressions.empty();
      }
      return result.AllUsable() && !regressed ? kSuccess : kResultFailure;
    };
  });
}

}  // namespace dctsync::apps
