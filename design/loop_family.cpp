#include "design/loop_family.hpp"

#include <cmath>

namespace dctsync::design {

LoopFamily::LoopFamily(FrequencyFunction fixed, MarginOptions options)
    : fixed_(std::move(fixed)), options_(std::move(options)), poles_(DynamicsRoots(fixed_.den)) {
  range_ = fixed_.NaturalRangeOf(poles_);
  grid_ = MarginGrid(fixed_, range_, options_);
  point_.reserve(grid_.size());
  fixed_value_.reserve(grid_.size());
  fixed_norm_.reserve(grid_.size());
  for (double w : grid_) {
    const std::complex<double> x = fixed_.IsDiscrete() ? std::polar(1.0, w * fixed_.sample_time_s)
                                                       : std::complex<double>(0.0, w);
    const std::complex<double> rational = fixed_.num(x) / fixed_.den(x);
    point_.push_back(x);
    fixed_value_.push_back(rational * std::polar(1.0, -w * fixed_.delay_s));
    fixed_norm_.push_back(std::norm(rational));
  }
}

FrequencyFunction LoopFamily::Member(const Polynomial& numerator) const {
  return {numerator * fixed_.num, fixed_.den, fixed_.delay_s, fixed_.sample_time_s};
}

Margins LoopFamily::ComputeMargins(const Polynomial& numerator) const {
  const FrequencyFunction loop = Member(numerator);
  const bool gated = options_.delay_points_min_gain > 0.0 && loop.delay_s > 0.0;
  std::vector<std::complex<double>> roots = DynamicsRoots(loop.num);
  roots.insert(roots.end(), poles_.begin(), poles_.end());
  if (gated || loop.NaturalRangeOf(roots) != range_) return design::ComputeMargins(loop, options_);
  MarginGridSamples samples{grid_, std::vector<std::complex<double>>(grid_.size()), std::vector<char>(grid_.size())};
  const std::vector<double>& n = numerator.Ascending();
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    std::complex<double> v = 0.0;  // n(x) by Horner
    for (auto c = n.rbegin(); c != n.rend(); ++c) v = v * point_[i] + *c;
    samples.value[i] = v * fixed_value_[i];
    samples.gain_above_one[i] = std::norm(v) * fixed_norm_[i] > 1.0;
  }
  return design::ComputeMargins(loop, samples, options_);
}

}  // namespace dctsync::design
