#pragma once
// Smith predictor around the transport PID: the feedback y1 + ŷ(t) − ŷ(t − T_ad − T_cd),
// ŷ the controller's transport model G_t driven by the PID's own force.

#include <Eigen/Dense>

#include "design/transfer_function.hpp"
#include "sim/control/ring_buffer.hpp"

namespace dctsync::sim {

/// The model output's difference e = ŷ0 − ŷD, ŷ0 = G_t·u without delay, ŷD = G_t·u delayed by
/// `delay_s`, both sampled exactly by ZOH at `sample_time_s`, kept as one state so that the
/// integrator of G_t (common to both) never drifts. With a perfect model the PID then sees
/// G_t·u without delay and the loop's characteristic equation 1 + C·G_t0 = 0 is delay-free.
class SmithPredictor {
 public:
  /// Largest model order handled without heap storage (G_t of eq. 3.5 has 5).
  static constexpr int kMaxOrder = 8;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxOrder, 1>;
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxOrder, kMaxOrder>;

  /// Samples `model` (its own input delay ignored) undelayed and delayed by `delay_s` (>= 0);
  /// throws std::invalid_argument for an invalid or improper model, order > kMaxOrder, or a
  /// non-positive sample time.
  SmithPredictor(const design::TransferFunction& model, double delay_s, double sample_time_s);

  /// Returns ŷ0 − ŷD at this sample in m: what the forces of the last `delay_s` will still add.
  double Correction() const;
  /// Advances one sample with the force `force_N` computed this sample.
  void Record(double force_N);
  /// Forgets the stored forces and the model state.
  void Reset();

 private:
  Matrix phi_;
  Vector gamma_;           // undelayed model
  Vector gamma_current_;   // delayed model: force of k − d
  Vector gamma_previous_;  // delayed model: force of k − d − 1 (fractional delay)
  Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxOrder> c_;
  int delay_samples_ = 0;
  RingBuffer<double> forces_;
  Vector e_;
};

}  // namespace dctsync::sim
