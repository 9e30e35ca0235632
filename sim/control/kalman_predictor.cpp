#include "sim/control/kalman_predictor.hpp"

#include <cmath>
#include <stdexcept>

#include "design/zoh.hpp"

namespace dctsync::sim {

namespace {

constexpr int kMaxRiccatiIterations = 200000;
// Converged when every entry moves by less than this fraction of sqrt(P_ii P_jj) (the entries
// span m² to N², so an absolute test would not do).
constexpr double kRiccatiTolerance = 1e-14;

// Columns: the delayed force request, the known force (both act like F_a on the velocity), the
// white process force (on the velocity only).
struct Continuous {
  Eigen::Matrix4d A;
  Eigen::Matrix<double, 4, 2> B;
};

Continuous ContinuousModel(const KalmanPredictorModel& m) {
  Continuous c;
  const double mass = m.fork.mass_kg, lag = m.valve_time_constant_s;
  c.A.setZero();
  c.A(0, 1) = 1.0;
  c.A(1, 1) = -m.fork.viscous_N_s_per_m / mass;
  c.A(1, 2) = 1.0 / mass;
  c.A(1, 3) = 1.0 / mass;
  c.A(2, 2) = -1.0 / lag;
  c.B.setZero();
  c.B(2, 0) = 1.0 / lag;  // the request drives the valve lag
  c.B(1, 1) = 1.0 / mass;  // the known force acts on the fork at once
  return c;
}

bool Converged(const Eigen::Matrix4d& next, const Eigen::Matrix4d& p) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (std::abs(next(i, j) - p(i, j)) > kRiccatiTolerance * std::sqrt(std::abs(next(i, i) * next(j, j)))) return false;
  return true;
}

}  // namespace

KalmanPredictor::KalmanPredictor(const KalmanPredictorModel& model)
    : model_(model), requests_(2) {
  const double ts = model.fork.sample_time_s;
  if (!(model.fork.mass_kg > 0.0) || !(model.valve_time_constant_s > 0.0) || !(ts > 0.0) || !(model.delay_s >= 0.0))
    throw std::invalid_argument("KalmanPredictor: mass, valve lag and sample time must be > 0, delay >= 0");
  const Continuous c = ContinuousModel(model);
  // Split delay = d·T_s + θ as design::Sample does (a remainder within rounding of a sample snaps).
  double whole = std::floor(model.delay_s / ts);
  double theta = model.delay_s - whole * ts;
  if (theta < 1e-9 * ts) theta = 0.0;
  if (theta > (1.0 - 1e-9) * ts) { whole += 1.0; theta = 0.0; }
  delay_samples_ = static_cast<int>(whole);
  fractional_ = theta > 0.0;
  requests_ = RingBuffer<double>(static_cast<std::size_t>(delay_samples_) + 2);

  const design::HoldIntegral full = design::IntegrateHold(c.A, c.B, ts);
  phi_ = full.transition;
  gamma_known_ = full.input.col(1);
  if (fractional_) {
    const design::HoldIntegral late = design::IntegrateHold(c.A, c.B, ts - theta);
    const design::HoldIntegral early = design::IntegrateHold(c.A, c.B, theta);
    gamma_current_ = late.input.col(0);
    gamma_previous_ = late.transition * early.input.col(0);
    phi_fraction_ = early.transition;
    gamma_fraction_ = early.input.col(0);
    gamma_known_fraction_ = early.input.col(1);
  } else {
    gamma_current_ = full.input.col(0);
    gamma_previous_.setZero();
    phi_fraction_.setIdentity();
    gamma_fraction_.setZero();
    gamma_known_fraction_.setZero();
  }

  // Q: a white force of std force_noise_N held over each sample (it enters like the known force)
  // and the bias random walk, variance bias_rate²·T_s per sample. R: position_noise_m².
  const double sf = model.noise.force_noise_N, sb = model.noise.bias_rate_N_per_sqrt_s;
  q_ = sf * sf * gamma_known_ * gamma_known_.transpose();
  q_(3, 3) += sb * sb * ts;
  r_ = model.noise.position_noise_m * model.noise.position_noise_m;

  // The a-priori Riccati recursion P ← Φ (P − P h hᵀ P/(hᵀ P h + R)) Φᵀ + Q, h = e_1, to its fixed point.
  Matrix p = q_;
  p(0, 0) += r_;
  for (riccati_iterations_ = 1; riccati_iterations_ <= kMaxRiccatiIterations; ++riccati_iterations_) {
    const Vector ph = p.col(0);
    const Matrix next = phi_ * (p - ph * ph.transpose() / (p(0, 0) + r_)) * phi_.transpose() + q_;
    const bool done = Converged(next, p);
    p = next;
    if (done) break;
  }
  if (riccati_iterations_ > kMaxRiccatiIterations)
    throw std::logic_error("KalmanPredictor: the Riccati recursion did not converge (Q and R are positive, so it must)");
  covariance_ = p;
  gain_ = p.col(0) / (p(0, 0) + r_);
}

