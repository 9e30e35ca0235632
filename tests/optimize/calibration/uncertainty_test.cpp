// Gauss–Newton uncertainty on linear models, where it is exact: the covariance of ordinary least
// squares s²(JᵀJ)⁻¹, and directions the data cannot see named as such.

#include <gtest/gtest.h>

#include "optimize/calibration/uncertainty.hpp"

namespace dctsync::optimize::calibration {
namespace {

// A straight line y = a + b t on t = 0..1 (10 points): the textbook regression.
TEST(Uncertainty, LinearRegressionCovarianceIsResidualVarianceTimesTheInverseNormalMatrix) {
  const int n = 10;
  Eigen::MatrixXd j(n, 2);
  std::vector<double> r(n);
  for (int k = 0; k < n; ++k) {
    j(k, 0) = 100.0;  // residual rows per unit of the box-scaled parameter
    j(k, 1) = 100.0 * k / (n - 1.0);
    r[static_cast<std::size_t>(k)] = (k % 3 == 0 ? 1.0 : -0.5) * 0.9;
  }
  const auto u = AnalyseUncertainty(j, r, {"a", "b"});
  ASSERT_TRUE(u.ok) << u.message;
  double ssr = 0.0;
  for (double v : r) ssr += v * v;
  EXPECT_NEAR(u.residual_variance, ssr / (n - 2), 1e-15);
  const Eigen::MatrixXd expected = u.residual_variance * (j.transpose() * j).inverse();
  EXPECT_LT((u.covariance - expected).norm(), 1e-12 * expected.norm());
  EXPECT_TRUE(u.identifiable[0] && u.identifiable[1]);
  EXPECT_TRUE(u.unidentifiable.empty());
  // Intercept and slope of a line fitted on t >= 0 are negatively correlated.
  EXPECT_LT(u.covariance(0, 1), 0.0);
}

// y = (a + b)·t: only a + b is seen; c moves the fit by far less than the noise over its whole box.
TEST(Uncertainty, NamesACombinationOnlyDeterminedTogetherAndAParameterTheDataCannotSee) {
  const int n = 20;
  Eigen::MatrixXd j(n, 3);
  std::vector<double> r(n, 1.0);
  for (int k = 0; k < n; ++k) {
    j(k, 0) = j(k, 1) = 50.0 * (k + 1) / n;
    j(k, 2) = 1e-3;
  }
  const auto u = AnalyseUncertainty(j, r, {"plant.fork.coulomb_friction_N", "plant.sleeve.detent.forces_N", "plant.x"});
  ASSERT_TRUE(u.ok);
  EXPECT_FALSE(u.identifiable[0]);
  EXPECT_FALSE(u.identifiable[1]);
  EXPECT_FALSE(u.identifiable[2]);
  ASSERT_EQ(u.unidentifiable.size(), 2u);
  const std::string all = u.unidentifiable[0] + " | " + u.unidentifiable[1];
  EXPECT_NE(all.find("plant.fork.coulomb_friction_N and plant.sleeve.detent.forces_N are only determined together"),
            std::string::npos) << all;
  EXPECT_NE(all.find("plant.x is not determined by the data"), std::string::npos) << all;
  EXPECT_EQ(u.covariance.norm(), 0.0);
}

TEST(Uncertainty, TooFewResidualsIsAStatusNotACrash) {
  const auto u = AnalyseUncertainty(Eigen::MatrixXd::Ones(2, 2), {0.1, 0.2}, {"a", "b"});
  EXPECT_FALSE(u.ok);
  EXPECT_NE(u.message.find("fewer residuals"), std::string::npos);
}

}  // namespace
}  // namespace dctsync::optimize::calibration
