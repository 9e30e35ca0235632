#include "design/scalar_solvers.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

TEST(ScalarSolvers, BrentFindsRootToMachinePrecision) {
  EXPECT_NEAR(FindRootBrent([](double x) { return x * x - 2.0; }, 0.0, 2.0), std::sqrt(2.0), 4e-16);
  EXPECT_NEAR(FindRootBrent([](double x) { return std::cos(x) - x; }, 0.0, 1.0), 0.7390851332151607, 2e-16);
  EXPECT_THROW(FindRootBrent([](double x) { return x * x + 1.0; }, -1.0, 1.0), std::invalid_argument);
}

TEST(ScalarSolvers, GoldenSectionFindsMaximum) {
  EXPECT_NEAR(MaximizeGolden([](double x) { return -(x - 1.3) * (x - 1.3); }, 0.0, 3.0), 1.3, 1e-8);
}

}  // namespace
}  // namespace dctsync::design
