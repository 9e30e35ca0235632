#include "design/state_space.hpp"

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

TEST(StateSpace, ControllableCanonicalFormReproducesTransferFunction) {
  const TransferFunction g{{2.0, 3.0, 1.0, 4.0}, {2.0, 1.0, 5.0, 7.0}, 0.0};  // biproper
  const StateSpace ss = ToStateSpace(g);
  ASSERT_EQ(ss.A.rows(), 3);
  EXPECT_DOUBLE_EQ(ss.D, 1.0);
  for (const std::complex<double> s : {std::complex<double>(0.0, 0.5), {1.0, 2.0}, {-3.0, 0.1}}) {
    const Eigen::MatrixXcd resolvent = (s * Eigen::MatrixXcd::Identity(3, 3) - ss.A.cast<std::complex<double>>()).inverse();
    const std::complex<double> v = (ss.C.cast<std::complex<double>>() * resolvent * ss.B.cast<std::complex<double>>())(0) + ss.D;
    EXPECT_NEAR(std::abs(v - Evaluate(g, s)), 0.0, 1e-13);
  }
}

TEST(StateSpace, RoundTripRecoversCoefficients) {
  // Badly scaled: poles at −1, −1e3 and a pair near 850 rad/s, like a stiff mechanism.
  const Polynomial den = Polynomial::FromRoots({-1.0, -1e3, {-40.0, 850.0}, {-40.0, -850.0}, 0.0});
  const TransferFunction g{3e4 * Polynomial({0.25, 100.0, 1e5}), den, 0.0};
  const TransferFunction back = ToTransferFunction(ToStateSpace(g));
  const double lead = back.den.Leading();
  for (int i = 0; i <= 5; ++i) EXPECT_NEAR(back.den.Coefficient(i) / lead, den.Coefficient(i), 1e-10 * std::abs(den.Coefficient(i)) + 1e-300);
  for (int i = 0; i <= 2; ++i) EXPECT_NEAR(back.num.Coefficient(i) / lead, g.num.Coefficient(i), 1e-9 * std::abs(g.num.Coefficient(i)));
  EXPECT_NEAR(back.num.Trimmed(1e-12).Degree(), 2, 0);
}

TEST(StateSpace, BalancingIsASimilarityThatEqualisesNorms) {
  Eigen::MatrixXd M(2, 2);
  M << 1.0, 1e6, 1e-6, 2.0;
  const Eigen::VectorXd d = BalancingScales(M);
  const Eigen::MatrixXd B = d.cwiseInverse().asDiagonal() * M * d.asDiagonal();
  const double ratio = std::abs(B(0, 1)) / std::abs(B(1, 0));  // 1e12 before balancing
  EXPECT_GT(ratio, 0.25);  // power-of-2 scales balance to within a factor 4
  EXPECT_LT(ratio, 4.0);
  EXPECT_NEAR(CharacteristicPolynomial(M).Coefficient(0), 2.0 - 1.0, 1e-9);  // det = 2 − 1
  EXPECT_THROW(ToStateSpace(Polynomial{1.0, 0.0, 0.0}, Polynomial{1.0, 1.0}), std::invalid_argument);
}

// A reducible matrix (zero last row, as in the augmented state of a fractionally delayed ZOH
// model) has no finite balance; the scales stay finite and the characteristic polynomial is
// det of the leading block times x. Found by the design property test: the same block in a
// 0.64 s sampled model had made the scales, and the discrete transfer function, NaN.
TEST(StateSpace, BalancingAReducibleMatrixStaysFinite) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(3, 3);
  M << 1.0, 0.01, 2.0,
       -5e-5, 0.99, 0.02,
       0.0, 0.0, 0.0;
  const Eigen::VectorXd d = BalancingScales(M);
  EXPECT_TRUE(d.allFinite());
  const Polynomial p = CharacteristicPolynomial(M);
  // det(xI − M) = x·((x − 1)(x − 0.99) + 5e-7).
  const Polynomial expected = Polynomial{1.0, 0.0} * Polynomial{1.0, -1.99, 0.99 + 5e-7};
  for (int i = 0; i <= 3; ++i) EXPECT_NEAR(p.Coefficient(i), expected.Coefficient(i), 1e-12);
}

}  // namespace
}  // namespace dctsync::design
