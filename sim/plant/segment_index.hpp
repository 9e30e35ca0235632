#pragma once
// Which segment of a piecewise-linear table holds a position, in constant time: a uniform grid of
// buckets over the breakpoints remembers the segment at each bucket's left edge, and a short scan
// from there finds the exact answer (the same as std::upper_bound, without its unpredictable
// branches; the plant asks this several times per step).

#include <cstddef>
#include <vector>

namespace dctsync::sim::plant {

/// The number of breakpoints at or below a position (std::upper_bound's index), looked up in a grid.
class SegmentIndex {
 public:
  /// Indexes `breakpoints_m` (strictly increasing, at least one).
  explicit SegmentIndex(const std::vector<double>& breakpoints_m);

  /// Returns how many breakpoints are ≤ `position_m` (0 below the first, their count from the last on).
  std::size_t operator()(double position_m) const {
    std::size_t i = 0;
    const double offset = (position_m - origin_m_) * buckets_per_m_;
    if (offset >= 0.0) i = offset < last_bucket_ ? start_[static_cast<std::size_t>(offset)] : last_;
    // The grid's rounding may leave the start a breakpoint off either way: scan to the exact segment.
    while (i > 0 && position_m < breakpoints_m_[i - 1]) --i;
    while (i < breakpoints_m_.size() && position_m >= breakpoints_m_[i]) ++i;
    return i;
  }

 private:
  std::vector<double> breakpoints_m_;
  std::vector<std::size_t> start_;  // the answer at each bucket's left edge
  double origin_m_;
  double buckets_per_m_;
  double last_bucket_;  // the bucket count, as a double for the comparison
  std::size_t last_;    // the answer from the last breakpoint on
};

}  // namespace dctsync::sim::plant
