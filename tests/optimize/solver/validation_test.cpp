// Bad input is rejected with std::invalid_argument naming field, value and rule, before any evaluation.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "optimize/solver/algorithms.hpp"
#include "optimize/solver/optimizer.hpp"
#include "tests/optimize/solver/test_problems.hpp"

namespace dctsync::optimize {
namespace {

// Returns the message of the std::invalid_argument thrown by fn ("" if none).
template <class Fn>
std::string InvalidArgumentMessage(Fn&& fn) {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A Rosenbrock whose evaluations are counted, to prove none happens before validation fails.
struct CountedProblem {
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
  Problem problem = [this] {
    Problem p = testing::Rosenbrock();
    auto inner = p.objective;
    auto counter = calls;
    p.objective = [inner, counter](const std::vector<double>& x) {
      ++*counter;
      return inner(x);
    };
    return p;
  }();
};

void ExpectRejected(const std::string& algorithm, const Problem& p, const Options& o,
                    const std::vector<std::string>& fragments, const std::atomic<int>& calls) {
  const std::string msg =
      InvalidArgumentMessage([&] { MakeOptimizer(algorithm)->Minimize(p, o); });
  ASSERT_FALSE(msg.empty()) << algorithm << ": not rejected";
  for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg << " lacks " << f;
  EXPECT_EQ(calls.load(), 0) << "evaluated before rejecting: " << msg;
}

TEST(ValidationTest, UnknownAlgorithmSuggestsTheClosestName) {
  const std::string msg = InvalidArgumentMessage([] { MakeOptimizer("nlopt:LN_BOBYQ"); });
  EXPECT_NE(msg.find("\"nlopt:LN_BOBYQ\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean \"nlopt:LN_BOBYQA\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("ipopt"), std::string::npos) << "lists the known names: " << msg;
  EXPECT_EQ(ClosestAlgorithm("LN_COBYLA"), "nlopt:LN_COBYLA");
  EXPECT_EQ(ClosestAlgorithm("IPOPT"), "ipopt");
  EXPECT_EQ(ClosestAlgorithm("nlopt:gn_direct"), "nlopt:GN_DIRECT_L");
  EXPECT_THROW(MakeOptimizer("nlopt:LN_BOBYQA+LN_COBYLA"), std::invalid_argument);
  EXPECT_THROW(MakeOptimizer("nlopt:G_MLSL_LDS+GN_ESCH"), std::invalid_argument);
  Options o;
  o.algorithm = "bobyqa";
  EXPECT_NE(InvalidArgumentMessage([&] { Minimize(testing::Rosenbrock(), o); }).find("did you mean"),
            std::string::npos);
}

TEST(ValidationTest, EverySupportedNameMakesAnOptimizerOfThatName) {
  for (const std::string& name : SupportedAlgorithms()) {
    EXPECT_EQ(MakeOptimizer(name)->Name(), name);
    EXPECT_FALSE(DescribeAlgorithm(name).empty()) << name;
  }
  EXPECT_EQ(MakeOptimizer("nlopt:G_MLSL_LDS")->Name(), "nlopt:G_MLSL_LDS+LN_BOBYQA");
}

TEST(ValidationTest, ProblemFieldsAreCheckedBeforeAnyEvaluation) {
  for (const std::string algorithm : {"nlopt:LN_BOBYQA", "nlopt:GN_DIRECT_L", "ipopt"}) {
    const Options o;
    {
      CountedProblem c;
      c.problem.lower[1] = 3.0;
      ExpectRejected(algorithm, c.problem, o, {"problem.lower[1] (y) = 3", "problem.upper[1] (y) = 2", "must be <= upper"}, *c.calls);
    }
    {
      CountedProblem c;
      c.problem.start[0] = 2.5;
      ExpectRejected(algorithm, c.problem, o, {"problem.start[0] (x) = 2.5", "outside [-2, 2]"}, *c.calls);
    }
    {
      CountedProblem c;
      c.problem.start[1] = NAN;
      ExpectRejected(algorithm, c.problem, o, {"problem.start[1] (y) = nan", "finite"}, *c.calls);
    }
    {
      CountedProblem c;
      c.problem.upper.pop_back();
      ExpectRejected(algorithm, c.problem, o, {"problem.upper has 1 entries", "must have 2"}, *c.calls);
    }
    {
      CountedProblem c;
      c.problem.scale = {1.0, -1.0};
      ExpectRejected(algorithm, c.problem, o, {"problem.scale[1] (y) = -1", "> 0"}, *c.calls);
    }
    {
      CountedProblem c;
      c.problem.num_constraints = 1;  // but no constraints callback
      ExpectRejected(algorithm, c.problem, o, {"problem.constraints is empty"}, *c.calls);
    }
  }
}

TEST(ValidationTest, OptionFieldsAreCheckedBeforeAnyEvaluation) {
  struct Bad {
    void (*mutate)(Options&);
    std::vector<std::string> fragments;
  };
  const std::vector<Bad> cases = {
      {[](Options& o) { o.max_evaluations = 0; }, {"options.max_evaluations = 0", "must be > 0"}},
      {[](Options& o) { o.max_time_s = 0; }, {"options.max_time_s = 0", "must be > 0"}},
      {[](Options& o) { o.xtol_rel = NAN; }, {"options.xtol_rel = nan", ">= 0"}},
      {[](Options& o) { o.ftol_abs = -1; }, {"options.ftol_abs = -1", ">= 0"}},
      {[](Options& o) { o.multi_start = 0; }, {"options.multi_start = 0", ">= 1"}},
      {[](Options& o) { o.multi_start = 20, o.max_evaluations = 10; }, {"options.multi_start = 20", "at least one evaluation"}},
      {[](Options& o) { o.threads = -2; }, {"options.threads = -2"}},
      {[](Options& o) { o.penalty_weight = INFINITY; }, {"options.penalty_weight = inf"}},
  };
  for (const std::string algorithm : {"nlopt:LN_COBYLA", "ipopt"})
    for (const Bad& b : cases) {
      CountedProblem c;
      Options o;
      b.mutate(o);
      ExpectRejected(algorithm, c.problem, o, b.fragments, *c.calls);
    }
}

TEST(ValidationTest, GlobalAlgorithmsAndMultiStartNeedFiniteBounds) {
  CountedProblem c;
  c.problem.upper[0] = INFINITY;
  ExpectRejected("nlopt:GN_CRS2_LM", c.problem, Options{}, {"problem.lower/upper[0] (x)", "global", "finite bounds"}, *c.calls);
  Options multi;
  multi.multi_start = 3;
  ExpectRejected("nlopt:LN_BOBYQA", c.problem, multi, {"multi-start needs finite bounds"}, *c.calls);
  // A local algorithm accepts the infinite bound.
  const Summary s = MakeOptimizer("nlopt:LN_BOBYQA")->Minimize(c.problem, Options{});
  EXPECT_LE(testing::MaxAbsDiff(s.x, {1.0, 1.0}), 1e-4) << s.BriefReport();
}

TEST(ValidationTest, SummaryStartsAsNotRun) {
  const Summary s;
  EXPECT_EQ(s.status, Status::not_run);
  EXPECT_EQ(s.message, "not run");
  EXPECT_EQ(s.evaluations, 0);
  EXPECT_EQ(ToString(Status::converged_xtol), "converged_xtol");
}

}  // namespace
}  // namespace dctsync::optimize
