// Multi-start points and finite-difference stencils.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "optimize/solver/finite_difference.hpp"
#include "optimize/solver/start_points.hpp"
#include "tests/optimize/solver/test_problems.hpp"

namespace dctsync::optimize {
namespace {

TEST(StartPointsTest, LatinHypercubeHasOnePointPerStratumAndIsSeeded) {
  Problem p = testing::Rosenbrock();
  Options o;
  o.multi_start = 11;  // 10 drawn points
  const auto pts = MakeStartPoints(p, o);
  ASSERT_EQ(pts.size(), 11u);
  EXPECT_EQ(pts[0], p.start);
  for (int d = 0; d < 2; ++d) {
    std::set<int> strata;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      EXPECT_GE(pts[k][d], -2.0);
      EXPECT_LE(pts[k][d], 2.0);
      strata.insert(static_cast<int>(std::floor((pts[k][d] + 2.0) / 4.0 * 10)));
    }
    EXPECT_EQ(strata.size(), 10u) << "dimension " << d;
  }
  EXPECT_EQ(MakeStartPoints(p, o), pts);
  o.seed = 7;
  EXPECT_NE(MakeStartPoints(p, o), pts);
  o.start_sampling = StartSampling::uniform;
  EXPECT_EQ(MakeStartPoints(p, o).size(), 11u);
}

TEST(FiniteDifferenceTest, CentralAndOneSidedDerivativesMatchTheAnalyticGradient) {
  // v = [f, g] with f = u0^2 * u1 + exp(u1), g = sin(u0) - u1^3; derivatives known.
  auto values = [](const std::vector<double>& u) {
    return std::vector<double>{u[0] * u[0] * u[1] + std::exp(u[1]), std::sin(u[0]) - u[1] * u[1] * u[1]};
  };
  for (bool central : {true, false}) {
    for (const std::vector<double>& u : {std::vector<double>{0.3, 0.7}, std::vector<double>{1.0, 0.0}}) {
      const FiniteDifferenceStencil st(u, {0.0, 0.0}, {1.0, 1.0}, central, 0.0);
      EXPECT_EQ(st.Points().size(), central ? 4u : 2u);
      std::vector<std::vector<double>> v;
      for (const auto& p : st.Points()) {
        EXPECT_GE(p[0], 0.0);
        EXPECT_LE(p[0], 1.0);
        EXPECT_GE(p[1], 0.0);
        EXPECT_LE(p[1], 1.0);
        v.push_back(values(p));
      }
      std::vector<double> d;
      ASSERT_TRUE(st.Combine(values(u), true, v, std::vector<bool>(v.size(), true), d));
      const double tol = central ? 1e-8 : 1e-6;
      EXPECT_NEAR(d[0], 2 * u[0] * u[1], tol);
      EXPECT_NEAR(d[1], u[0] * u[0] + std::exp(u[1]), tol);
      EXPECT_NEAR(d[2], std::cos(u[0]), tol);
      EXPECT_NEAR(d[3], -3 * u[1] * u[1], tol);
    }
  }
}

TEST(FiniteDifferenceTest, FailedPointFallsBackToOneSidedAndAllFailedIsReported) {
  const std::vector<double> u{0.5};
  const FiniteDifferenceStencil st(u, {0.0}, {1.0}, true, 0.0);
  ASSERT_EQ(st.Points().size(), 2u);
  auto f = [](double x) { return 3.0 * x; };
  const std::vector<std::vector<double>> v{{f(st.Points()[0][0])}, {f(st.Points()[1][0])}};
  std::vector<double> d;
  ASSERT_TRUE(st.Combine({f(0.5)}, true, v, {true, false}, d));
  EXPECT_NEAR(d[0], 3.0, 1e-9);
  EXPECT_FALSE(st.Combine({f(0.5)}, true, v, {false, false}, d));
  // Fixed variable (lower == upper): no points, derivative 0.
  const FiniteDifferenceStencil fixed({0.0}, {0.0}, {0.0}, true, 0.0);
  EXPECT_TRUE(fixed.Points().empty());
}

}  // namespace
}  // namespace dctsync::optimize
