// Same seed -> identical Summary, with 1 and 2 threads; budgets, progress callback, stdout silence.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "optimize/solver/optimizer.hpp"
#include "tests/optimize/solver/test_problems.hpp"

namespace dctsync::optimize {
namespace {

bool BitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void ExpectIdentical(const Summary& a, const Summary& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_TRUE(BitwiseEqual(a.x, b.x));
  EXPECT_EQ(std::memcmp(&a.objective, &b.objective, sizeof(double)), 0);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.best_start, b.best_start);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].start, b.history[i].start);
    EXPECT_EQ(std::memcmp(&a.history[i].objective, &b.history[i].objective, sizeof(double)), 0) << i;
  }
  ASSERT_EQ(a.starts.size(), b.starts.size());
  for (std::size_t s = 0; s < a.starts.size(); ++s) {
    EXPECT_TRUE(BitwiseEqual(a.starts[s].start_point, b.starts[s].start_point));
    EXPECT_TRUE(BitwiseEqual(a.starts[s].x, b.starts[s].x));
    EXPECT_EQ(a.starts[s].evaluations, b.starts[s].evaluations);
  }
}

class DeterminismTest : public ::testing::TestWithParam<std::string> {};

TEST_P(DeterminismTest, SameSeedGivesIdenticalSummaryWithOneAndTwoThreads) {
  for (bool constrained : {false, true}) {
    const Problem p = constrained ? testing::ConstrainedQuadratic() : testing::Rosenbrock();
    Options o;
    o.max_evaluations = 2000;
    o.multi_start = 4;
    o.seed = 42;
    o.threads = 1;
    const Summary one = MakeOptimizer(GetParam())->Minimize(p, o);
    o.threads = 2;
    const Summary two = MakeOptimizer(GetParam())->Minimize(p, o);
    const Summary again = MakeOptimizer(GetParam())->Minimize(p, o);
    SCOPED_TRACE(one.BriefReport());
    ExpectIdentical(one, two);
    ExpectIdentical(two, again);
    EXPECT_EQ(one.starts.size(), 4u);
    EXPECT_TRUE(BitwiseEqual(one.starts[0].start_point, p.start)) << "first start is the given one";
  }
}

INSTANTIATE_TEST_SUITE_P(Stochastic, DeterminismTest,
                         ::testing::Values("nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:GN_ESCH",
                                           "nlopt:G_MLSL_LDS+LN_BOBYQA", "nlopt:LN_BOBYQA",
                                           "ipopt"),
                         [](const auto& info) {
                           std::string s;
                           for (char c : info.param) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return s;
                         });

TEST(DeterminismTest, DifferentSeedsGiveDifferentStochasticRuns) {
  Options o;
  o.max_evaluations = 300;
  o.threads = 1;
  const Summary a = MakeOptimizer("nlopt:GN_CRS2_LM")->Minimize(testing::Rosenbrock(), o);
  o.seed = 2;
  const Summary b = MakeOptimizer("nlopt:GN_CRS2_LM")->Minimize(testing::Rosenbrock(), o);
  EXPECT_FALSE(BitwiseEqual(a.x, b.x));
  EXPECT_EQ(b.seed, 2u);
}

TEST(BudgetTest, EveryBackendStaysWithinTheEvaluationBudget) {
  for (const std::string name : {"nlopt:LN_BOBYQA", "nlopt:LN_SBPLX", "nlopt:GN_ESCH",
                                 "nlopt:GN_DIRECT_L", "nlopt:LN_NELDERMEAD", "ipopt"}) {
    for (int budget : {1, 7, 60}) {
      Options o;
      o.max_evaluations = budget;
      o.xtol_rel = 0;  // never converge first
      o.ftol_rel = 0;
      o.kkt_tolerance = 1e-30;
      const Summary s = MakeOptimizer(name)->Minimize(testing::ConstrainedQuadratic(), o);
      EXPECT_LE(s.evaluations, budget) << name;
      if (budget < 60) {  // with 60, Ipopt may stop on its own first (roundoff)
        EXPECT_EQ(s.status, Status::max_evaluations) << name << " " << budget << ": " << s.BriefReport();
      }
    }
  }
}

