// Every back end on Rosenbrock and on a constrained quadratic with a known KKT point.

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <string>

#include "optimize/solver/solver.hpp"
#include "tests/optimize/solver/test_problems.hpp"

namespace dctsync::optimize {
namespace {

using testing::ConstrainedQuadratic;
using testing::MaxAbsDiff;
using testing::Rosenbrock;

// Named tolerances on x (max norm) per algorithm class.
constexpr double kLocalTolerance = 1e-4;
constexpr double kGlobalTolerance = 1e-2;
// NLopt's ESCH stagnates in Rosenbrock's curved valley: with 1e5 evaluations and seeds 1..5 it ends
// 0.012 .. 0.36 from (1, 1) (f 6e-5 .. 4e-2), so on Rosenbrock it is only held to reaching the
// valley. On the constrained quadratic it meets kGlobalTolerance.
constexpr double kEschRosenbrockTolerance = 0.5;

struct Case {
  std::string algorithm;
  int max_evaluations;  // a reasonable budget for a cheap 2-D function
  double tolerance;
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.algorithm; }

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string s;
  for (char c : info.param.algorithm) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

class RosenbrockTest : public ::testing::TestWithParam<Case> {};

TEST_P(RosenbrockTest, FindsTheMinimum) {
  const Case& c = GetParam();
  Options options;
  options.max_evaluations = c.max_evaluations;
  options.threads = 1;
  const Summary s = MakeOptimizer(c.algorithm)->Minimize(Rosenbrock(), options);
  SCOPED_TRACE(s.BriefReport());
  EXPECT_TRUE(IsUsable(s.status)) << ToString(s.status);
  EXPECT_LE(MaxAbsDiff(s.x, {1.0, 1.0}), c.tolerance);
  EXPECT_LE(s.objective, c.tolerance < 0.1 ? c.tolerance : 0.05);
  EXPECT_TRUE(s.feasible);
  EXPECT_LE(s.evaluations, c.max_evaluations);
  EXPECT_EQ(static_cast<int>(s.history.size()), s.evaluations);
  std::printf("[ rosenbrock ] %-28s |x-x*| = %.2e  f = %.2e  evals = %d  %s\n", c.algorithm.c_str(),
              MaxAbsDiff(s.x, {1.0, 1.0}), s.objective, s.evaluations,
              std::string(ToString(s.status)).c_str());
}

INSTANTIATE_TEST_SUITE_P(
    AllBackends, RosenbrockTest,
    ::testing::Values(Case{"nlopt:LN_BOBYQA", 2000, kLocalTolerance},
                      Case{"nlopt:LN_COBYLA", 20000, kLocalTolerance},
                      Case{"nlopt:LN_SBPLX", 5000, kLocalTolerance},
                      Case{"nlopt:LN_NELDERMEAD", 5000, kLocalTolerance},
                      Case{"ipopt", 2000, kLocalTolerance},
                      Case{"nlopt:GN_CRS2_LM", 20000, kGlobalTolerance},
                      Case{"nlopt:GN_ISRES", 50000, kGlobalTolerance},
                      Case{"nlopt:GN_DIRECT_L", 5000, kGlobalTolerance},
                      Case{"nlopt:GN_ESCH", 100000, kEschRosenbrockTolerance},
                      Case{"nlopt:G_MLSL_LDS+LN_BOBYQA", 5000, kGlobalTolerance}),
    CaseName);

class ConstrainedTest : public ::testing::TestWithParam<Case> {};

TEST_P(ConstrainedTest, FindsTheKktPoint) {
  const Case& c = GetParam();
  Options options;
  options.max_evaluations = c.max_evaluations;
  options.threads = 1;
  const Summary s = MakeOptimizer(c.algorithm)->Minimize(ConstrainedQuadratic(), options);
  SCOPED_TRACE(s.BriefReport());
  EXPECT_TRUE(IsUsable(s.status)) << ToString(s.status);
  EXPECT_TRUE(s.feasible);
  EXPECT_LE(s.max_violation, options.constraint_tolerance);
  ASSERT_EQ(s.constraints.size(), 2u);
  EXPECT_LE(MaxAbsDiff(s.x, {1.0, 1.0}), c.tolerance);
  EXPECT_NEAR(s.objective, 1.0, 4 * c.tolerance);
  std::printf("[ constrained ] %-28s |x-x*| = %.2e  f-1 = %+.2e  viol = %.1e  evals = %d  %s\n",
              c.algorithm.c_str(), MaxAbsDiff(s.x, {1.0, 1.0}), s.objective - 1.0, s.max_violation,
              s.evaluations, std::string(ToString(s.status)).c_str());
}

INSTANTIATE_TEST_SUITE_P(
    AllBackends, ConstrainedTest,
    ::testing::Values(Case{"nlopt:LN_BOBYQA", 5000, kLocalTolerance},
                      Case{"nlopt:LN_COBYLA", 5000, kLocalTolerance},
                      Case{"nlopt:LN_SBPLX", 10000, kLocalTolerance},
                      Case{"nlopt:LN_NELDERMEAD", 10000, kLocalTolerance},
                      Case{"ipopt", 2000, kLocalTolerance},
                      Case{"nlopt:GN_CRS2_LM", 20000, kGlobalTolerance},
                      Case{"nlopt:GN_ISRES", 50000, kGlobalTolerance},
                      Case{"nlopt:GN_DIRECT_L", 10000, kGlobalTolerance},
                      Case{"nlopt:GN_ESCH", 20000, kGlobalTolerance},
                      Case{"nlopt:G_MLSL_LDS+LN_BOBYQA", 5000, kGlobalTolerance}),
    CaseName);

}  // namespace
}  // namespace dctsync::optimize
