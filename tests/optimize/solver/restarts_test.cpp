// Restarts: a converged start with budget left starts again from its best point while it improves.

#include <gtest/gtest.h>

#include "optimize/solver/solver.hpp"
#include "tests/optimize/solver/test_problems.hpp"

namespace dctsync::optimize {
namespace {

TEST(Restarts, ALooselyConvergedSearchGoesOnFromItsBestPoint) {
  for (const char* algorithm : {"nlopt:LN_COBYLA", "nlopt:LN_BOBYQA", "nlopt:LN_NELDERMEAD"}) {
    Options o;
    o.algorithm = algorithm;
    o.max_evaluations = 3000;
    o.xtol_rel = 1e-2;  // stops far from Rosenbrock's minimum at (1, 1)
    o.ftol_rel = 0.0;
    const Summary once = Minimize(testing::Rosenbrock(), o);
    o.restarts = 50;
    const Summary again = Minimize(testing::Rosenbrock(), o);
    ASSERT_EQ(once.status, Status::converged_xtol) << algorithm << ": " << once.message;
    EXPECT_GT(once.objective, 1e-6) << algorithm;  // the loose stop is short of the minimum ...
    EXPECT_LT(again.objective, once.objective) << algorithm;  // ... and the restarts go on
    EXPECT_GT(again.evaluations, once.evaluations) << algorithm;
    EXPECT_NE(again.message.find("restarts from the best point"), std::string::npos) << again.message;
  }
}

TEST(Restarts, NegativeCountIsRejected) {
  Options o;
  o.restarts = -1;
  EXPECT_THROW(ValidateOptions(o), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::optimize
