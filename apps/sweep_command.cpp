// `dctsync sweep`: a parameter study over config leaves (grid, Monte Carlo, Latin hypercube,
// one-at-a-time) on every core, sharded or on MPI ranks; `--merge` joins shard folders.

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "apps/cli_common.hpp"
#include "optimize/sweep/merge.hpp"
#include "optimize/sweep/mpi_world.hpp"
#include "optimize/sweep/sweep_run.hpp"
#include "reports/html/csv_table.hpp"
#include "reports/io/atomic_file.hpp"
#include "reports/sweep/sweep_html.hpp"
#include "reports/sweep/sweep_summary.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_limits.hpp"

namespace dctsync::apps {
namespace {

namespace sw = optimize::sweep;

struct SweepFlags {
  std::optional<int> jobs;
  bool resume = false;
  std::optional<std::string> shard;
  std::vector<std::string> merge;
};

// Shows cases done, cases per second, time left and failures on one stderr line, 4 times a second.
std::function<void(const sw::SweepProgress&)> StderrProgress() {
  auto last_s = std::make_shared<double>(-1.0);
  return [last_s](const sw::SweepProgress& p) {
    const bool last = p.done_cases == p.total_cases;
    if (!last && p.elapsed_s - *last_s < 0.25) return;
    *last_s = p.elapsed_s;
    const double rate = p.run_cases / std::max(p.elapsed_s, 1e-9);
    std::fprintf(stderr, "\rdctsync sweep: %zu/%zu cases, %.1f cases/s, ~%.0f s left, %zu failed rows   ", p.done_cases,
                 p.total_cases, rate, (p.total_cases - p.done_cases) / std::max(rate, 1e-9), p.failed_rows);
  };
}

// Writes summary.json and sweep.html from results.csv as it is on disk; returns the summary.
config::Json WriteSummaryAndReport(const std::filesystem::path& folder, const config::Json& config,
                                   const reports::SweepTiming& timing) {
  const auto results = reports::html::ParseCsv(config::ReadInputFile(folder / sw::kResultsFile), (folder / sw::kResultsFile).string());
  const config::Json summary = reports::SweepSummaryJson(results, config, timing);
  reports::WriteOutputs(folder, {{"summary.json", summary.dump(2) + "\n"}, {"sweep.html", reports::SweepHtml(results, summary)}});
  return summary;
}

int Finish(const config::Json& summary, const std::filesystem::path& folder) {
  std::cerr << "dctsync sweep: " << summary.at("cases").get<std::size_t>() << " cases, "
            << summary.at("failed").get<std::size_t>() << " failed, "
            << config::FormatNumber(summary.at("cases_per_s").get<double>()) << " cases/s; wrote "
            << (folder / sw::kResultsFile).string() << ", summary.json, sweep.html\n";
  return summary.at("failed").get<std::size_t>() > 0 ? kResultFailure : kSuccess;
}

int Merge(const CommonOptions& options, const std::vector<std::string>& dirs) {
  const auto out = OutputFolder(options, "sweep");
  std::vector<std::filesystem::path> shards(dirs.begin(), dirs.end());
  sw::MergeShards(shards, out, reports::WriteFileAtomically);
  reports::SweepTiming timing;  // the shards ran side by side: the longest one's wall time
  for (const auto& shard : shards)
    if (std::filesystem::is_regular_file(shard / "summary.json")) {
      const auto s = config::ParseJsonText(config::ReadInputFile(shard / "summary.json"), (shard / "summary.json").string());
      timing.wall_s = std::max(timing.wall_s, s.value("wall_s", 0.0));
      timing.cases_run += s.value("cases_run", std::size_t{0});
    }
  const auto run = config::ParseJsonText(config::ReadInputFile(out / sw::kRunFile), (out / sw::kRunFile).string());
  return Finish(WriteSummaryAndReport(out, run.at("config"), timing), out);
}

int Sweep(const CommonOptions& options, const SweepFlags& flags) {
  const sw::MpiWorld world = sw::CurrentMpiWorld();
  sw::SweepRunOptions run;
  if (flags.shard) run.shard = sw::ParseShard(*flags.shard);
  run.jobs = flags.jobs.value_or(0);
  run.resume = flags.resume;
  const sw::SweepSetup setup = sw::PrepareSweep({std::nullopt, options.config_file, options.sets});
  if (world.rank == 0 && ShowProgress(options)) run.progress = StderrProgress();
  const auto folder = OutputFolder(options, "sweep");
  const sw::SweepRunSummary done = sw::RunSweep(setup, folder, run, reports::WriteFileAtomically);
  if (run.progress) std::cerr << "\n";
  if (!done.writer) return kSuccess;
  return Finish(WriteSummaryAndReport(folder, config::WriteJson(setup.base), {done.wall_s, done.run_cases}), folder);
}

// MPI is started for the command and stopped however it ends.
struct MpiSession {
  MpiSession() { sw::StartMpi(nullptr, nullptr); }
  ~MpiSession() { sw::StopMpi(); }
};

}  // namespace

void RegisterSweepCommand(CLI::App& app, CommandBody& selected) {
  auto options = std::make_shared<CommonOptions>();
  auto flags = std::make_shared<SweepFlags>();
  CLI::App* command = app.add_subcommand(
      "sweep", "Parameter study over config leaves (config section `sweep`): results.csv, summary.json, sweep.html");
  AddCommonOptions(*command, *options);
  auto* jobs = command->add_option("--jobs", flags->jobs, "Threads per process (default: all cores)")
                   ->type_name("N")
                   ->check(CLI::Range(1, 4096));
  auto* resume = command->add_flag("--resume", flags->resume,
                                   "Continue a killed run of the same configuration in --out (keeps its complete cases)");
  auto* shard = command->add_option("--shard", flags->shard, "Run every N-th case from case I (0 <= I < N)")->type_name("I/N");
  command->add_option("--merge", flags->merge, "Join the results of shard folders into --out")
      ->type_name("DIR...")
      ->excludes(jobs)
      ->excludes(resume)
      ->excludes(shard);
  command->callback([options, flags, &selected] {
    selected = [options, flags] {
      if (!flags->merge.empty()) return Merge(*options, flags->merge);
      MpiSession mpi;
      try {
        return Sweep(*options, *flags);
      } catch (const config::InputError&) {
        if (sw::CurrentMpiWorld().rank == 0) throw;
        return static_cast<int>(kBadInput);  // rank 0 reports it
      }
    };
  });
}

}  // namespace dctsync::apps
