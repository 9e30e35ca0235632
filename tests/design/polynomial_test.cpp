#include "design/polynomial.hpp"

#include <algorithm>
#include <complex>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

TEST(Polynomial, DescendingRoundTripAndAccessors) {
  const Polynomial p{1.0, 6.0, 11.0, 6.0};
  EXPECT_EQ(p.Descending(), (std::vector<double>{1, 6, 11, 6}));
  EXPECT_EQ(p.Ascending(), (std::vector<double>{6, 11, 6, 1}));
  EXPECT_EQ(p.Degree(), 3);
  EXPECT_EQ(p.Coefficient(1), 11.0);
  EXPECT_EQ(p.Coefficient(7), 0.0);
  EXPECT_DOUBLE_EQ(p(2.0), 8 + 24 + 22 + 6);
}

TEST(Polynomial, ArithmeticMatchesHandExpansion) {
  const Polynomial a{1.0, 2.0};   // x + 2
  const Polynomial b{1.0, -3.0};  // x − 3
  EXPECT_EQ((a * b).Descending(), (std::vector<double>{1, -1, -6}));
  EXPECT_EQ((a + b).Descending(), (std::vector<double>{2, -1}));
  EXPECT_EQ((a - a).Degree(), -1);  // exact cancellation drops the zero coefficients
  EXPECT_EQ((2.0 * a).Descending(), (std::vector<double>{2, 4}));
}

TEST(Polynomial, EvaluatesAtComplexPoint) {
  const Polynomial p{1.0, 0.0, 1.0};  // x² + 1 vanishes at ±j
  EXPECT_NEAR(std::abs(p(std::complex<double>(0.0, 1.0))), 0.0, 1e-15);
  EXPECT_NEAR(p(std::complex<double>(1.0, 1.0)).imag(), 2.0, 1e-15);  // (1+j)² + 1 = 1 + 2j
}

TEST(Polynomial, DerivativeOfCubic) {
  EXPECT_EQ(Polynomial({1.0, 6.0, 11.0, 6.0}).Derivative().Descending(), (std::vector<double>{3, 12, 11}));
  EXPECT_EQ(Polynomial({5.0}).Derivative().Descending(), (std::vector<double>{0}));
}

TEST(Polynomial, RootsOfKnownFactorisation) {
  // x³ + 6x² + 11x + 6 = (x + 1)(x + 2)(x + 3)
  auto r = Polynomial({1.0, 6.0, 11.0, 6.0}).Roots();
  std::sort(r.begin(), r.end(), [](auto a, auto b) { return a.real() < b.real(); });
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0].real(), -3.0, 1e-12);
  EXPECT_NEAR(r[1].real(), -2.0, 1e-12);
  EXPECT_NEAR(r[2].real(), -1.0, 1e-12);
}

TEST(Polynomial, RootsHandleLeadingAndTrailingZeros) {
  // 0·x⁴ + x³ − x² + 0·x + 0 = x²(x − 1): leading zero ignored, exact double root at 0.
  const auto r = Polynomial({0.0, 1.0, -1.0, 0.0, 0.0}).Roots();
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], std::complex<double>(0.0));
  EXPECT_EQ(r[1], std::complex<double>(0.0));
  EXPECT_NEAR(std::abs(r[2] - 1.0), 0.0, 1e-15);
  EXPECT_THROW(Polynomial({0.0, 0.0}).Roots(), std::invalid_argument);
}

TEST(Polynomial, RootsOfBadlyScaledPolynomialAreAccurate) {
  // Roots spread over six decades (balanced companion matrix keeps them accurate).
  const std::vector<std::complex<double>> truth{-1e-2, -1.0, -1e2, {-1e4, 3e3}, {-1e4, -3e3}};
  auto r = Polynomial::FromRoots(truth).Roots();
  for (const auto& t : truth) {
    const auto best = *std::min_element(r.begin(), r.end(), [&](auto a, auto b) { return std::abs(a - t) < std::abs(b - t); });
    EXPECT_LT(std::abs(best - t), 1e-9 * std::abs(t));
  }
}

TEST(Polynomial, FromRootsTrimAndReciprocal) {
  EXPECT_EQ(Polynomial::FromRoots({{1.0, 2.0}, {1.0, -2.0}}).Descending(), (std::vector<double>{1, -2, 5}));
  EXPECT_EQ(Polynomial({1e-20, 1.0, 2.0}).Trimmed(1e-15).Descending(), (std::vector<double>{1, 2}));
  EXPECT_EQ(Polynomial({1e-20, 1.0, 2.0}).Trimmed().Degree(), 2);  // only exact zeros by default
  EXPECT_EQ(Polynomial({1.0, 2.0}).Reciprocal(3).Descending(), (std::vector<double>{2, 1, 0, 0}));  // x³(1/x + 2)
  EXPECT_EQ(Polynomial({0.0, 3.0, 0.0}).RootMultiplicityAtZero(), 1);
  EXPECT_THROW(Polynomial({1.0, 2.0, 3.0}).Reciprocal(1), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::design
