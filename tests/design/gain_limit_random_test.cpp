// k_max of random stable and unstable plants, confirmed by the closed-loop poles just below and
// just above it (independent of the boundary-crossing search that finds it).

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include <gtest/gtest.h>

#include "design/root_locus.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

// Random monic polynomial of the given degree: real roots and conjugate pairs with real parts
// in [lo, hi] (hi > 0 gives unstable roots).
Polynomial RandomRoots(std::mt19937& rng, int degree, double lo, double hi) {
  std::uniform_real_distribution<double> re(lo, hi), im(0.2, 3.0);
  std::vector<std::complex<double>> roots;
  while (static_cast<int>(roots.size()) < degree) {
    if (degree - static_cast<int>(roots.size()) >= 2 && rng() % 2) {
      const std::complex<double> r(re(rng), im(rng));
      roots.push_back(r);
      roots.push_back(std::conj(r));
    } else {
      roots.emplace_back(re(rng), 0.0);
    }
  }
  return Polynomial::FromRoots(roots);
}

double MaxRadius(const DiscreteTransferFunction& l, double k) {
  double r = 0.0;
  for (const auto& p : ClosedLoopPoles(DiscreteTransferFunction{k * l.num, l.den, l.sample_time_s, l.delay_samples}))
    r = std::max(r, std::abs(p));
  return r;
}

double MaxReal(const TransferFunction& l, double k) {
  double r = -INFINITY;
  for (const auto& p : ClosedLoopPoles(TransferFunction{k * l.num, l.den, 0.0})) r = std::max(r, p.real());
  return r;
}

TEST(GainLimitRandom, DiscretePlantsStableBelowUnstableAbove) {
  std::mt19937 rng(20261216);
  int limited = 0, unstable_plants = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 6);
    const bool unstable = trial % 3 == 0;
    const TransferFunction g{RandomRoots(rng, static_cast<int>(rng() % n), -4.0, 1.0),
                             RandomRoots(rng, n, -3.0, unstable ? 0.8 : -0.1), 0.0};
    const DiscreteTransferFunction l = Series(Discretize(g, 0.1), PureDelay(static_cast<int>(rng() % 3), 0.1));
    const GainLimit lim = LargestStableGain(l);
    if (lim.status != GainLimitStatus::kLimited) continue;
    ++limited;
    unstable_plants += unstable;
    const double k = *lim.k_max;
    EXPECT_LT(MaxRadius(l, k * (1 - 1e-6)), 1.0) << "trial " << trial;
    EXPECT_GT(MaxRadius(l, k * (1 + 1e-6)), 1.0) << "trial " << trial;
  }
  EXPECT_GT(limited, 150);
  EXPECT_GT(unstable_plants, 20);  // open-loop unstable plants stabilized by a gain range
}

TEST(GainLimitRandom, ContinuousPlantsStableBelowUnstableAbove) {
  std::mt19937 rng(7);
  int limited = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 6);
    const TransferFunction l{RandomRoots(rng, static_cast<int>(rng() % (n - 1)), -4.0, 2.0),
                             RandomRoots(rng, n, -3.0, trial % 3 == 0 ? 0.8 : -0.1), 0.0};
    const GainLimit lim = LargestStableGain(l);
    if (lim.status != GainLimitStatus::kLimited) continue;
    ++limited;
    const double k = *lim.k_max;
    EXPECT_LT(MaxReal(l, k * (1 - 1e-6)), 0.0) << "trial " << trial;
    EXPECT_GT(MaxReal(l, k * (1 + 1e-6)), 0.0) << "trial " << trial;
  }
  EXPECT_GT(limited, 100);
}

}  // namespace
}  // namespace dctsync::design
