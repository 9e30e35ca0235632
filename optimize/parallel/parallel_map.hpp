#pragma once
// ParallelMap / ParallelFor: run n independent tasks on a few threads, results in index order.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <optional>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace dctsync::optimize {

/// Returns the thread count to use for a request: `requested` if > 0, else hardware_concurrency (at least 1).
int ResolveThreadCount(int requested);

/// Calls fn(i) for every i in [0, n_tasks) on up to `threads` threads (<= 0: hardware_concurrency);
/// blocks until all tasks ran; rethrows, on the calling thread, the exception of the lowest failing index.
template <class Fn>
void ParallelFor(std::size_t n_tasks, Fn&& fn, int threads = 0) {
  if (n_tasks == 0) return;
  const std::size_t workers =
      std::min<std::size_t>(static_cast<std::size_t>(ResolveThreadCount(threads)), n_tasks);
  std::vector<std::exception_ptr> errors(n_tasks);
  auto run_one = [&](std::size_t i) {
    try {
      fn(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  if (workers <= 1) {
    for (std::size_t i = 0; i < n_tasks; ++i) run_one(i);
  } else {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t i = next.fetch_add(1); i < n_tasks; i = next.fetch_add(1)) run_one(i);
    };
    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(worker);
    worker();  // the calling thread works too
    for (auto& t : pool) t.join();
  }
  // Rethrow the lowest index so that which error surfaces does not depend on scheduling.
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

/// Returns {fn(0), ..., fn(n_tasks-1)} computed on up to `threads` threads, in index order, so the
/// result never depends on the thread count; rethrows the exception of the lowest failing index.
template <class Fn>
auto ParallelMap(std::size_t n_tasks, Fn&& fn, int threads = 0)
    -> std::vector<std::decay_t<std::invoke_result_t<Fn&, std::size_t>>> {
  using T = std::decay_t<std::invoke_result_t<Fn&, std::size_t>>;
  std::vector<std::optional<T>> slots(n_tasks);
  ParallelFor(n_tasks, [&](std::size_t i) { slots[i].emplace(fn(i)); }, threads);
  std::vector<T> out;
  out.reserve(n_tasks);
  for (auto& s : slots) out.push_back(std::move(*s));
  return out;
}

}  // namespace dctsync::optimize
