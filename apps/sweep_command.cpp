// `dctsync sweep`: a parameter study over config leaves (grid, Monte Carlo, Latin hypercube,
// one-at-a-time) on every core, sharded or on MPI ranks; `--merge` joins shard folders.

#include <cstdio>
#include <memory>

#include "apps/cli_common.hpp"
#include "apps/entry/progress_line.hpp"
#include "optimize/sweep/mpi_world.hpp"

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
std::function<void(const sw::SweepProgress&)> StderrProgress(std::shared_ptr<ProgressLine> line) {
  auto last_s = std::make_shared<double>(-1.0);
  return [last_s, line](const sw::SweepProgress& p) {
    const bool last = p.done_cases == p.total_cases;
    if (!last && p.elapsed_s - *last_s < 0.25) return;
    *last_s = p.elapsed_s;
    const double rate = p.run_cases / std::max(p.elapsed_s, 1e-9);
    char text[160];
    std::snprintf(text, sizeof text, "dctsync sweep: %zu/%zu cases, %.1f cases/s, ~%.0f s left, %zu failed rows",
                  p.done_cases, p.total_cases, rate, (p.total_cases - p.done_cases) / std::max(rate, 1e-9), p.failed_rows);
    line->Show(text, last);
  };
}

int Sweep(const CommonOptions& options, const SweepFlags& flags) {
  const sw::MpiWorld world = sw::CurrentMpiWorld();
  sw::SweepRunOptions run;
  if (flags.shard) run.shard = sw::ParseShard(*flags.shard);
  run.jobs = flags.jobs.value_or(0);
  run.resume = flags.resume;
  const auto line = std::make_shared<ProgressLine>();
  if (world.rank == 0 && ShowProgress(options)) run.progress = StderrProgress(line);
  const auto folder = OutputFolder(options, "sweep");
  const RunOutput output = RunSweepCommand(Request(options), folder, run);
  line->End();
  return Finish(folder, output);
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
      if (!flags->merge.empty()) {
        const auto out = OutputFolder(*options, "sweep");
        return Finish(out, RunSweepMerge({flags->merge.begin(), flags->merge.end()}, out));
      }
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
