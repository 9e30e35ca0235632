#include "design/state_space.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dctsync::design {

StateSpace ToStateSpace(const Polynomial& num_in, const Polynomial& den) {
  if (den.Leading() == 0.0) {
    throw std::invalid_argument("den leading coefficient is 0; must be nonzero");
  }
  const Polynomial num = num_in.Trimmed();
  const int n = den.Degree();
  if (num.Degree() > n) {
    throw std::invalid_argument("num degree " + std::to_string(num.Degree()) + " > den degree " +
                                std::to_string(n) + "; a state-space model needs a proper function");
  }
  const double lead = den.Leading();
  StateSpace ss;
  ss.D = num.Coefficient(n) / lead;
  ss.A = Eigen::MatrixXd::Zero(n, n);
  ss.B = Eigen::VectorXd::Zero(n);
  ss.C = Eigen::RowVectorXd::Zero(n);
  if (n == 0) return ss;
  for (int i = 0; i + 1 < n; ++i) ss.A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) {
    ss.A(n - 1, j) = -den.Coefficient(j) / lead;
    ss.C(j) = num.Coefficient(j) / lead - ss.D * den.Coefficient(j) / lead;
  }
  ss.B(n - 1) = 1.0;
  return ss;
}

StateSpace ToStateSpace(const TransferFunction& g) {
  ValidateStructure(g);
  return ToStateSpace(g.num, g.den);
}

Eigen::VectorXd BalancingScales(const Eigen::MatrixXd& M) {
  const Eigen::Index n = M.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  Eigen::MatrixXd B = M;
  bool converged = false;
  for (int sweep = 0; sweep < 100 && !converged; ++sweep) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double c = B.col(i).norm() - std::abs(B(i, i));
      const double r = B.row(i).norm() - std::abs(B(i, i));
      if (c <= 0.0 || r <= 0.0) continue;
      const double f = std::exp2(std::round(0.5 * std::log2(r / c)));
      if ((c * f) * (c * f) + (r / f) * (r / f) < 0.95 * (c * c + r * r)) {
        converged = false;
        d(i) *= f;
        B.row(i) /= f;
        B.col(i) *= f;
      }
    }
  }
  return d;
}

StateSpace Balanced(const StateSpace& ss) {
  const Eigen::VectorXd d = BalancingScales(ss.A);
  StateSpace b;
  b.A = d.cwiseInverse().asDiagonal() * ss.A * d.asDiagonal();
  b.B = d.cwiseInverse().asDiagonal() * ss.B;
  b.C = ss.C * d.asDiagonal();
  b.D = ss.D;
  return b;
}

Polynomial CharacteristicPolynomial(const Eigen::MatrixXd& M) {
  if (M.rows() == 0) return {1.0};
  const Eigen::VectorXd d = BalancingScales(M);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * M * d.asDiagonal();
  const Eigen::VectorXcd eig = balanced.eigenvalues();
  return Polynomial::FromRoots({eig.data(), eig.data() + eig.size()});
}

RationalFunction ToRational(const StateSpace& ss) {
  const Polynomial den = CharacteristicPolynomial(ss.A);
  const double bc = ss.B.norm() * ss.C.norm();
  if (bc == 0.0) return {ss.D * den, den};
  // alpha makes the rank-one update as large as A itself, so the difference of the two
  // characteristic polynomials does not cancel to rounding noise.
  const double a_norm = ss.A.norm();
  const double alpha = a_norm > 0.0 ? a_norm / bc : 1.0;
  const Polynomial updated = CharacteristicPolynomial(ss.A - alpha * ss.B * ss.C);
  const Polynomial strictly_proper = (1.0 / alpha) * (updated - den);
  return {strictly_proper + ss.D * den, den};
}

TransferFunction ToTransferFunction(const StateSpace& ss, double input_delay_s) {
  RationalFunction r = ToRational(ss);
  if (r.num.Degree() < 0) r.num = {0.0};
  return {r.num, r.den, input_delay_s};
}

}  // namespace dctsync::design
