#pragma once
// Kalman predictor of the fork position T_ad + T_cd ahead: a steady-state discrete
// Kalman filter on the controller's fork–sleeve model, the delayed net force requests as known
// inputs and the detent/friction estimates as known disturbances.

#include <Eigen/Dense>

#include "design/predictor_loop.hpp"
#include "sim/control/fork_model.hpp"
#include "sim/control/ring_buffer.hpp"
#include "sim/params/controller_params.hpp"

namespace dctsync::sim {

/// What the Kalman predictor believes: the fork model, the valve lag, the delay and the noise.
struct KalmanPredictorModel {
  ForkModel fork;                      // mass, viscous friction, detent table, static/Coulomb friction
  double valve_time_constant_s = 1.5e-3;  // a_h: the net force follows the request with this lag
  double delay_s = 9.625e-3;              // T_ad + T_cd: request computed -> force request at the valve
  KalmanParams noise;
};

/// Steady-state Kalman filter on x = [l_f, v_f, F_a, F_bias] (position m, velocity m/s, actuator
/// force N, unknown force bias N) sampled exactly (ZOH, fractional delay) at the fork model's T_s:
///   l' = v,  m v' = F_a + F_bias + F_known − c v,  a_h F_a' = F_req(t − delay) − F_a,  F_bias' = w,
/// measured y1 = l_f + noise. Each sample: Estimate(y1) corrects with the measurement and predicts
/// the motion `delay_s` ahead from the requests already made; Record(F_req) advances the filter.
class KalmanPredictor {
 public:
  using Vector = Eigen::Vector4d;
  using Matrix = Eigen::Matrix4d;

  /// Samples the model and iterates the Riccati recursion to its fixed point (allocates; Estimate
  /// and Record do not). Throws std::invalid_argument for non-positive mass, lag or sample time.
  explicit KalmanPredictor(const KalmanPredictorModel& model);

  /// Corrects the state with measurement `y1_m` and returns the fork motion `delay_s` ahead.
  ForkMotion Estimate(double y1_m);
  /// Advances the state one sample with the net force request `force_request_N` = A_1 p_1 − A_2 p_2
  /// computed this sample (it reaches the valve `delay_s` later).
  void Record(double force_request_N);
  /// Sets the force bias estimate to 0 (the blocking force is gone when the synchronization ends).
  void ClearBias() { x_(3) = 0.0; }
  /// Forgets the state and the stored requests; the next Estimate starts at rest at its y1.
  void Reset();

  const Vector& state() const { return x_; }
  /// Steady-state filter gain K: x̂_k|k = x̂_k|k−1 + K (y1 − l̂_k|k−1).
  const Vector& gain() const { return gain_; }
  /// Steady-state a-priori covariance P (the stabilizing solution of the filter DARE).
  const Matrix& covariance() const { return covariance_; }
  /// Transition matrix over one sample, process-noise covariance Q and measurement variance R.
  const Matrix& transition() const { return phi_; }
  const Matrix& process_noise() const { return q_; }
  double measurement_noise() const { return r_; }
  /// Riccati iterations the steady state took.
  int riccati_iterations() const { return riccati_iterations_; }
  /// Returns the predictor without its known forces (detent, friction) as a linear system from
  /// y1 and the force request to the predicted position, state [x̂_k|k−1, F_req of k−1 … k−d−1]
  /// (design/predictor_loop.hpp); Estimate and Record follow it exactly when the fork model has
  /// no detent table and no friction.
  design::LinearPredictor Linearized() const;

 private:
  // Known force at state x (detent at l plus friction of eq. 2.3 at v), N.
  double KnownForce(const Vector& x) const;
  // One sample on: the request held over [0, θ) is `previous_N`, over [θ, T_s) it is `current_N`.
  Vector StepSample(const Vector& x, double current_N, double previous_N) const;

  KalmanPredictorModel model_;
  int delay_samples_ = 0;       // whole samples of the delay
  bool fractional_ = false;     // the delay has a fraction θ of a sample
  Matrix phi_;                  // e^{A T_s}
  Vector gamma_current_;        // request held over [θ, T_s)
  Vector gamma_previous_;       // request held over [0, θ)
  Vector gamma_known_;          // known force held over the sample
  Matrix phi_fraction_;         // e^{A θ}
  Vector gamma_fraction_;       // request held over [0, θ)
  Vector gamma_known_fraction_;
  Matrix q_;
  double r_ = 0.0;
  Matrix covariance_;
  Vector gain_;
  int riccati_iterations_ = 0;
  RingBuffer<double> requests_;  // the last delay_samples + 2 requests
  Vector x_ = Vector::Zero();    // x̂_k|k−1 before Estimate, x̂_k|k after it
  bool started_ = false;
};

/// Returns the model the observer's Kalman predictor believes: the fork model `fork`, the nominal
/// valve lag, the delay T_ad + T_cd with T_ad = `actuator_delay_s` and the noise of `params`.
KalmanPredictorModel MakeKalmanPredictorModel(const ForkModel& fork, const PlantParams& nominal,
                                              const ControllerParams& params, double actuator_delay_s);

}  // namespace dctsync::sim
