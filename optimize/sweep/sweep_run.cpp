#include "optimize/sweep/sweep_run.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <optional>
#include <thread>

#include "optimize/parallel/parallel_map.hpp"
#include "optimize/sweep/mpi_world.hpp"

namespace dctsync::optimize::sweep {
namespace {

constexpr std::size_t kNoCase = static_cast<std::size_t>(-1);

// Finished cases of a rank > 0 waiting for its main thread to send them (only it calls MPI).
class Outbox {
 public:
  void Push(std::size_t position, CaseOutput output) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.emplace_back(position, std::move(output));
    }
    ready_.notify_one();
  }
  std::pair<std::size_t, CaseOutput> Pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [&] { return !items_.empty(); });
    auto item = std::move(items_.front());
    items_.pop_front();
    return item;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::pair<std::size_t, CaseOutput>> items_;
};

}  // namespace

SweepRunSummary RunSweep(const SweepSetup& setup, const std::filesystem::path& folder, const SweepRunOptions& options,
                         const AtomicWriter& write_atomically) {
  const auto start = std::chrono::steady_clock::now();
  const MpiWorld world = CurrentMpiWorld();
  const std::size_t cases = options.shard.CasesOf(setup.plan.cases);
  const RunIdentity identity = RunIdentity::Of(setup, options.shard);

  std::optional<ResultsAppender> appender;
  long long kept = 0;
  if (world.rank == 0) {
    try {
      appender.emplace(folder, identity, setup.base, options.resume, write_atomically);
      kept = static_cast<long long>(appender->kept_cases());
    } catch (...) {
      BroadcastFromRoot(-1);  // the other ranks stop too
      throw;
    }
  }
  kept = BroadcastFromRoot(kept);
  if (kept < 0) throw config::InputError("rank 0 refused the run (its message says why)");

  // This rank's positions among the remaining ones, round robin over the ranks.
  std::vector<std::size_t> mine;
  for (std::size_t p = static_cast<std::size_t>(kept); p < cases; ++p)
    if ((p - static_cast<std::size_t>(kept)) % static_cast<std::size_t>(world.size) == static_cast<std::size_t>(world.rank))
      mine.push_back(p);
  const std::size_t remaining = cases - static_cast<std::size_t>(kept);

  SweepRunSummary summary;
  summary.cases = cases;
  summary.resumed_cases = static_cast<std::size_t>(kept);
  summary.writer = world.rank == 0;
  std::mutex progress_mutex;
  std::size_t run_here = 0, failed_rows = 0;
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto store = [&](std::size_t position, CaseOutput output) {
    const auto [done, failed] = appender->Insert(position, std::move(output));
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++run_here;
    failed_rows = failed;
    if (options.progress) options.progress({done, cases, run_here, failed, elapsed()});
  };

  Outbox outbox;
  auto compute = [&] {
    ParallelFor(
        mine.size(),
        [&](std::size_t k) {
          CaseOutput output = RunSweepCase(setup, options.shard.CaseAt(mine[k]));
          if (world.rank == 0) store(mine[k], std::move(output));
          else outbox.Push(mine[k], std::move(output));
        },
        options.jobs);
  };
  if (world.size == 1) {
    compute();
  } else {
    std::exception_ptr error;
    std::thread workers([&] {
      try {
        compute();
      } catch (...) {
        error = std::current_exception();
        outbox.Push(kNoCase, {});  // wakes the sending loop
      }
    });
    if (world.rank == 0)
      for (std::size_t n = mine.size(); n < remaining; ++n) {
        auto [position, output] = ReceiveCase();
        store(position, std::move(output));
      }
    else
      for (std::size_t n = 0; n < mine.size(); ++n) {
        auto [position, output] = outbox.Pop();
        if (position == kNoCase) break;
        SendCase(position, output);
      }
    workers.join();
    if (error) std::rethrow_exception(error);
  }
  if (appender) {
    appender->Close(cases);
    summary.failed_rows = std::max(failed_rows, appender->kept_failed_rows());
  }
  summary.run_cases = remaining;
  summary.wall_s = elapsed();
  summary.status = "finished";
  return summary;
}

}  // namespace dctsync::optimize::sweep
