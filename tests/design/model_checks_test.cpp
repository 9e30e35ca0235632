#include "design/model_checks.hpp"

#include <gtest/gtest.h>

namespace dctsync::design::detail {
namespace {

TEST(ModelChecks, PlantDegreeRulesIgnoreExactLeadingZerosOfNum) {
  EXPECT_NO_THROW(CheckPlantDegrees({0.0, 0.0, 1.0}, {1.0, 1.0}));  // num = 1 after trimming
  EXPECT_THROW(CheckPlantDegrees({1.0, 0.0, 1.0}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_NO_THROW(CheckRationalStructure({0.0}, {2.0}));
}

}  // namespace
}  // namespace dctsync::design::detail
