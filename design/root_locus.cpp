#include "design/root_locus.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "design/margins.hpp"
#include "design/scalar_solvers.hpp"
#include "design/stability.hpp"

namespace dctsync::design {

namespace {

constexpr double kEndAngle = 1e-4;  // rad: Q roots this close to z = ±1 are left to the exact check

struct Boundary {
  double gain;
  double frequency_rad_per_s;
};

// Sorts and merges boundary gains, then walks the intervals from 0+ with the stability test.
GainLimit Classify(std::vector<Boundary> b, const std::function<bool(double)>& stable_at) {
  std::sort(b.begin(), b.end(), [](auto x, auto y) { return x.gain < y.gain; });
  std::vector<Boundary> unique;
  for (const auto& x : b) {
    if (unique.empty() || x.gain > unique.back().gain * (1 + 1e-9)) unique.push_back(x);
  }
  GainLimit g;
  for (const auto& x : unique) g.boundary_gains.push_back(x.gain);
  if (!stable_at(unique.empty() ? 1.0 : unique.front().gain / 2)) {
    g.status = GainLimitStatus::kUnstableForSmallGain;
    return g;
  }
  for (std::size_t i = 0; i < unique.size(); ++i) {
    const double probe = i + 1 < unique.size() ? 0.5 * (unique[i].gain + unique[i + 1].gain) : 2.0 * unique[i].gain;
    if (!stable_at(probe)) {
      g.status = GainLimitStatus::kLimited;
      g.k_max = unique[i].gain;
      g.crossing_frequency_rad_per_s = unique[i].frequency_rad_per_s;
      return g;
    }
  }
  g.status = GainLimitStatus::kUnlimited;
  return g;
}

// Greedy nearest matching of `next` to the branch order of `previous`.
std::vector<std::complex<double>> MatchBranches(const std::vector<std::complex<double>>& previous,
                                                std::vector<std::complex<double>> next) {
  std::vector<std::complex<double>> ordered(previous.size());
  std::vector<bool> used_prev(previous.size(), false), used_next(next.size(), false);
  for (std::size_t k = 0; k < previous.size(); ++k) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < previous.size(); ++i) {
      if (used_prev[i]) continue;
      for (std::size_t j = 0; j < next.size(); ++j) {
        if (!used_next[j] && std::abs(previous[i] - next[j]) < best) { best = std::abs(previous[i] - next[j]); bi = i; bj = j; }
      }
    }
    used_prev[bi] = used_next[bj] = true;
    ordered[bi] = next[bj];
  }
  return ordered;
}

// Adaptive root locus of the characteristic polynomial D + K·N.
RootLocus Locus(const Polynomial& D, const Polynomial& N, double reference_gain, double scale,
                const RootLocusOptions& o) {
  const double lo = o.min_gain > 0 ? o.min_gain : 1e-3 * reference_gain;
  const double hi = o.max_gain > 0 ? o.max_gain : 10.0 * reference_gain;
  if (!(hi > lo)) {
    throw std::invalid_argument("root locus gain range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                "]; need 0 < min_gain < max_gain");
  }
  auto poles_at = [&](double k) { return (D + k * N).Roots(); };
  std::vector<double> gains;
  for (int i = 0; i < o.initial_points; ++i) gains.push_back(lo * std::pow(hi / lo, double(i) / (o.initial_points - 1)));
  if (reference_gain > lo && reference_gain < hi) gains.push_back(reference_gain);
  std::sort(gains.begin(), gains.end());
  RootLocus r;
  r.gains.push_back(gains.front());
  r.poles.push_back(poles_at(gains.front()));
  const double limit = o.max_pole_step * scale;
  for (std::size_t i = 1; i < gains.size(); ++i) {
    // Insert geometric midpoints until consecutive pole sets are close enough.
    std::vector<double> pending{gains[i]};
    while (!pending.empty()) {
      const double k = pending.back();
      auto next = MatchBranches(r.poles.back(), poles_at(k));
      double step = 0.0;
      for (std::size_t b = 0; b < next.size(); ++b) step = std::max(step, std::abs(next[b] - r.poles.back()[b]));
      const double previous_gain = r.gains.back();
      if (step > limit && k / previous_gain > 1 + 1e-9 && int(r.gains.size() + pending.size()) < o.max_points) {
        pending.push_back(std::sqrt(previous_gain * k));
        continue;
      }
      r.gains.push_back(k);
      r.poles.push_back(std::move(next));
      pending.pop_back();
    }
  }
  return r;
}

}  // namespace

