// The Kalman predictor as a linear system (KalmanPredictor::Linearized) and its loop with the
// transport PID: the linear system follows Estimate/Record exactly; with a perfect model the
// closed-loop poles are the delay-free PID loop's and the filter's (separation principle).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "design/pid.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"
#include "sim/control/kalman_predictor.hpp"

namespace dctsync::sim {
namespace {

KalmanPredictorModel LinearModel(double delay_s) {
  KalmanPredictorModel m;  // the default fork model and noise, no detent table
  m.fork.static_friction_N = 0.0;
  m.fork.coulomb_friction_N = 0.0;
  m.delay_s = delay_s;
  return m;
}

void ExpectLinearizedFollowsTheFilter(double delay_s) {
  KalmanPredictor kf(LinearModel(delay_s));
  const design::LinearPredictor p = kf.Linearized();
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(p.A.rows());
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double y = k == 0 ? 0.0 : 1e-3 * std::sin(0.07 * k) + 2e-5 * std::cos(1.3 * k);  // at rest at 0 first
    const double u = 40.0 * std::sin(0.2 * k) + 25.0 * std::cos(0.05 * k * k);
    const double predicted = kf.Estimate(y).position_m;
    const double linear = p.C.dot(xi) + p.D_output * y;  // D_input = 0: the prediction needs no u(k)
    kf.Record(u);
    xi = p.A * xi + p.B_output * y + p.B_input * u;
    worst = std::max(worst, std::abs(predicted - linear));
    largest = std::max(largest, std::abs(predicted));
  }
  EXPECT_EQ(p.D_input, 0.0);
  EXPECT_GT(largest, 1e-4);
  EXPECT_LT(worst, 1e-12 * std::max(1.0, largest / 1e-3)) << "delay " << delay_s;
}

TEST(KalmanLoop, LinearizedPredictorFollowsEstimateAndRecord) {
  ExpectLinearizedFollowsTheFilter(9.625e-3);  // 3.08 samples
  ExpectLinearizedFollowsTheFilter(6.25e-3);   // whole samples
  ExpectLinearizedFollowsTheFilter(2.0e-3);    // less than one
}

double Nearest(const std::vector<std::complex<double>>& set, std::complex<double> z) {
  double best = INFINITY;
  for (const auto& q : set) best = std::min(best, std::abs(q - z));
  return best;
}

// Plant = the filter's own model 1/((a_h s + 1)(m s² + c s)) with the filter's delay.
void ExpectSeparation(double delay_s) {
  const KalmanPredictorModel model = LinearModel(delay_s);
  const KalmanPredictor kf(model);
  const double ts = model.fork.sample_time_s;
  const design::TransferFunction g{
      {1.0},
      design::Polynomial{model.valve_time_constant_s, 1.0} * design::Polynomial{model.fork.mass_kg, model.fork.viscous_N_s_per_m, 0.0},
      delay_s};
  design::TransferFunction g0 = g;
  g0.input_delay_s = 0.0;
  const design::PidController pid{1.12e4, 52.0, 4.81e-3};  // 0.3·K̃ of section 5
  const design::PredictorLoopAnalysis loop =
      design::AnalyzePredictorLoop(design::Discretize(g, ts), kf.Linearized(), pid);
  std::vector<std::complex<double>> expected =
      design::ClosedLoopPoles(design::Series(design::DiscretePid(pid, ts), design::Discretize(g0, ts)));
  Eigen::Matrix4d error = kf.transition();  // x̂ error of the a-priori filter: (Φ − Φ K h)
  error -= kf.transition() * kf.gain() * Eigen::RowVector4d::UnitX();
  const Eigen::Vector4cd filter = error.eigenvalues();
  for (int i = 0; i < 4; ++i) expected.push_back(filter(i));
  // The rest are the delay lines' poles at 0. A root of multiplicity 8 at 0 splits by rounding to
  // a ring of radius ≈ ε^(1/8) ≈ 1e-2 and pushes its neighbours, so the poles are compared
  // through the polynomial they make, whose coefficients are well conditioned:
  // Π(z − computed) = z^extra · Π(z − expected).
  ASSERT_GE(loop.closed_loop_poles.size(), expected.size());
  expected.resize(loop.closed_loop_poles.size(), 0.0);
  const std::vector<double> computed = design::Polynomial::FromRoots(loop.closed_loop_poles).Ascending();
  const std::vector<double> predicted = design::Polynomial::FromRoots(expected).Ascending();
  ASSERT_EQ(computed.size(), predicted.size());
  double largest = 0.0;
  for (double c : predicted) largest = std::max(largest, std::abs(c));
  for (std::size_t i = 0; i < computed.size(); ++i)
    EXPECT_LT(std::abs(computed[i] - predicted[i]), 1e-9 * largest) << "z^" << i << " delay " << delay_s;
  // The nonzero ones, far from the cluster at 0, also one by one.
  for (const auto& z : expected) {
    if (std::abs(z) > 0.1) {
      EXPECT_LT(Nearest(loop.closed_loop_poles, z), 1e-6) << z;
    }
  }
  EXPECT_TRUE(loop.closed_loop_stable);
}

TEST(KalmanLoop, PerfectModelPolesAreTheDelayFreeLoopsAndTheFilters) {
  ExpectSeparation(9.625e-3);
  ExpectSeparation(6.25e-3);
}

}  // namespace
}  // namespace dctsync::sim
