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

bool LoopFamily::SharesGrid(const Polynomial& numerator) const {
  // The grid of a gated member depends on its |L|; otherwise on the natural range of its roots
  // (as MarginGrid computes it: the member's zeros, then the poles shared by the family).
  if (options_.delay_points_min_gain > 0.0 && fixed_.delay_s > 0.0) return false;
  const FrequencyFunction loop = Member(numerator);
  std::vector<std::complex<double>> roots = DynamicsRoots(loop.num);
  roots.insert(roots.end(), poles_.begin(), poles_.end());
  return loop.NaturalRangeOf(roots) == range_;
}

Margins LoopFamily::ComputeMargins(const Polynomial& numerator) const {
  const FrequencyFunction loop = Member(numerator);
  if (!SharesGrid(numerator)) return design::ComputeMargins(loop, options_);
  MarginGridSamples samples{grid_, std::vector<std::complex<double>>(grid_.size()), std::vector<char>(grid_.size())};
  const std::vector<double>& n = numerator.Ascending();
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    // n(x) by Horner and n(x)·F, in real arithmetic (std::complex's products check for NaN/inf
    // operands on every step; the values here are finite).
    const double xr = point_[i].real(), xi = point_[i].imag();
    double vr = 0.0, vi = 0.0;
    for (auto c = n.rbegin(); c != n.rend(); ++c) {
      const double r = vr * xr - vi * xi + *c;
      vi = vr * xi + vi * xr;
      vr = r;
    }
    const double fr = fixed_value_[i].real(), fi = fixed_value_[i].imag();
    samples.value[i] = {vr * fr - vi * fi, vr * fi + vi * fr};
    samples.gain_above_one[i] = (vr * vr + vi * vi) * fixed_norm_[i] > 1.0;
  }
  return design::ComputeMargins(loop, samples, options_);
}

}  // namespace dctsync::design
