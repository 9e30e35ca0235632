#pragma once
// SISO state-space models x' = Ax + Bu, y = Cx + Du (or the discrete analogue) and conversions.

#include <Eigen/Dense>

#include "design/polynomial.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// SISO state-space realization; the same type serves continuous (s) and discrete (z) models.
struct StateSpace {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double D = 0.0;
};

/// A rational function as numerator and denominator polynomials (descending on output).
struct RationalFunction {
  Polynomial num;
  Polynomial den;
};

/// Returns the controllable canonical realization of num/den; throws std::invalid_argument if
/// den's leading coefficient is 0 or degree(num) > degree(den).
StateSpace ToStateSpace(const Polynomial& num, const Polynomial& den);
/// Returns the controllable canonical realization of g's rational part (the delay
/// g.input_delay_s is not part of a state-space model); throws like ValidateStructure and for
/// improper g.
StateSpace ToStateSpace(const TransferFunction& g);
/// Returns num/den of C(xI − A)^{-1}B + D: den is the characteristic polynomial of A, num comes
/// from the rank-one identity det(xI − A + αBC) = det(xI − A)·(1 + αC(xI − A)^{-1}B).
RationalFunction ToRational(const StateSpace& ss);
/// Returns the transfer function of ss with the given input delay in seconds.
TransferFunction ToTransferFunction(const StateSpace& ss, double input_delay_s = 0.0);
/// Returns the monic characteristic polynomial det(xI − M) from the eigenvalues of the balanced M.
Polynomial CharacteristicPolynomial(const Eigen::MatrixXd& M);
/// Returns the diagonal d (powers of 2) such that diag(d)^{-1}·M·diag(d) has balanced row and
/// column norms (Parlett–Reinsch / Osborne iteration).
Eigen::VectorXd BalancingScales(const Eigen::MatrixXd& M);
/// Returns the similar realization with A balanced (B and C transformed accordingly).
StateSpace Balanced(const StateSpace& ss);

}  // namespace dctsync::design
