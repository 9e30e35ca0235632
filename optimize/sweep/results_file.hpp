#pragma once
// results.csv on disk: streamed in case order, whole cases only, resumable after a kill.
//
// Every case is appended with one write() of complete lines; a kill can only leave a torn last
// line or part of a case, which Open(resume) cuts away. sweep_run.json beside it names the run
// (configuration hash, shard, cases, columns) so a resume or a merge of another run is refused.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "optimize/sweep/sweep_case.hpp"

namespace dctsync::optimize::sweep {

/// Writes a whole file atomically (handed in by the caller: reports/io/atomic_file.hpp).
using AtomicWriter = std::function<void(const std::filesystem::path&, const std::string&)>;

/// Which cases of the sweep a process runs: every count-th case from index (--shard I/N).
struct ShardSpec {
  std::size_t index = 0;
  std::size_t count = 1;
  /// Returns the number of this shard's cases among `total`.
  std::size_t CasesOf(std::size_t total) const { return total > index ? (total - index + count - 1) / count : 0; }
  /// Returns the sweep case index of this shard's `position`-th case.
  std::size_t CaseAt(std::size_t position) const { return index + position * count; }
};

/// Parses "I/N" (0 <= I < N); throws config::InputError naming --shard, the value and the rule.
ShardSpec ParseShard(const std::string& text);

/// What identifies the results of one run: two folders agree on it or they are different runs.
struct RunIdentity {
  std::string config_hash;  // FNV-1a of the resolved configuration and the dctsync version
  std::size_t cases = 0;    // of the whole sweep
  std::size_t scenarios = 1;
  ShardSpec shard;
  std::vector<std::string> columns;

  /// Returns the identity of `setup` run as `shard`.
  static RunIdentity Of(const SweepSetup& setup, ShardSpec shard);
  /// Returns sweep_run.json's content: the identity and `config` (the resolved configuration as JSON).
  config::Json ToJson(const config::Json& config) const;
  /// Reads sweep_run.json in `folder`; throws config::InputError when it is missing or malformed.
  static RunIdentity Read(const std::filesystem::path& folder);
  /// Returns "" when `other` is the same run (shard aside when `ignore_shard`), else what differs.
  std::string Difference(const RunIdentity& other, bool ignore_shard) const;
};

/// The names of the files of a sweep folder.
inline constexpr const char* kResultsFile = "results.csv";
inline constexpr const char* kRunFile = "sweep_run.json";

/// results.csv opened for appending whole cases in their order, from any thread.
class ResultsAppender {
 public:
  /// Starts results.csv afresh (header only, sweep_run.json written first) or, with `resume`,
  /// keeps its complete cases and cuts a torn end; throws config::InputError when the folder
  /// holds the results of another run.
  ResultsAppender(const std::filesystem::path& folder, const RunIdentity& identity, const config::Config& config,
                  bool resume, const AtomicWriter& write_atomically);
  ~ResultsAppender();
  ResultsAppender(const ResultsAppender&) = delete;
  ResultsAppender& operator=(const ResultsAppender&) = delete;

  /// Returns the number of this shard's cases already in the file when it was opened.
  std::size_t kept_cases() const { return kept_; }
  /// Returns the failed rows among the kept cases.
  std::size_t kept_failed_rows() const { return kept_failed_; }
  /// Stores the output of the shard's `position`-th case and appends every case now in order;
  /// returns the number of cases in the file and the failed rows so far.
  std::pair<std::size_t, std::size_t> Insert(std::size_t position, CaseOutput output);
  /// Flushes to the disk and closes; throws std::runtime_error when cases are missing.
  void Close(std::size_t expected_cases);

 private:
  void Append(const std::string& bytes);
  int fd_ = -1;
  std::filesystem::path path_;
  std::mutex mutex_;
  std::size_t kept_ = 0, kept_failed_ = 0, next_ = 0, failed_rows_ = 0;
  std::map<std::size_t, CaseOutput> pending_;
  double last_sync_s_ = 0.0;
};

}  // namespace dctsync::optimize::sweep
