#include "sim/plant/segment_index.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim::plant {

namespace {

// Buckets per narrowest gap between breakpoints (so a scan passes at most about one breakpoint), and
// at most this many buckets in all (a table with a tiny gap scans a little further instead).
constexpr double kBucketsPerGap = 2.0;
constexpr double kMaxBuckets = 4096.0;

}  // namespace

SegmentIndex::SegmentIndex(const std::vector<double>& breakpoints_m)
    : breakpoints_m_(breakpoints_m), origin_m_(breakpoints_m.front()), last_(breakpoints_m.size()) {
  const double span = breakpoints_m_.back() - origin_m_;
  double narrowest = span;
  for (std::size_t i = 1; i < breakpoints_m_.size(); ++i)
    narrowest = std::min(narrowest, breakpoints_m_[i] - breakpoints_m_[i - 1]);
  const double buckets = span > 0.0 ? std::clamp(std::ceil(kBucketsPerGap * span / narrowest), 1.0, kMaxBuckets) : 1.0;
  buckets_per_m_ = span > 0.0 ? buckets / span : 0.0;
  last_bucket_ = buckets;
  start_.resize(static_cast<std::size_t>(buckets));
  for (std::size_t k = 0; k < start_.size(); ++k) {
    const double edge = origin_m_ + static_cast<double>(k) / buckets_per_m_;
    start_[k] = static_cast<std::size_t>(std::upper_bound(breakpoints_m_.begin(), breakpoints_m_.end(), edge) -
                                         breakpoints_m_.begin());
  }
}

}  // namespace dctsync::sim::plant
