#pragma once
// The commands as functions: resolve the configuration, run, and return the files and closing
// messages. The `dctsync` executable and the Python module both call these; neither parses
// options here nor prints.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "optimize/sweep/sweep_run.hpp"
#include "optimize/tuning/tune_run.hpp"
#include "reports/io/atomic_file.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"

namespace dctsync::apps {

/// Exit statuses of CONTRACTS.md.
enum ExitStatus : int { kSuccess = 0, kResultFailure = 1, kBadInput = 2, kInternalError = 3 };

/// What a command produced: its exit status, its files (complete, not yet written) and the lines
/// it prints on stderr when done.
struct RunOutput {
  int status = kSuccess;
  std::vector<reports::OutputFile> files;
  std::vector<std::string> messages;
  std::shared_ptr<const sim::plant::TraceRecorder> trace;  // simulate: the trace behind trace.csv
};

/// Writes `output.files` into `folder` atomically (created if missing).
void WriteRunOutput(const std::filesystem::path& folder, const RunOutput& output);

/// Returns the configuration of `request`, the built-in scenarios known; throws InputError.
config::ResolvedConfig ResolveRequest(const config::ConfigRequest& request);

/// `dctsync design`: design.json, design.md, design.html (a tune.json in `folder` marks its point).
RunOutput RunDesignCommand(const config::ConfigRequest& request, const std::filesystem::path& folder);

/// Options of `dctsync simulate`.
struct SimulateOptions {
  bool open_loop = false;   // the plant alone under scenario.pressure_profile
  bool record_trace = true;  // false: metrics.json only (no trace.csv)
};

/// `dctsync simulate`: metrics.json and trace.csv; throws InputError for an unknown scenario.
RunOutput RunSimulateCommand(const config::ConfigRequest& request, const SimulateOptions& options);

/// `dctsync reproduce`: reproduction.json, .md, .html; status 1 when a row fails.
RunOutput RunReproduceCommand(const config::ConfigRequest& request, const std::filesystem::path& folder);

/// Makes the progress callback of a tune once its configuration is resolved (empty: none).
using TuneProgressFactory = std::function<optimize::TuneProgressCallback(const config::Config& base)>;

/// `dctsync tune`: tune.json, the gain tables, tuned_config.json, tune.html; status 1 when a point
/// is not usable or a validation case regressed. Throws optimize::TuneStopped when progress stops it.
RunOutput RunTuneCommand(const config::ConfigRequest& request, const std::filesystem::path& folder,
                         const TuneProgressFactory& progress = {});

/// `dctsync sweep`: writes results.csv into `folder` as the cases finish, then summary.json and
/// sweep.html (the output's files stay empty); status 1 when a case failed.
RunOutput RunSweepCommand(const config::ConfigRequest& request, const std::filesystem::path& folder,
                          const optimize::sweep::SweepRunOptions& options);

/// `dctsync sweep --merge`: joins shard folders into `folder`.
RunOutput RunSweepMerge(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& folder);

}  // namespace dctsync::apps
