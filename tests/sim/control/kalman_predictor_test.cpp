// Kalman predictor: steady-state gain against an independent DARE solution, and exact
// prediction of a linear plant's future position with a perfect model and no noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "sim/control/kalman_predictor.hpp"

namespace dctsync::sim {
namespace {

// A small, well-scaled case: m = 1 kg, c = 1 N s/m, a_h = 0.5 s, T_s = 0.1 s, delay 0.25 s.
KalmanPredictorModel SmallCase() {
  KalmanPredictorModel m;
  m.fork.mass_kg = 1.0;
  m.fork.viscous_N_s_per_m = 1.0;
  m.fork.static_friction_N = 0.0;
  m.fork.coulomb_friction_N = 0.0;
  m.fork.sample_time_s = 0.1;
  m.valve_time_constant_s = 0.5;
  m.delay_s = 0.25;
  m.noise.position_noise_m = 0.1;
  m.noise.force_noise_N = 1.0;
  m.noise.bias_rate_N_per_sqrt_s = 0.5;
  return m;
}

// The filter DARE P = ΦPΦᵀ − ΦPhᵀ(hPhᵀ + R)⁻¹hPΦᵀ + Q is the control DARE of A = Φᵀ, B = hᵀ. Its
// stabilizing solution spans the stable invariant subspace [U1; U2] of the symplectic matrix
//   Z = [A + G A⁻ᵀ Q, −G A⁻ᵀ; −A⁻ᵀ Q, A⁻ᵀ],  G = B R⁻¹ Bᵀ,   and X = U2 U1⁻¹.
Eigen::Matrix4d SolveDareBySymplecticEigenvectors(const Eigen::Matrix4d& phi, const Eigen::Matrix4d& q, double r) {
  const Eigen::Matrix4d a = phi.transpose();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  b(0) = 1.0;
  const Eigen::Matrix4d g = b * b.transpose() / r;
  const Eigen::Matrix4d a_inv_t = a.inverse().transpose();
  Eigen::Matrix<double, 8, 8> z;
  z << a + g * a_inv_t * q, -g * a_inv_t, -a_inv_t * q, a_inv_t;
  Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> eig(z);
  Eigen::Matrix<std::complex<double>, 8, 4> stable;
  int n = 0;
  for (int i = 0; i < 8; ++i)
    if (std::abs(eig.eigenvalues()(i)) < 1.0) stable.col(n++) = eig.eigenvectors().col(i);
  EXPECT_EQ(n, 4);
  const Eigen::Matrix4cd x = stable.bottomRows(4) * stable.topRows(4).inverse();
  EXPECT_LT(x.imag().cwiseAbs().maxCoeff(), 1e-10 * x.real().cwiseAbs().maxCoeff());
  return x.real();
}

TEST(KalmanPredictor, SteadyStateGainIsTheDareSolution) {
  const KalmanPredictor kf(SmallCase());
  const Eigen::Matrix4d p = SolveDareBySymplecticEigenvectors(kf.transition(), kf.process_noise(), kf.measurement_noise());
  const Eigen::Matrix4d& phi = kf.transition();
  const Eigen::Vector4d ph = p.col(0);
  const Eigen::Matrix4d residual =
      phi * p * phi.transpose() - phi * ph * ph.transpose() * phi.transpose() / (p(0, 0) + kf.measurement_noise()) +
      kf.process_noise() - p;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * p.cwiseAbs().maxCoeff());  // X solves the DARE
  EXPECT_LT((kf.covariance() - p).cwiseAbs().maxCoeff(), 1e-9 * p.cwiseAbs().maxCoeff());
  const Eigen::Vector4d gain = p.col(0) / (p(0, 0) + kf.measurement_noise());
  EXPECT_LT((kf.gain() - gain).cwiseAbs().maxCoeff(), 1e-9 * gain.cwiseAbs().maxCoeff());
  // The filter's error dynamics (I − K h)Φ are stable, as the stabilizing solution's must be.
  Eigen::Matrix4d ikh = Eigen::Matrix4d::Identity();
  ikh.col(0) -= kf.gain();
  EXPECT_LT((ikh * phi).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

// With no friction, no detent, the noise covariances ignored (nothing to correct), the test plant
//   l' = v, m v' = F_a − c v, a_h F_a' = F_req(t − D) − F_a
// integrated by RK4 with steps of T_s/400 (breaks at every input switch) is the truth.
struct LinearPlant {
  double mass_kg, viscous_N_s_per_m, lag_s;
  Eigen::Vector3d Rate(const Eigen::Vector3d& x, double f) const {
    return {x(1), (x(2) - viscous_N_s_per_m * x(1)) / mass_kg, (f - x(2)) / lag_s};
  }
  void Advance(Eigen::Vector3d& x, double f, double duration_s) const {
    const int steps = std::max(1, static_cast<int>(std::ceil(duration_s / 1.5625e-5)));
    const double h = duration_s / steps;
    for (int i = 0; i < steps; ++i) {
      const Eigen::Vector3d k1 = Rate(x, f), k2 = Rate(x + 0.5 * h * k1, f), k3 = Rate(x + 0.5 * h * k2, f),
                            k4 = Rate(x + h * k3, f);
      x += h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
    }
  }
};

// State at `t_end_s` from rest, request f[j] acting from j·T_s + D on.
Eigen::Vector3d StateAt(const LinearPlant& plant, const std::vector<double>& f, double ts, double delay_s, double t_end_s) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  double t = 0.0, input = 0.0;
  for (std::size_t j = 0; j < f.size(); ++j) {
    const double s = static_cast<double>(j) * ts + delay_s;
    if (s >= t_end_s) break;
    plant.Advance(x, input, s - t);
    t = s;
    input = f[j];
  }
  plant.Advance(x, input, t_end_s - t);
  return x;
}

void ExpectExactPrediction(double delay_s) {
  KalmanPredictorModel model;
  model.fork.static_friction_N = 0.0;
  model.fork.coulomb_friction_N = 0.0;
  model.delay_s = delay_s;
  const double ts = model.fork.sample_time_s;
  const LinearPlant plant{model.fork.mass_kg, model.fork.viscous_N_s_per_m, model.valve_time_constant_s};
  std::vector<double> requests;
  for (int k = 0; k < 100; ++k) requests.push_back(40.0 * std::sin(0.2 * k) + 25.0 * std::cos(0.05 * k * k));
  KalmanPredictor kf(model);
  double worst = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const double t = static_cast<double>(k) * ts;
    const ForkMotion predicted = kf.Estimate(StateAt(plant, requests, ts, delay_s, t)(0));
    kf.Record(requests[k]);
    const double future = StateAt(plant, requests, ts, delay_s, t + delay_s)(0);
    worst = std::max(worst, std::abs(predicted.position_m - future));
    largest = std::max(largest, std::abs(future));
  }
  EXPECT_GT(largest, 1.0e-3);  // the fork did move (millimetres)
  EXPECT_LT(worst, 1.0e-9) << "delay " << delay_s << " s";
}

TEST(KalmanPredictor, PerfectModelWithoutNoisePredictsTheFuturePosition) {
  ExpectExactPrediction(9.625e-3);  // T_ad + T_cd of the thesis: 3.08 samples
  ExpectExactPrediction(6.25e-3);   // a whole number of samples
  ExpectExactPrediction(2.0e-3);    // less than one sample
}

// A measurement offset is taken up by the filter: the innovation decays, the estimate converges.
TEST(KalmanPredictor, ConvergesToAConstantMeasurement) {
  KalmanPredictorModel model;
  model.fork.static_friction_N = 0.0;
  model.fork.coulomb_friction_N = 0.0;
  KalmanPredictor kf(model);
  kf.Estimate(0.0);
  kf.Record(0.0);
  ForkMotion p;
  for (int k = 0; k < 2000; ++k) {
    p = kf.Estimate(1.0e-3);
    kf.Record(0.0);
  }
  EXPECT_NEAR(p.position_m, 1.0e-3, 1e-9);
  EXPECT_NEAR(p.velocity_m_per_s, 0.0, 1e-9);
}

}  // namespace
}  // namespace dctsync::sim
