#pragma once
// Closed-loop stability of unity negative feedback around an open loop L.

#include <complex>
#include <vector>

#include "design/discrete_transfer_function.hpp"
#include "design/transfer_function.hpp"

namespace dctsync::design {

/// Count of closed-loop roots of den(s) + num(s)·e^{−sτ} with Re s >= 0.
struct RightHalfPlaneCount {
  int roots = 0;                        ///< roots with Re s > 0 (excluding the two flags below)
  bool root_on_imaginary_axis = false;  ///< a root on (or numerically at) the jω axis
  bool neutral_unstable = false;        ///< biproper delayed loop with |L(j∞)| >= 1: a root chain
                                        ///< at Re s >= 0 (infinitely many roots)
  bool undetermined = false;  ///< the sweep would need over kMaxNyquistPoints frequencies (a
                              ///< neutral loop with |L(j∞)| within rounding of 1): not counted
};

/// Frequency budget of CountClosedLoopRhpRoots (about 20 ms of sweep).
inline constexpr double kMaxNyquistPoints = 2e5;

/// Returns the closed-loop poles: roots of den·z^d + num.
std::vector<std::complex<double>> ClosedLoopPoles(const DiscreteTransferFunction& loop);
/// Returns the closed-loop poles (roots of den + num); throws std::invalid_argument if the loop
/// has an input delay (infinitely many poles).
std::vector<std::complex<double>> ClosedLoopPoles(const TransferFunction& loop);
/// Returns true when every root of p lies strictly inside the unit circle, by the Schur–Cohn
/// recursion (no root computed); for a p with non-finite coefficients, from its roots.
/// Throws std::invalid_argument for the zero polynomial, as Roots() does.
bool IsSchurStable(const Polynomial& p);
/// Returns true when every closed-loop pole lies strictly inside the unit circle (IsSchurStable
/// of den·z^d + num).
bool IsClosedLoopStable(const DiscreteTransferFunction& loop);
/// Returns true when the closed loop is exponentially stable: Hurwitz roots without delay,
/// CountClosedLoopRhpRoots with one (false when that count is undetermined: not certified).
bool IsClosedLoopStable(const TransferFunction& loop);
/// Counts the closed-loop roots in the closed right half-plane exactly, by the argument
/// principle on den(s) + num(s)·e^{−sτ} along the jω axis (adaptive phase tracking, so
/// open-loop poles on the axis need no indentation) closed by a large arc on which |L| < 1;
/// throws std::invalid_argument for an improper loop.
RightHalfPlaneCount CountClosedLoopRhpRoots(const TransferFunction& loop);

}  // namespace dctsync::design
