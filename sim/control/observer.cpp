#include "sim/control/observer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/model/transport_model.hpp"

namespace dctsync::sim {

ForkMotion PredictForkMotion(const ForkModel& m, ForkMotion x, const RingBuffer<PressureRequest>& requests) {
  const double ts = m.sample_time_s;
  for (std::size_t i = 0; i < requests.capacity(); ++i) {
    const PressureRequest& p = requests.Oldest(i);
    const double other = m.area_1_m2 * p.p1_Pa - m.area_2_m2 * p.p2_Pa - m.viscous_N_s_per_m * x.velocity_m_per_s +
                         m.Detent(x.position_m);
    const double f_sigma = (other + m.Friction(x.velocity_m_per_s, other)) / m.mass_kg;  // eq. 4.2
    x.position_m += ts * x.velocity_m_per_s + 0.5 * ts * ts * f_sigma;                    // eq. 4.4
    x.velocity_m_per_s += f_sigma * ts;                                                   // eq. 4.3
  }
  return x;
}

namespace {
std::size_t HorizonSamples(const PlantParams& nominal, const ControllerParams& p) {
  // n = round(T_ad/T_s) (eq. 4.2) plus the control delay: the request computed now acts on the
  // fork T_cd + T_ad later, and every request in between is stored (4.2.1, fig. 5.11).
  const long n = std::lround(nominal.hydraulics.delay_s / p.sample_time_s);
  return static_cast<std::size_t>(std::max(0L, n) + std::max(0, p.control_delay_samples));
}
}  // namespace

Observer::Observer(const PlantParams& nominal, const ControllerParams& params)
    : params_(params), model_(MakeForkModel(nominal, params)), requests_(HorizonSamples(nominal, params)) {
  drag_ = FitDragModel(nominal.shafts.drag, params.observer.drag_fit);
  // With a predictor as the transport feedback, prediction_for_detent reads that predictor (Estimate).
  prediction_used_ = params.observer.prediction_for_feedback ||
                     (params.observer.prediction_for_detent && params.transport.feedback == TransportFeedback::kMeasured);
  // Both predictors look T_ad + T_cd ahead: from the request computed now to the force it makes.
  const double delay_s = nominal.hydraulics.delay_s + params.control_delay_samples * params.sample_time_s;
  if (params.transport.Uses(TransportFeedback::kSmith))
    smith_.emplace(TransportModel(nominal), delay_s, params.sample_time_s);
  if (params.transport.Uses(TransportFeedback::kKalman))
    kalman_.emplace(MakeKalmanPredictorModel(model_, nominal, params, nominal.hydraulics.delay_s));
}

ObserverOutputs Observer::Estimate(double y1, double y2, double temperature_C) {
  ObserverOutputs out;
  const double ts = params_.sample_time_s;
  out.velocity_estimate_m_per_s = has_last_y1_ ? (y1 - last_y1_) / ts : 0.0;  // eq. 4.5
  last_y1_ = y1;
  has_last_y1_ = true;

  const ForkMotion measured{y1, out.velocity_estimate_m_per_s};
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  out.prediction = prediction_used_ || report_prediction_ ? PredictForkMotion(model_, measured, requests_)
                                                          : ForkMotion{kNaN, kNaN};
  out.measured_feedback_m = params_.observer.prediction_for_feedback ? out.prediction.position_m : y1;
  const ForkMotion smith = smith_ ? ForkMotion{y1 + smith_->Correction(), out.velocity_estimate_m_per_s} : measured;
  const ForkMotion kalman = kalman_ ? kalman_->Estimate(y1) : measured;
  out.smith_position_m = smith.position_m;
  out.kalman_position_m = kalman.position_m;
  // The prediction that feeds the detent estimation when prediction_for_detent: the thesis' by
  // default, transport.feedback's when that is a predictor.
  const TransportFeedback main = params_.transport.feedback;
  const ForkMotion predicted =
      main == TransportFeedback::kSmith ? smith : (main == TransportFeedback::kKalman ? kalman : out.prediction);

  // 4.2.2: detent and static/Coulomb friction at the measured or the predicted fork motion.
  const ForkMotion& at = params_.observer.prediction_for_detent ? predicted : measured;
  out.detent_estimate_N = model_.Detent(at.position_m);
  if (params_.observer.friction_compensation) {
    // Eq. 2.3 at standstill needs F_a,r. With the detent compensated (eq. 4.15) the force left to
    // move the fork against static friction is the controller's force u, so the estimate opposes u
    // (F_a,r = u + detent would make it oppose the detent and cancel the push it should add).
    out.friction_estimate_N = model_.Friction(at.velocity_m_per_s, last_controller_force_N_);
  }
  if (temperature_C != drag_temperature_C_) {
    drag_temperature_C_ = temperature_C;
    drag_k_N_m_s_ = drag_.K(temperature_C);
    drag_m_N_m_ = drag_.M(temperature_C);
  }
  out.drag_estimate_N_m = AffineDragTorque(drag_k_N_m_s_, drag_m_N_m_, y2);
  return out;
}

void Observer::Reset() {
  requests_.Fill({});
  last_y1_ = 0.0;
  has_last_y1_ = false;
  last_controller_force_N_ = 0.0;
  if (smith_) smith_->Reset();
  if (kalman_) kalman_->Reset();
  last_switch_ = ControllerSwitch::kNone;
}

void Observer::Record(double p1, double p2, double controller_force_N, ControllerSwitch controller_switch) {
  requests_.Push({p1, p2});
  last_controller_force_N_ = controller_force_N;
  if (smith_) smith_->Record(controller_switch == ControllerSwitch::kTransport ? controller_force_N : 0.0);
  if (kalman_) {
    if (last_switch_ == ControllerSwitch::kSynchronization && controller_switch != last_switch_) kalman_->ClearBias();
    kalman_->Record(model_.area_1_m2 * p1 - model_.area_2_m2 * p2);
  }
  last_switch_ = controller_switch;
}

}  // namespace dctsync::sim
