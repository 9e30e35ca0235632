#include "design/polynomial.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/Polynomials>

namespace dctsync::design {

namespace {

// Removes exactly-zero highest-power coefficients produced by cancellation in a sum.
std::vector<double> DropZeroLeading(std::vector<double> ascending) {
  while (!ascending.empty() && ascending.back() == 0.0) ascending.pop_back();
  return ascending;
}

}  // namespace

Polynomial::Polynomial(std::vector<double> descending) : ascending_(std::move(descending)) {
  std::reverse(ascending_.begin(), ascending_.end());
}

Polynomial::Polynomial(std::initializer_list<double> descending)
    : Polynomial(std::vector<double>(descending)) {}

Polynomial Polynomial::FromAscending(std::vector<double> ascending) {
  Polynomial p;
  p.ascending_ = std::move(ascending);
  return p;
}

Polynomial Polynomial::FromRoots(const std::vector<std::complex<double>>& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (const auto& r : roots) {
    c.insert(c.begin(), 0.0);  // multiply by x
    for (std::size_t i = 0; i + 1 < c.size(); ++i) c[i] -= r * c[i + 1];
  }
  std::vector<double> ascending(c.size());
  std::transform(c.begin(), c.end(), ascending.begin(), [](auto v) { return v.real(); });
  return FromAscending(std::move(ascending));
}

Polynomial Polynomial::Monomial(double coefficient, int power) {
  std::vector<double> ascending(static_cast<std::size_t>(power) + 1, 0.0);
  ascending.back() = coefficient;
  return FromAscending(std::move(ascending));
}

std::vector<double> Polynomial::Descending() const {
  return {ascending_.rbegin(), ascending_.rend()};
}

double Polynomial::Coefficient(int power) const {
  return power >= 0 && power <= Degree() ? ascending_[static_cast<std::size_t>(power)] : 0.0;
}

bool Polynomial::IsZero() const {
  return std::all_of(ascending_.begin(), ascending_.end(), [](double c) { return c == 0.0; });
}

bool Polynomial::IsFinite() const {
  return std::all_of(ascending_.begin(), ascending_.end(), [](double c) { return std::isfinite(c); });
}

Polynomial Polynomial::Trimmed(double relative_tolerance) const {
  double largest = 0.0;
  for (double c : ascending_) largest = std::max(largest, std::abs(c));
  std::vector<double> a = ascending_;
  while (!a.empty() && std::abs(a.back()) <= relative_tolerance * largest) a.pop_back();
  return FromAscending(std::move(a));
}

int Polynomial::RootMultiplicityAtZero() const {
  int k = 0;
  while (k < Degree() && ascending_[static_cast<std::size_t>(k)] == 0.0) ++k;
  return k;
}

Polynomial Polynomial::Reciprocal(int degree) const {
  if (degree < Degree()) {
    throw std::invalid_argument("reciprocal degree " + std::to_string(degree) +
                                " is below the polynomial degree " + std::to_string(Degree()) +
                                "; must be >= it");
  }
  std::vector<double> a = ascending_;
  a.resize(static_cast<std::size_t>(degree) + 1, 0.0);
  std::reverse(a.begin(), a.end());
  return FromAscending(std::move(a));
}

std::complex<double> Polynomial::operator()(std::complex<double> x) const {
  std::complex<double> y = 0.0;
  for (auto it = ascending_.rbegin(); it != ascending_.rend(); ++it) y = y * x + *it;
  return y;
}

double Polynomial::operator()(double x) const {
  double y = 0.0;
  for (auto it = ascending_.rbegin(); it != ascending_.rend(); ++it) y = y * x + *it;
  return y;
}

Polynomial Polynomial::Derivative() const {
  if (ascending_.size() <= 1) return FromAscending({0.0});
  std::vector<double> d(ascending_.size() - 1);
  for (std::size_t i = 1; i < ascending_.size(); ++i) d[i - 1] = static_cast<double>(i) * ascending_[i];
  return FromAscending(std::move(d));
}

std::vector<std::complex<double>> Polynomial::Roots() const {
  const Polynomial p = Trimmed();
  if (p.ascending_.empty()) {
    throw std::invalid_argument("roots of the zero polynomial are undefined; need a nonzero coefficient");
  }
  const int zeros = p.RootMultiplicityAtZero();
  std::vector<std::complex<double>> roots(static_cast<std::size_t>(zeros), 0.0);
  const int rest = p.Degree() - zeros;
  if (rest == 1) {
    roots.emplace_back(-p.Coefficient(zeros) / p.Coefficient(zeros + 1));
  } else if (rest > 1) {
    Eigen::VectorXd c(rest + 1);
    for (int i = 0; i <= rest; ++i) c(i) = p.Coefficient(zeros + i);
    // What Eigen::PolynomialSolver does (balanced companion matrix, eigenvalues, real roots cleaned
    // of imaginary noise), without the eigenvectors and Schur vectors it computes and drops: the
    // same eigenvalues, bit for bit, in about half the time.
    Eigen::internal::companion<double, Eigen::Dynamic> companion(c);
    companion.balance();
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion.denseMatrix(), /*computeEigenvectors=*/false);
    const double coarse = std::pow(4.0, static_cast<double>(rest + 2)) * std::numeric_limits<double>::epsilon();
    for (std::complex<double> r : solver.eigenvalues()) {
      if (std::abs(r.imag()) <= std::abs(r.real()) * coarse) {
        const std::complex<double> real_root(r.real());
        if (std::abs(Eigen::poly_eval(c, real_root)) <= std::abs(Eigen::poly_eval(c, r))) r = real_root;
      }
      roots.push_back(r);
    }
  }
  return roots;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
  std::vector<double> c(std::max(a.ascending_.size(), b.ascending_.size()), 0.0);
  for (std::size_t i = 0; i < a.ascending_.size(); ++i) c[i] += a.ascending_[i];
  for (std::size_t i = 0; i < b.ascending_.size(); ++i) c[i] += b.ascending_[i];
  return Polynomial::FromAscending(DropZeroLeading(std::move(c)));
}

Polynomial operator-(const Polynomial& a, const Polynomial& b) { return a + (-1.0) * b; }

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  if (a.ascending_.empty() || b.ascending_.empty()) return {};
  std::vector<double> c(a.ascending_.size() + b.ascending_.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.ascending_.size(); ++i)
    for (std::size_t j = 0; j < b.ascending_.size(); ++j) c[i + j] += a.ascending_[i] * b.ascending_[j];
  return Polynomial::FromAscending(DropZeroLeading(std::move(c)));
}

Polynomial operator*(double k, const Polynomial& p) {
  std::vector<double> c = p.ascending_;
  for (double& v : c) v *= k;
  return Polynomial::FromAscending(DropZeroLeading(std::move(c)));
}

}  // namespace dctsync::design