double KalmanPredictor::KnownForce(const Vector& x) const {
  const double detent = model_.fork.Detent(x(0));
  const double other = x(2) + x(3) + detent - model_.fork.viscous_N_s_per_m * x(1);
  return detent + model_.fork.Friction(x(1), other);
}

KalmanPredictor::Vector KalmanPredictor::StepSample(const Vector& x, double current_N, double previous_N) const {
  return phi_ * x + gamma_current_ * current_N + gamma_previous_ * previous_N + gamma_known_ * KnownForce(x);
}

ForkMotion KalmanPredictor::Estimate(double y1_m) {
  if (!started_) {
    x_(0) = y1_m;  // at rest where first seen
    started_ = true;
  }
  x_ += gain_ * (y1_m - x_(0));
  // Newest(0) is the request of the previous sample; none made now reaches the valve before
  // t + delay, so the prediction needs only stored requests.
  Vector p = x_;
  const std::size_t d = static_cast<std::size_t>(delay_samples_);
  for (std::size_t j = 0; j < d; ++j) p = StepSample(p, requests_.Newest(d - 1 - j), requests_.Newest(d - j));
  if (fractional_) p = phi_fraction_ * p + gamma_fraction_ * requests_.Newest(0) + gamma_known_fraction_ * KnownForce(p);
  return {p(0), p(1)};
}

void KalmanPredictor::Record(double force_request_N) {
  requests_.Push(force_request_N);
  const std::size_t d = static_cast<std::size_t>(delay_samples_);
  x_ = StepSample(x_, requests_.Newest(d), requests_.Newest(d + 1));
}

design::LinearPredictor KalmanPredictor::Linearized() const {
  // State ξ = [x̂_k|k−1 (4); s_0 … s_d] with s_i = F_req of sample k − 1 − i (Newest(i) before Record).
  const int d = delay_samples_, n = 4, m = d + 1, size = n + m;
  const Matrix correct = Matrix::Identity() - gain_ * Eigen::RowVector4d::UnitX();  // x̂_k|k = correct·x̂ + K·y1
  // The prediction as a linear function of [ξ; y1], row by row of the fork state.
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, size + 1);
  t.leftCols(n) = correct;
  t.col(size) = gain_;
  for (int j = 0; j < d; ++j) {
    t = phi_ * t;
    t.col(n + d - 1 - j) += gamma_current_;
    t.col(n + d - j) += gamma_previous_;
  }
  t = phi_fraction_ * t;
  t.col(n) += gamma_fraction_;

  design::LinearPredictor p;
  p.sample_time_s = model_.fork.sample_time_s;
  p.A = Eigen::MatrixXd::Zero(size, size);
  p.B_output = Eigen::VectorXd::Zero(size);
  p.B_input = Eigen::VectorXd::Zero(size);
  // x̂_k+1|k = Φ x̂_k|k + Γ_current F_req(k − d) + Γ_previous F_req(k − d − 1).
  p.A.topLeftCorner(n, n) = phi_ * correct;
  p.B_output.head(n) = phi_ * gain_;
  if (d == 0) p.B_input.head(n) = gamma_current_;
  else p.A.block(0, n + d - 1, n, 1) += gamma_current_;
  p.A.block(0, n + d, n, 1) += gamma_previous_;
  // The stored requests shift by one; the newest is this sample's.
  p.B_input(n) = 1.0;
  for (int i = 1; i < m; ++i) p.A(n + i, n + i - 1) = 1.0;
  p.C = t.row(0).head(size);
  p.D_output = t(0, size);
  return p;
}

void KalmanPredictor::Reset() {
  requests_.Fill(0.0);
  x_.setZero();
  started_ = false;
}

KalmanPredictorModel MakeKalmanPredictorModel(const ForkModel& fork, const PlantParams& nominal,
                                              const ControllerParams& params, double actuator_delay_s) {
  // T_ad + T_cd: from the request computed now to the force it makes.
  return {fork, nominal.hydraulics.valve_time_constant_s,
          actuator_delay_s + params.control_delay_samples * params.sample_time_s, params.transport.kalman};
}

}  // namespace dctsync::sim
