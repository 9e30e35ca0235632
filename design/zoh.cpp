#include "design/zoh.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

#include "design/state_space.hpp"

namespace dctsync::design {

HoldIntegral IntegrateHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double t) {
  // exp([[A, B], [0, 0]]·t) = [[e^{At}, ∫_0^t e^{As}ds B], [0, I]], computed balanced.
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * t;
  M.topRightCorner(n, m) = B * t;
  const Eigen::VectorXd d = BalancingScales(M);
  const Eigen::MatrixXd scaled = d.cwiseInverse().asDiagonal() * M * d.asDiagonal();
  const Eigen::MatrixXd E = d.asDiagonal() * Eigen::MatrixXd(scaled.exp()) * d.cwiseInverse().asDiagonal();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

SampledStateSpace Sample(const TransferFunction& g, double sample_time_s) {
  ValidateStructure(g);
  if (!std::isfinite(sample_time_s) || sample_time_s <= 0.0) {
    std::ostringstream m;
    m << "sample_time_s = " << sample_time_s << " s; must be finite and > 0";
    throw std::invalid_argument(m.str());
  }
  const StateSpace ss = Balanced(ToStateSpace(g.num, g.den));
  const double T = sample_time_s;
  // Split τ = d·T + θ; a remainder within rounding of 0 or T is snapped to the integer.
  const double ratio = g.input_delay_s / T;
  double whole = std::floor(ratio);
  double theta = g.input_delay_s - whole * T;
  constexpr double kSnap = 1e-9;
  if (theta < kSnap * T) theta = 0.0;
  if (theta > (1.0 - kSnap) * T) { whole += 1.0; theta = 0.0; }

  SampledStateSpace s;
  s.C = ss.C;
  s.delay_samples = static_cast<int>(whole);
  s.sample_time_s = T;
  if (theta == 0.0) {
    const HoldIntegral full = IntegrateHold(ss.A, ss.B, T);
    s.Phi = full.transition;
    s.Gamma0 = full.input;
    s.Gamma1 = Eigen::VectorXd::Zero(ss.A.rows());
    s.D0 = ss.D;
  } else {
    const HoldIntegral late = IntegrateHold(ss.A, ss.B, T - theta);  // new input held over [θ, T)
    const HoldIntegral early = IntegrateHold(ss.A, ss.B, theta);     // previous input over [0, θ)
    s.Phi = late.transition * early.transition;
    s.Gamma0 = late.input;
    s.Gamma1 = late.transition * early.input;
    s.D1 = ss.D;  // at a sampling instant the delayed held input is still the previous one
  }
  return s;
}

DiscreteTransferFunction Discretize(const TransferFunction& g, double sample_time_s) {
  return ToDiscreteTransferFunction(Sample(g, sample_time_s));
}

}  // namespace dctsync::design
