#pragma once
// Real polynomials: arithmetic, evaluation, derivative, roots.

#include <complex>
#include <initializer_list>
#include <vector>

namespace dctsync::design {

/// A polynomial with real coefficients. Constructed from and reported in descending powers
/// (as JSON files write them); coefficients are kept exactly as given (no implicit trimming),
/// so that validation can see a zero leading coefficient.
class Polynomial {
 public:
  /// Creates the zero polynomial (no coefficients).
  Polynomial() = default;
  /// Creates a polynomial from coefficients in descending powers, e.g. {1, 6, 11, 6}.
  Polynomial(std::vector<double> descending);  // NOLINT: implicit by design
  /// Creates a polynomial from coefficients in descending powers, e.g. {1, 6, 11, 6}.
  Polynomial(std::initializer_list<double> descending);
  /// Creates a polynomial from coefficients in ascending powers (constant term first).
  static Polynomial FromAscending(std::vector<double> ascending);
  /// Creates the monic polynomial with the given roots; complex roots must come in conjugate
  /// pairs (the imaginary residue of the product is dropped).
  static Polynomial FromRoots(const std::vector<std::complex<double>>& roots);
  /// Creates the monomial coefficient·x^power.
  static Polynomial Monomial(double coefficient, int power);

  /// Returns the coefficients in descending powers (highest power first).
  std::vector<double> Descending() const;
  /// Returns the coefficients in ascending powers (constant term first).
  const std::vector<double>& Ascending() const { return ascending_; }
  /// Returns the coefficient of x^power (0 beyond the stored range).
  double Coefficient(int power) const;
  /// Returns the nominal degree (number of stored coefficients − 1; −1 for no coefficients).
  int Degree() const { return static_cast<int>(ascending_.size()) - 1; }
  /// Returns the stored highest-power coefficient (0 for no coefficients).
  double Leading() const { return ascending_.empty() ? 0.0 : ascending_.back(); }
  /// Returns true when every coefficient is exactly zero (or there are none).
  bool IsZero() const;
  /// Returns true when every coefficient is finite.
  bool IsFinite() const;

  /// Returns a copy without leading coefficients whose magnitude is <= relative_tolerance times
  /// the largest coefficient magnitude (exact zeros only, by default).
  Polynomial Trimmed(double relative_tolerance = 0.0) const;
  /// Returns the number of trailing zero coefficients, i.e. the multiplicity of the root x = 0.
  int RootMultiplicityAtZero() const;
  /// Returns x^degree·p(1/x): the coefficients reversed after padding to the given degree;
  /// throws std::invalid_argument if degree < Degree().
  Polynomial Reciprocal(int degree) const;

  /// Evaluates the polynomial at a complex point (Horner).
  std::complex<double> operator()(std::complex<double> x) const;
  /// Evaluates the polynomial at a real point (Horner).
  double operator()(double x) const;
  /// Returns the derivative polynomial.
  Polynomial Derivative() const;
  /// Returns the roots: exact zeros for trailing zero coefficients, the rest as eigenvalues of
  /// the balanced companion matrix; leading zeros are ignored. Throws std::invalid_argument for
  /// the zero polynomial.
  std::vector<std::complex<double>> Roots() const;

  /// Returns the sum (exactly cancelled highest-power coefficients are dropped).
  friend Polynomial operator+(const Polynomial& a, const Polynomial& b);
  /// Returns the difference (exactly cancelled highest-power coefficients are dropped).
  friend Polynomial operator-(const Polynomial& a, const Polynomial& b);
  /// Returns the product (the zero polynomial if either factor has no coefficients).
  friend Polynomial operator*(const Polynomial& a, const Polynomial& b);
  /// Returns the polynomial scaled by k (the zero polynomial for k = 0).
  friend Polynomial operator*(double k, const Polynomial& p);
  /// Compares the stored coefficients exactly.
  friend bool operator==(const Polynomial& a, const Polynomial& b) = default;

 private:
  std::vector<double> ascending_;
};

}  // namespace dctsync::design