TEST(ProgressTest, CallbackSeesEveryEvaluationAndCanStopTheRun) {
  for (const std::string name : {"nlopt:LN_COBYLA", "ipopt"}) {
    int calls = 0;
    double last_best = INFINITY;
    bool monotone = true;
    Options o;
    o.progress = [&](const Progress& p) {
      ++calls;
      monotone = monotone && p.evaluations == calls && p.best_objective <= last_best && p.elapsed_s >= 0;
      last_best = p.best_objective;
      return p.evaluations < 25;
    };
    const Summary s = MakeOptimizer(name)->Minimize(testing::Rosenbrock(), o);
    EXPECT_EQ(s.status, Status::stopped_by_callback) << name << ": " << s.BriefReport();
    EXPECT_EQ(calls, s.evaluations);
    EXPECT_GE(s.evaluations, 25);
    EXPECT_LE(s.evaluations, 25 + 4) << "at most the rest of one finite-difference batch";
    EXPECT_TRUE(monotone);
  }
}

TEST(ProgressTest, WallTimeBudgetStopsTheRun) {
  Problem p = testing::Rosenbrock();
  auto inner = p.objective;
  p.objective = [inner](const std::vector<double>& x) {
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(200)) {
    }
    return inner(x);
  };
  Options o;
  o.max_time_s = 0.02;
  o.max_evaluations = 100000;
  o.xtol_rel = 0;
  o.ftol_rel = 0;
  const Summary s = MakeOptimizer("nlopt:GN_DIRECT_L")->Minimize(p, o);
  EXPECT_EQ(s.status, Status::max_time) << s.BriefReport();
  EXPECT_LT(s.wall_s, 0.5);
}

TEST(IpoptTest, PrintsNothingToStdout) {
  ::testing::internal::CaptureStdout();
  const Summary s = MakeOptimizer("ipopt")->Minimize(testing::ConstrainedQuadratic(), Options{});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(out, "");
  EXPECT_EQ(s.status, Status::converged) << s.BriefReport();
}

TEST(IpoptTest, ForwardDifferencesAndInfiniteBoundsWork) {
  Problem p = testing::ConstrainedQuadratic();
  p.lower = {-INFINITY, -INFINITY};
  p.upper = {INFINITY, INFINITY};
  Options o;
  o.central_differences = false;
  const Summary s = MakeOptimizer("ipopt")->Minimize(p, o);
  EXPECT_TRUE(s.feasible) << s.BriefReport();
  EXPECT_LE(testing::MaxAbsDiff(s.x, {1.0, 1.0}), 1e-4) << s.BriefReport();
}

TEST(MultiStartTest, SplitsTheBudgetAndReportsEveryStart) {
  Options o;
  o.max_evaluations = 1003;
  o.multi_start = 4;
  const Summary s = MakeOptimizer("nlopt:LN_BOBYQA")->Minimize(testing::Rosenbrock(), o);
  ASSERT_EQ(s.starts.size(), 4u);
  EXPECT_EQ(s.starts[0].budget, 251);
  EXPECT_EQ(s.starts[3].budget, 250);
  int total = 0;
  for (const StartResult& r : s.starts) {
    total += r.evaluations;
    EXPECT_LE(r.evaluations, r.budget);
    EXPECT_NE(r.status, Status::not_run);
  }
  EXPECT_EQ(total, s.evaluations);
  EXPECT_GE(s.best_start, 0);
  EXPECT_NE(s.message.find("best of 4 starts"), std::string::npos) << s.message;
  for (std::size_t i = 0; i < s.history.size(); ++i) {
    EXPECT_EQ(s.history[i].evaluation, static_cast<int>(i));
    if (i > 0) {
      EXPECT_LE(s.history[i].best_objective, s.history[i - 1].best_objective);
    }
  }
}

}  // namespace
}  // namespace dctsync::optimize
