#include "design/sampled_state_space.hpp"

#include <stdexcept>

#include "design/state_space.hpp"

namespace dctsync::design {

SampledStateSpace ToSampledStateSpace(const DiscreteTransferFunction& g) {
  ValidateStructure(g);
  const StateSpace ss = Balanced(ToStateSpace(g.num, g.den));
  const Eigen::Index n = ss.A.rows();
  return {ss.A, ss.B, Eigen::VectorXd::Zero(n), ss.C, ss.D, 0.0, g.delay_samples, g.sample_time_s};
}

DiscreteTransferFunction ToDiscreteTransferFunction(const SampledStateSpace& s) {
  const Eigen::Index n = s.Phi.rows();
  StateSpace ss;
  if (s.Gamma1.isZero(0.0) && s.D1 == 0.0) {
    ss = {s.Phi, s.Gamma0, s.C, s.D0};
  } else {
    // Augmented state [x; v[k−1]].
    ss.A = Eigen::MatrixXd::Zero(n + 1, n + 1);
    ss.A.topLeftCorner(n, n) = s.Phi;
    ss.A.topRightCorner(n, 1) = s.Gamma1;
    ss.B = Eigen::VectorXd::Zero(n + 1);
    ss.B.head(n) = s.Gamma0;
    ss.B(n) = 1.0;
    ss.C = Eigen::RowVectorXd::Zero(n + 1);
    ss.C.head(n) = s.C;
    ss.C(n) = s.D1;
    ss.D = s.D0;
  }
  RationalFunction r = ToRational(ss);
  if (r.num.Degree() < 0) r.num = {0.0};
  return {r.num, r.den, s.sample_time_s, s.delay_samples};
}

namespace {

// Runs the loop; `feedback` selects u[k] = r[k] − y[k] instead of u[k] = r[k].
std::vector<double> Run(const SampledStateSpace& s, const std::vector<double>& r, bool feedback) {
  const std::size_t n = r.size();
  const auto d = static_cast<std::size_t>(s.delay_samples);
  std::vector<double> u(n, 0.0);
  std::vector<double> y(n, 0.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(s.Phi.rows());
  Eigen::VectorXd next(x.size());
  auto input = [&](std::size_t k, std::size_t back) {  // v[k − back] = u[k − back − d]
    return k >= back + d ? u[k - back - d] : 0.0;
  };
  for (std::size_t k = 0; k < n; ++k) {
    // Output part known before u[k]: with d > 0, v[k] is an old input.
    const double known = s.C.dot(x) + s.D1 * input(k, 1) + (d > 0 ? s.D0 * input(k, 0) : 0.0);
    const double direct = d == 0 ? s.D0 : 0.0;  // weight of u[k] in y[k]
    if (feedback) {
      y[k] = (known + direct * r[k]) / (1.0 + direct);  // solves y = known + direct·(r − y)
      u[k] = r[k] - y[k];
    } else {
      u[k] = r[k];
      y[k] = known + direct * u[k];
    }
    next.noalias() = s.Phi * x + s.Gamma0 * input(k, 0) + s.Gamma1 * input(k, 1);
    x.swap(next);
  }
  return y;
}

}  // namespace

std::vector<double> Simulate(const SampledStateSpace& s, const std::vector<double>& u) {
  return Run(s, u, false);
}

std::vector<double> SimulateUnityFeedback(const SampledStateSpace& loop, const std::vector<double>& r) {
  return Run(loop, r, true);
}

}  // namespace dctsync::design
