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

#include "optimize/solver/options.hpp"
#include "optimize/sweep/sweep_run.hpp"
#include "optimize/tuning/tune_run.hpp"
#include "reports/io/atomic_file.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"

namespace dctsync::apps {

/// Exit statuses of docs/formats.md.
enum ExitStatus : int { kSuccess = 0, kResultFailure = 1, kBadInput = 2, kInternalError = 3 };

/// A JSON file of a command, not yet rendered: config::JsonText gives its bytes.
struct JsonOutput {
  std::string name;
  config::Json document;
};

/// What a command produced: its exit status, its files (complete, not yet written: the JSON ones
/// as documents, the others as text) and the lines it prints on stderr when done.
struct RunOutput {
  int status = kSuccess;
  std::vector<JsonOutput> documents;
  std::vector<reports::OutputFile> files;
  std::vector<std::string> messages;
  std::shared_ptr<const sim::plant::TraceRecorder> trace;  // simulate: the trace behind trace.csv
};

/// Returns every file of `output` as it is written: the documents rendered, then the other files.
std::vector<reports::OutputFile> RenderedFiles(const RunOutput& output);

/// Writes every file of `output` into `folder` atomically (created if missing).
void WriteRunOutput(const std::filesystem::path& folder, const RunOutput& output);

/// Returns the configuration of `request`, the built-in scenarios known; throws InputError.
config::ResolvedConfig ResolveRequest(const config::ConfigRequest& request);

/// `dctsync design`: design.json, design.md, design.html (a tune.json in `folder` marks its point).
RunOutput RunDesignCommand(const config::ConfigRequest& request, const std::filesystem::path& folder);

/// Options of `dctsync simulate`.
struct SimulateOptions {
  bool open_loop = false;   // the plant alone under scenario.pressure_profile
  bool record_trace = true;  // false: metrics.json only (no trace.csv)
  int tooth_offsets = 0;     // closed loop: also run at this many dog-tooth offsets (metrics tooth_offsets)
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

/// Makes the progress callback of a calibration once its configuration is resolved (empty: none).
using CalibrateProgressFactory = std::function<optimize::ProgressCallback(const config::Config& base)>;

/// `dctsync calibrate`: calibrate.json, calibrated_config.json, calibrate.html; status 1 when the fit
/// is not usable. A progress callback that returns false ends the solve early (the fit is then
/// polished and analysed from where it stopped).
RunOutput RunCalibrateCommand(const config::ConfigRequest& request, const std::filesystem::path& folder,
                              const CalibrateProgressFactory& progress = {});

/// `dctsync sweep`: writes results.csv into `folder` as the cases finish, then summary.json and
/// sweep.html (the output's files stay empty); status 1 when a case failed.
RunOutput RunSweepCommand(const config::ConfigRequest& request, const std::filesystem::path& folder,
                          const optimize::sweep::SweepRunOptions& options);

/// `dctsync sweep --merge`: joins shard folders into `folder`.
RunOutput RunSweepMerge(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& folder);

}  // namespace dctsync::apps
