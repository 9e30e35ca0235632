// Failed evaluations: NaN/inf is a penalty and the run goes on; a throwing callback stops the run
// with solver_failure and never crashes.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "optimize/solver/optimizer.hpp"
#include "tests/optimize/solver/test_problems.hpp"

namespace dctsync::optimize {
namespace {

const std::vector<std::string> kSomeBackends = {"nlopt:LN_BOBYQA", "nlopt:LN_COBYLA",
                                                "nlopt:GN_DIRECT_L", "nlopt:GN_ISRES", "ipopt"};

TEST(FailureTest, ThrowingObjectiveIsReportedAsSolverFailure) {
  for (const std::string& algorithm : kSomeBackends) {
    for (bool constrained : {false, true}) {
      Problem p = constrained ? testing::ConstrainedQuadratic() : testing::Rosenbrock();
      auto inner = p.objective;
      auto calls = std::make_shared<int>(0);
      p.objective = [inner, calls](const std::vector<double>& x) {
        if (++*calls == 10) throw std::runtime_error("simulation exploded");
        return inner(x);
      };
      Options o;
      o.max_evaluations = 500;
      o.threads = 1;
      Summary s;
      ASSERT_NO_THROW(s = MakeOptimizer(algorithm)->Minimize(p, o)) << algorithm;
      EXPECT_EQ(s.status, Status::solver_failure) << algorithm << ": " << s.BriefReport();
      EXPECT_NE(s.message.find("simulation exploded"), std::string::npos) << s.message;
      EXPECT_NE(s.message.find("evaluation 9"), std::string::npos) << s.message;
      // Stops right after the throw; Ipopt finishes recording the finite-difference batch
      // (2n = 4 points evaluated concurrently) the throw happened in.
      EXPECT_GE(s.evaluations, 10) << algorithm;
      EXPECT_LE(s.evaluations, algorithm == "ipopt" ? 13 : 10) << algorithm;
      EXPECT_EQ(s.failed_evaluations, 1);
      EXPECT_TRUE(s.history[9].failed);
      EXPECT_TRUE(std::isfinite(s.objective)) << "the best of the 9 good points is kept";
    }
  }
}

TEST(FailureTest, ThrowingOrMisSizedConstraintsAreSolverFailures) {
  for (const std::string& algorithm : kSomeBackends) {
    Problem p = testing::ConstrainedQuadratic();
    p.constraints = [](const std::vector<double>&) -> std::vector<double> {
      throw std::logic_error("no constraint today");
    };
    Summary s = MakeOptimizer(algorithm)->Minimize(p, Options{});
    EXPECT_EQ(s.status, Status::solver_failure) << algorithm;
    EXPECT_NE(s.message.find("no constraint today"), std::string::npos) << s.message;

    p.constraints = [](const std::vector<double>&) { return std::vector<double>{0.0}; };
    s = MakeOptimizer(algorithm)->Minimize(p, Options{});
    EXPECT_EQ(s.status, Status::solver_failure) << algorithm;
    EXPECT_NE(s.message.find("returned 1 values; problem.num_constraints = 2"), std::string::npos)
        << s.message;
  }
}

TEST(FailureTest, NanRegionIsAvoidedAndTheRunConverges) {
  // Rosenbrock that "fails to simulate" (NaN, or +inf) on the corner x + y < -1 of the box, which
  // the valley y = x^2 (x + y >= -1/4) does not cross, so the failures create no false minimum.
  for (const std::string& algorithm : kSomeBackends) {
    for (double bad : {NAN, INFINITY}) {
      Problem p = testing::Rosenbrock();
      auto inner = p.objective;
      p.objective = [inner, bad](const std::vector<double>& x) {
        return x[0] + x[1] < -1.0 ? bad : inner(x);
      };
      Options o;
      o.max_evaluations = 20000;
      o.threads = 1;
      const Summary s = MakeOptimizer(algorithm)->Minimize(p, o);
      SCOPED_TRACE(algorithm + ": " + s.BriefReport());
      EXPECT_TRUE(IsUsable(s.status));
      EXPECT_LE(testing::MaxAbsDiff(s.x, {1.0, 1.0}), 1e-2);
      EXPECT_TRUE(std::isfinite(s.objective));
      for (const HistoryEntry& h : s.history) EXPECT_EQ(h.failed, !std::isfinite(h.objective));
      if (algorithm.find(":GN_") != std::string::npos) {
        EXPECT_GT(s.failed_evaluations, 0);
      }
      std::printf("[ nan region ] %-20s bad=%s |x-x*| = %.1e, %d of %d evaluations failed\n",
                  algorithm.c_str(), std::isnan(bad) ? "nan" : "inf",
                  testing::MaxAbsDiff(s.x, {1.0, 1.0}), s.failed_evaluations, s.evaluations);
    }
  }
}

TEST(FailureTest, NanEverywhereEndsWithoutCrashOrFeasiblePoint) {
  for (const std::string& algorithm : kSomeBackends) {
    Problem p = testing::Rosenbrock();
    p.objective = [](const std::vector<double>&) { return NAN; };
    Options o;
    o.max_evaluations = 300;
    const Summary s = MakeOptimizer(algorithm)->Minimize(p, o);
    EXPECT_NE(s.status, Status::not_run) << algorithm;
    EXPECT_FALSE(s.feasible) << algorithm;
    EXPECT_EQ(s.failed_evaluations, s.evaluations) << algorithm;
    EXPECT_LE(s.evaluations, 300) << algorithm;
  }
}

}  // namespace
}  // namespace dctsync::optimize

namespace dctsync::optimize {
namespace {

TEST(FailureTest, IpoptBacktracksFromNanIteratesAndFiniteDifferencePoints) {
  // A quadratic with minimum (0.5, 0.5) that fails (NaN) just right of it: Ipopt's line search
  // and half of the central-difference points land in the failing half-plane and must cope.
  Problem p = testing::Rosenbrock();
  p.objective = [](const std::vector<double>& v) {
    const double a = v[0] - 0.5, b = v[1] - 0.5;
    return v[0] > 0.5 + 1e-7 ? NAN : a * a + 3 * b * b + a * b;
  };
  p.start = {-1.5, -1.5};
  Options o;
  o.threads = 1;
  o.max_evaluations = 500;
  const Summary s = MakeOptimizer("ipopt")->Minimize(p, o);
  EXPECT_TRUE(IsUsable(s.status)) << s.BriefReport();
  EXPECT_GT(s.failed_evaluations, 0);
  EXPECT_LE(testing::MaxAbsDiff(s.x, {0.5, 0.5}), 1e-4) << s.BriefReport();
}

}  // namespace
}  // namespace dctsync::optimize
