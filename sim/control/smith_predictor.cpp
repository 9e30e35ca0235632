#include "sim/control/smith_predictor.hpp"

#include <stdexcept>

#include "design/zoh.hpp"

namespace dctsync::sim {

SmithPredictor::SmithPredictor(const design::TransferFunction& model, double delay_s, double sample_time_s)
    : forces_(2) {
  design::TransferFunction undelayed = model;
  undelayed.input_delay_s = 0.0;
  design::TransferFunction delayed = model;
  delayed.input_delay_s = delay_s;
  const design::SampledStateSpace s0 = design::Sample(undelayed, sample_time_s);
  const design::SampledStateSpace sd = design::Sample(delayed, sample_time_s);
  if (s0.Phi.rows() > kMaxOrder) throw std::invalid_argument("SmithPredictor: model order above 8");
  if (s0.D0 != 0.0) throw std::invalid_argument("SmithPredictor: the model must be strictly proper");
  phi_ = s0.Phi;  // the same balanced realization for both: Sample realizes num/den alone
  gamma_ = s0.Gamma0;
  gamma_current_ = sd.Gamma0;
  gamma_previous_ = sd.Gamma1;
  c_ = s0.C;
  delay_samples_ = sd.delay_samples;
  forces_ = RingBuffer<double>(static_cast<std::size_t>(delay_samples_) + 2);
  e_ = Vector::Zero(phi_.rows());
}

double SmithPredictor::Correction() const { return (c_ * e_).value(); }

void SmithPredictor::Record(double force_N) {
  forces_.Push(force_N);
  const std::size_t d = static_cast<std::size_t>(delay_samples_);
  e_ = phi_ * e_ + gamma_ * force_N - gamma_current_ * forces_.Newest(d) - gamma_previous_ * forces_.Newest(d + 1);
}

void SmithPredictor::Reset() {
  forces_.Fill(0.0);
  e_.setZero();
}

}  // namespace dctsync::sim
