#pragma once
// Memo: a value computed once per distinct parameter set and shared by every later caller on any
// thread, so what depends only on the configuration (a drag fit, a discretised model) is not
// recomputed by each of the thousands of runs of a tuning or a sweep.

#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>

namespace dctsync::sim {

/// Keeps the values of the last `capacity` distinct keys (compared with ==); thread-safe. A key
/// holding a NaN never equals itself, so its value is computed every time (correct, not cached).
template <class Key, class Value>
class Memo {
 public:
  explicit Memo(std::size_t capacity) : capacity_(capacity) {}

  /// Returns the value kept for `key`, or computes `compute(key)` (outside the lock; an exception
  /// propagates and nothing is kept), keeps it and returns it.
  template <class Compute>
  std::shared_ptr<const Value> Get(const Key& key, Compute&& compute) {
    if (auto kept = Find(key)) return kept;
    auto value = std::make_shared<const Value>(compute(key));
    const std::lock_guard lock(mutex_);
    for (const auto& [k, v] : entries_)
      if (k == key) return v;  // another thread computed the same value meanwhile
    if (entries_.size() >= capacity_) entries_.pop_front();
    entries_.emplace_back(key, value);
    return value;
  }

 private:
  std::shared_ptr<const Value> Find(const Key& key) {
    const std::lock_guard lock(mutex_);
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
      if (it->first == key) return it->second;
    return nullptr;
  }

  std::mutex mutex_;
  std::size_t capacity_;
  std::deque<std::pair<Key, std::shared_ptr<const Value>>> entries_;
};

}  // namespace dctsync::sim
