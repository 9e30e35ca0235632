#pragma once
// Runs a sweep's cases on every core (and every MPI rank), streaming results.csv in case order.

#include <filesystem>
#include <functional>
#include <string>

#include "optimize/sweep/results_file.hpp"
#include "optimize/sweep/sweep_case.hpp"

namespace dctsync::optimize::sweep {

/// Where a running sweep is, for a progress display.
struct SweepProgress {
  std::size_t done_cases = 0;   // in results.csv, resumed ones included
  std::size_t total_cases = 0;  // of this shard
  std::size_t run_cases = 0;    // run by this invocation so far
  std::size_t failed_rows = 0;
  double elapsed_s = 0.0;
};

/// Options of RunSweep (defaults beside each field).
struct SweepRunOptions {
  int jobs = 0;         // threads per process; 0: all cores
  ShardSpec shard;      // every count-th case from index (--shard I/N); 0/1: all cases
  bool resume = false;  // keep the complete cases of a killed run of the same configuration
  std::function<void(const SweepProgress&)> progress;  // after each appended case (rank 0), serialised
};

/// What RunSweep did.
struct SweepRunSummary {
  std::string status = "not run";  // "finished" once every case of the shard is in results.csv
  std::size_t cases = 0;           // of this shard
  std::size_t resumed_cases = 0;   // already in results.csv
  std::size_t run_cases = 0;       // run now (by every rank)
  std::size_t failed_rows = 0;
  double wall_s = 0.0;
  bool writer = true;  // false on MPI ranks > 0, which write nothing
};

/// Runs the shard's cases (the remaining ones with `resume`) into `folder`/results.csv; the bytes
/// do not depend on jobs, shards or ranks. Throws config::InputError when `folder` holds another
/// run and `resume` is set; std::runtime_error when the file system fails.
SweepRunSummary RunSweep(const SweepSetup& setup, const std::filesystem::path& folder, const SweepRunOptions& options,
                         const AtomicWriter& write_atomically);

}  // namespace dctsync::optimize::sweep
