#include "sim/analysis/transport_margins.hpp"

#include <optional>
#include <tuple>

#include "design/loop_family.hpp"
#include "design/margins.hpp"
#include "design/predictor_loop.hpp"
#include "design/smith_loop.hpp"
#include "design/pid.hpp"
#include "design/root_locus.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"
#include "sim/control/kalman_predictor.hpp"
#include "sim/model/transport_model.hpp"
#include "sim/params/memo.hpp"

namespace dctsync::sim {

namespace {

// The predictors' loops on `loop_plant` (control delay included), their models built as the
// observer builds them from `model` (the plant the controller believes).
class PredictorLoops {
 public:
  PredictorLoops(const PlantParams& model, const ControllerParams& controller,
                 const design::DiscreteTransferFunction& loop_plant)
      : model_(model), controller_(controller), loop_plant_(loop_plant) {}

  design::PredictorLoopAnalysis Analyze(TransportFeedback feedback, const design::PidController& pid) {
    if (feedback == TransportFeedback::kSmith) {
      if (!smith_) {
        const double ts = controller_.sample_time_s;
        design::TransferFunction g = TransportModel(model_);
        g.input_delay_s += controller_.control_delay_samples * ts;
        design::TransferFunction g0 = g;
        g0.input_delay_s = 0.0;
        smith_ = SmithModels{design::Discretize(g, ts), design::Discretize(g0, ts)};
      }
      return design::AnalyzeSmithLoop(loop_plant_, smith_->delayed, smith_->delay_free, pid);
    }
    if (!kalman_)
      kalman_ = KalmanPredictor(MakeKalmanPredictorModel(MakeForkModel(model_, controller_), model_, controller_,
                                                         model_.hydraulics.delay_s))
                    .Linearized();
    return design::AnalyzePredictorLoop(loop_plant_, *kalman_, pid);
  }

 private:
  const PlantParams& model_;
  const ControllerParams& controller_;
  const design::DiscreteTransferFunction& loop_plant_;
  // Built on first use and shared by every state with that feedback.
  struct SmithModels {
    design::DiscreteTransferFunction delayed, delay_free;
  };
  std::optional<SmithModels> smith_;
  std::optional<design::LinearPredictor> kalman_;
};

// What a family of PID loops on one loop plant depends on: the plant and the PID's fixed denominator.
struct PidFamilyKey {
  design::DiscreteTransferFunction loop_plant;
  design::Polynomial pid_den;
  bool operator==(const PidFamilyKey& o) const {
    return loop_plant.num == o.loop_plant.num && loop_plant.den == o.loop_plant.den &&
           loop_plant.sample_time_s == o.loop_plant.sample_time_s &&
           loop_plant.delay_samples == o.loop_plant.delay_samples && pid_den == o.pid_den;
  }
};

// Distinct families kept (one per loop plant and PID structure, PID or PD).
constexpr std::size_t kKeptPidFamilies = 64;

// The gain, phase and delay margins (no Ms, Mt or disk margin) of `pid` on `loop_plant`, the plant
// part sampled once per loop plant and PID structure (design::LoopFamily).
design::Margins PidLoopCrossovers(const design::DiscreteTransferFunction& pid,
                                  const design::DiscreteTransferFunction& loop_plant) {
  static Memo<PidFamilyKey, design::LoopFamily> kept(kKeptPidFamilies);
  const auto family = kept.Get({loop_plant, pid.den}, [](const PidFamilyKey& key) {
    design::MarginOptions crossovers;
    crossovers.peaks = false;
    const design::FrequencyFunction plant = design::ToFrequencyFunction(key.loop_plant);
    return design::LoopFamily({plant.num, key.pid_den * plant.den, plant.delay_s, plant.sample_time_s}, crossovers);
  });
  return family->ComputeMargins(pid.num);
}

}  // namespace

std::vector<StateLoopMargins> TransportLoopMargins(const PlantParams& plant, const ControllerParams& controller,
                                                   const TransportMarginOptions& options) {
  const double ts = controller.sample_time_s;
  const design::DiscreteTransferFunction loop_plant = TransportLoopPlant(plant, ts, controller.control_delay_samples);
  using Choice = std::optional<TransportFeedback> FeedbackByState::*;
  const std::tuple<const char*, const StatePid*, Choice> states[] = {
      {"before_sync", &controller.transport.before_sync, &FeedbackByState::before_sync},
      {"after_sync", &controller.transport.after_sync, &FeedbackByState::after_sync},
      {"engaging", &controller.transport.engaging, &FeedbackByState::engaging},
      {"disengaging", &controller.transport.disengaging, &FeedbackByState::disengaging}};
  PredictorLoops predictors(options.predictor_model ? *options.predictor_model : plant, controller, loop_plant);
  std::vector<StateLoopMargins> out;
  for (const auto& [name, pid, choice] : states) {
    StateLoopMargins m{name, pid->K_N_per_m, pid->Ki_per_s, pid->Kd_s, false, std::nullopt, std::nullopt,
                       std::nullopt, std::nullopt, controller.transport.FeedbackOf(choice)};
    if (m.feedback != TransportFeedback::kMeasured) {
      // The PID on the prediction; k_max does not depend on K, so K = 0 is analysed at K = 1.
      const bool active = pid->K_N_per_m > 0.0;
      const auto a = predictors.Analyze(m.feedback, {active ? pid->K_N_per_m : 1.0, pid->Ki_per_s, pid->Kd_s});
      if (options.gain_limits) m.k_max = a.gain_limit.k_max;
      if (active) {
        m.stable = a.closed_loop_stable;
        m.gain_margin_dB = a.margins.gain_margin_dB;
        m.phase_margin_deg = a.margins.phase_margin_deg;
        m.delay_margin_s = a.margins.delay_margin_s;
      }
      out.push_back(m);
      continue;
    }
    if (options.gain_limits)
      m.k_max = design::LargestStableGain(design::Series(design::DiscretePid({1.0, pid->Ki_per_s, pid->Kd_s}, ts),
                                                         loop_plant)).k_max;
    if (pid->K_N_per_m > 0.0) {
      const auto controller_tf = design::DiscretePid({pid->K_N_per_m, pid->Ki_per_s, pid->Kd_s}, ts);
      m.stable = design::IsClosedLoopStable(design::Series(controller_tf, loop_plant));
      const auto margins = PidLoopCrossovers(controller_tf, loop_plant);
      m.gain_margin_dB = margins.gain_margin_dB;
      m.phase_margin_deg = margins.phase_margin_deg;
      m.delay_margin_s = margins.delay_margin_s;
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace dctsync::sim
