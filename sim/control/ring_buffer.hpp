#pragma once
// Fixed-capacity ring buffer: storage allocated once at construction, none per push.

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace dctsync::sim {

/// Keeps the last `capacity` values pushed; Oldest(0) is the oldest kept, Newest(0) the last pushed.
template <class T>
class RingBuffer {
 public:
  /// Creates a buffer of `capacity` values, all `fill`, as if `capacity` values had been pushed.
  explicit RingBuffer(std::size_t capacity, const T& fill = T{}) : data_(capacity, fill) {}

  /// Replaces the oldest value by `value` (no allocation).
  void Push(const T& value) {
    if (data_.empty()) return;
    data_[head_] = value;
    head_ = (head_ + 1) % data_.size();
  }
  /// Returns the i-th oldest value (i < capacity).
  const T& Oldest(std::size_t i) const { return data_[(head_ + i) % data_.size()]; }
  /// Returns the i-th newest value (i < capacity).
  const T& Newest(std::size_t i) const { return data_[(head_ + data_.size() - 1 - i) % data_.size()]; }
  /// Sets every value to `fill`.
  void Fill(const T& fill) {
    for (auto& x : data_) x = fill;
    head_ = 0;
  }
  std::size_t capacity() const { return data_.size(); }

 private:
  std::vector<T> data_;
  std::size_t head_ = 0;
};

}  // namespace dctsync::sim
