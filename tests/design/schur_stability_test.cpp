#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "design/stability.hpp"

namespace dctsync::design {
namespace {

TEST(SchurStability, ClosedFormCases) {
  EXPECT_TRUE(IsSchurStable(Polynomial{1.0, -0.5}));             // z = 0.5
  EXPECT_FALSE(IsSchurStable(Polynomial{1.0, -1.5}));            // z = 1.5
  EXPECT_FALSE(IsSchurStable(Polynomial{1.0, -1.0}));            // z = 1, on the circle
  EXPECT_FALSE(IsSchurStable(Polynomial{1.0, 0.0, 1.0}));        // z = ±j
  EXPECT_TRUE(IsSchurStable(Polynomial{1.0, 0.0, 0.0}));         // z = 0 twice
  EXPECT_TRUE(IsSchurStable(Polynomial{3.0}));                   // no roots
  EXPECT_TRUE(IsSchurStable(Polynomial{0.0, 0.0, 2.0, -1.0}));   // leading zeros ignored: z = 0.5
  // z² − 2r·cos φ·z + r²: a complex pair of modulus r.
  for (double r : {0.3, 0.999, 1.001, 2.0})
    EXPECT_EQ(IsSchurStable(Polynomial{1.0, -2 * r * std::cos(0.7), r * r}), r < 1.0) << r;
  EXPECT_THROW(IsSchurStable(Polynomial{0.0, 0.0}), std::invalid_argument);
  EXPECT_FALSE(IsSchurStable(Polynomial{1.0, std::numeric_limits<double>::quiet_NaN()}));
}

// Random real polynomials from roots at known moduli (none within 1e-6 of the circle): the
// recursion's verdict is the roots' verdict, and matches the eigenvalue route.
TEST(SchurStability, AgreesWithKnownRootsOfRandomPolynomials) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> modulus(0.0, 1.4), angle(0.0, 3.14159), unit(0.0, 1.0);
  int stable_count = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::complex<double>> roots;
    const int pairs = static_cast<int>(unit(rng) * 5), reals = 1 + static_cast<int>(unit(rng) * 4);
    bool stable = true;
    auto draw = [&] {
      double r;
      do r = modulus(rng); while (std::abs(r - 1.0) < 1e-6);
      // Most trials stable: shrink the moduli of three in four.
      if (trial % 4 != 0) r *= 0.7;
      stable = stable && r < 1.0;
      return r;
    };
    for (int i = 0; i < pairs; ++i) {
      const auto z = std::polar(draw(), angle(rng));
      roots.push_back(z);
      roots.push_back(std::conj(z));
    }
    for (int i = 0; i < reals; ++i) roots.emplace_back(unit(rng) < 0.5 ? draw() : -draw());
    const Polynomial p = 2.5 * Polynomial::FromRoots(roots);
    stable_count += stable;
    EXPECT_EQ(IsSchurStable(p), stable) << "trial " << trial;
    const auto computed = p.Roots();
    EXPECT_EQ(IsSchurStable(p), std::all_of(computed.begin(), computed.end(), [](auto z) { return std::abs(z) < 1.0; }))
        << "trial " << trial;
  }
  EXPECT_GT(stable_count, 500);
  EXPECT_LT(stable_count, 1900);
}

}  // namespace
}  // namespace dctsync::design
