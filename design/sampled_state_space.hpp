#pragma once
// Sampled (discrete-time) state-space model with an integer input delay and a one-sample
// fractional-delay split, as produced by ZOH discretisation; conversion and simulation.

#include <vector>

#include <Eigen/Dense>

#include "design/discrete_transfer_function.hpp"

namespace dctsync::design {

/// With v[k] = u[k − delay_samples]:
///   x[k+1] = Phi·x[k] + Gamma0·v[k] + Gamma1·v[k−1],   y[k] = C·x[k] + D0·v[k] + D1·v[k−1].
/// Gamma1 and D1 carry the fractional part of a delay (zero without one).
struct SampledStateSpace {
  Eigen::MatrixXd Phi;
  Eigen::VectorXd Gamma0;
  Eigen::VectorXd Gamma1;
  Eigen::RowVectorXd C;
  double D0 = 0.0;
  double D1 = 0.0;
  int delay_samples = 0;
  double sample_time_s = 0.0;
};

/// Returns the controllable canonical sampled realization of g (Gamma1 = 0, D1 = 0); throws
/// std::invalid_argument if g is invalid or improper.
SampledStateSpace ToSampledStateSpace(const DiscreteTransferFunction& g);
/// Returns the transfer function of s in z (the fractional part adds a state, i.e. a factor z
/// in the denominator); delay_samples is carried over.
DiscreteTransferFunction ToDiscreteTransferFunction(const SampledStateSpace& s);
/// Returns the response y[0..n) to the input sequence u (zero initial state, u[k<0] = 0).
std::vector<double> Simulate(const SampledStateSpace& s, const std::vector<double>& u);
/// Returns y[0..n) of the unity negative-feedback loop e = r − y, y = L(e), for reference r
/// (zero initial state); an algebraic loop (D0 with no delay) is solved exactly.
std::vector<double> SimulateUnityFeedback(const SampledStateSpace& loop, const std::vector<double>& r);

}  // namespace dctsync::design
