#include "design/state_space.hpp"

#include <cmath>
#include <complex>
#include <vector>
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

namespace {
constexpr double kMaxBalancingExponent = 64.0;  // scales stay within 2^±64
}  // namespace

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
      // A reducible matrix (e.g. a zero row) has no finite balance: bounded scales end the drift.
      if (std::abs(std::log2(d(i) * f)) > kMaxBalancingExponent) continue;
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

namespace {

// Returns the numerator of den(x)·C(xI − A)^{−1}B (degree < n) by interpolation at n points
// on a circle enclosing the eigenvalues: the values are exact resolvent solves, and the
// inverse DFT on a circle is well conditioned. (Differencing two characteristic polynomials
// cancels catastrophically when the numerator is small against den, as for ZOH models.)
Polynomial StrictlyProperNumerator(const StateSpace& ss, const Polynomial& den, const Eigen::VectorXcd& eigenvalues) {
  const Eigen::Index n = ss.A.rows();
  double radius = 0.0;
  for (const auto& e : eigenvalues) radius = std::max(radius, std::abs(e));
  radius = radius > 0.0 ? 1.5 * radius : 1.0;
  const std::complex<double> unit(0.0, 1.0);
  const Eigen::MatrixXcd A = ss.A.cast<std::complex<double>>();
  const Eigen::VectorXcd B = ss.B.cast<std::complex<double>>();
  const Eigen::RowVectorXcd C = ss.C.cast<std::complex<double>>();
  const double offset = 0.3183 * 2.0 * M_PI / static_cast<double>(n);  // keeps points off the real axis
  std::vector<std::complex<double>> values(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> z = radius * std::exp(unit * (2.0 * M_PI * static_cast<double>(k) / n + offset));
    const Eigen::MatrixXcd resolvent = z * Eigen::MatrixXcd::Identity(n, n) - A;
    const std::complex<double> h = (C * resolvent.partialPivLu().solve(B))(0);
    values[static_cast<std::size_t>(k)] = den(z) * h;
  }
  std::vector<double> ascending(static_cast<std::size_t>(n));
  for (Eigen::Index m = 0; m < n; ++m) {
    std::complex<double> sum = 0.0;
    for (Eigen::Index k = 0; k < n; ++k)
      sum += values[static_cast<std::size_t>(k)] * std::exp(-unit * (2.0 * M_PI * static_cast<double>(k * m) / n));
    const std::complex<double> scale = std::pow(radius, static_cast<double>(m)) * std::exp(unit * (offset * m));
    ascending[static_cast<std::size_t>(m)] = (sum / (static_cast<double>(n) * scale)).real();
  }
  return Polynomial::FromAscending(ascending);
}

}  // namespace

RationalFunction ToRational(const StateSpace& ss) {
  if (ss.A.rows() == 0) return {Polynomial{ss.D}, Polynomial{1.0}};
  const Eigen::VectorXd d = BalancingScales(ss.A);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * ss.A * d.asDiagonal();
  const Eigen::VectorXcd eig = balanced.eigenvalues();
  const Polynomial den = Polynomial::FromRoots({eig.data(), eig.data() + eig.size()});
  if (ss.B.norm() * ss.C.norm() == 0.0) return {ss.D * den, den};
  return {StrictlyProperNumerator(Balanced(ss), den, eig) + ss.D * den, den};
}

TransferFunction ToTransferFunction(const StateSpace& ss, double input_delay_s) {
  RationalFunction r = ToRational(ss);
  if (r.num.Degree() < 0) r.num = {0.0};
  return {r.num, r.den, input_delay_s};
}

}  // namespace dctsync::design