GainLimit LargestStableGain(const DiscreteTransferFunction& loop_shape) {
  ValidateStructure(loop_shape);
  const DiscreteTransferFunction f = FoldDelay(loop_shape);
  const Polynomial& D = f.den;
  const Polynomial N = f.num.Trimmed();
  const double T = f.sample_time_s;
  std::vector<Boundary> candidates;
  double d_norm = 0.0;
  for (double c : D.Ascending()) d_norm += std::abs(c);
  auto add = [&](std::complex<double> z, double w) {
    const std::complex<double> n = N(z);
    // D(z) ≈ 0: an open-loop pole on the unit circle (e.g. an integrator at z = 1 computed as
    // 1 − 1e-16), i.e. K = 0 rather than a crossing at a positive gain.
    if (std::abs(n) == 0.0 || std::abs(D(z)) <= 1e-10 * d_norm) return;
    const std::complex<double> k = -D(z) / n;
    if (k.real() > 0.0 && std::abs(k.imag()) <= 1e-7 * std::abs(k)) candidates.push_back({k.real(), w});
  };
  add(1.0, 0.0);
  add(-1.0, std::numbers::pi / T);
  const int n = std::max(D.Degree(), N.Degree());
  const Polynomial Q = D * N.Reciprocal(n) - D.Reciprocal(n) * N;
  // Im(D(e^{jθ})·conj N(e^{jθ})): its sign changes bracket the crossings for refinement.
  auto im = [&](double theta) { const auto z = std::polar(1.0, theta); return (D(z) * std::conj(N(z))).imag(); };
  if (!Q.Trimmed(1e-14).IsZero() && Q.Trimmed(1e-14).Degree() >= 1) {
    for (const auto& z : Q.Trimmed(1e-14).Roots()) {
      if (std::abs(std::abs(z) - 1.0) > 1e-6 || z.imag() <= 0.0) continue;  // one of each conjugate pair
      double theta = std::arg(z);
      // z = ±1 are handled exactly above; Q's roots clustered there (multiple roots when D has
      // poles at z = 1, e.g. integrators) are ill-conditioned and would add spurious tiny gains.
      if (theta < kEndAngle || theta > std::numbers::pi - kEndAngle) continue;
      const double d = 1e-7;
      if (theta - d > 0 && theta + d < std::numbers::pi && (im(theta - d) > 0) != (im(theta + d) > 0)) {
        theta = FindRootBrent(im, theta - d, theta + d);
      }
      add(std::polar(1.0, theta), theta / T);
    }
  }
  if (N.Degree() == D.Degree()) candidates.push_back({-D.Leading() / N.Leading(), std::numeric_limits<double>::infinity()});
  std::erase_if(candidates, [](const Boundary& b) { return !(b.gain > 0.0) || !std::isfinite(b.gain); });
  return Classify(std::move(candidates), [&](double k) {
    return IsClosedLoopStable(DiscreteTransferFunction{k * f.num, f.den, T, 0});
  });
}

GainLimit LargestStableGain(const TransferFunction& loop_shape) {
  ValidateStructure(loop_shape);
  std::vector<Boundary> candidates;
  const double n0 = loop_shape.num(0.0), d0 = loop_shape.den(0.0);
  if (n0 != 0.0) candidates.push_back({-d0 / n0, 0.0});
  const Margins m = ComputeMargins(loop_shape);
  for (const auto& c : m.phase_crossovers) candidates.push_back({c.value, c.frequency_rad_per_s});
  const Polynomial N = loop_shape.num.Trimmed();
  if (N.Degree() == loop_shape.den.Degree()) {
    // Degree drop (no delay) or the neutral root chain reaching the axis (with delay).
    const double k = -loop_shape.den.Leading() / N.Leading();
    candidates.push_back({loop_shape.input_delay_s > 0 ? std::abs(k) : k, std::numeric_limits<double>::infinity()});
  }
  std::erase_if(candidates, [](const Boundary& b) { return !(b.gain > 0.0) || !std::isfinite(b.gain); });
  return Classify(std::move(candidates), [&](double k) {
    return IsClosedLoopStable(TransferFunction{k * loop_shape.num, loop_shape.den, loop_shape.input_delay_s});
  });
}

RootLocus ComputeRootLocus(const DiscreteTransferFunction& loop_shape, const RootLocusOptions& options) {
  const DiscreteTransferFunction f = FoldDelay(loop_shape);
  const GainLimit g = LargestStableGain(loop_shape);
  return Locus(f.den, f.num, g.k_max.value_or(1.0), 1.0, options);
}

RootLocus ComputeRootLocus(const TransferFunction& loop_shape, const RootLocusOptions& options) {
  if (loop_shape.input_delay_s != 0.0) {
    throw std::invalid_argument("input_delay_s = " + std::to_string(loop_shape.input_delay_s) +
                                " s; a root locus needs a rational loop (0 s); discretise it first");
  }
  const GainLimit g = LargestStableGain(loop_shape);
  double scale = 1.0;
  for (const Polynomial* p : {&loop_shape.den, &loop_shape.num}) {
    if (p->Trimmed().Degree() >= 1)
      for (const auto& r : p->Roots()) scale = std::max(scale, std::abs(r));
  }
  return Locus(loop_shape.den, loop_shape.num, g.k_max.value_or(1.0), scale, options);
}

}  // namespace dctsync::design
