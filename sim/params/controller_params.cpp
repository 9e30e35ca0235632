#include "sim/params/controller_params.hpp"

namespace dctsync::sim {

using config::FormatNumber;

void SyncControllerParams::Check(const config::Checker& c) const {
  c.Require(f_0_N <= f_ss_N, "f_0_N", f_0_N, "N", "must be <= f_ss_N (" + FormatNumber(f_ss_N) + " N)");
  c.Require(f_ss_N <= f_max_N, "f_ss_N", f_ss_N, "N", "must be <= f_max_N (" + FormatNumber(f_max_N) + " N)");
  c.Require(f_end_N <= f_max_N, "f_end_N", f_end_N, "N", "must be <= f_max_N (" + FormatNumber(f_max_N) + " N)");
  // The decrease of fig. 4.9 runs from f_ss down to f_end with slope k_s,lo (A_+ and A_s of
  // appendix B assume f_end <= f_ss; section 5.4 keeps f_end = 100 N < f_ss = 150 N).
  c.Require(f_end_N <= f_ss_N, "f_end_N", f_end_N, "N", "must be <= f_ss_N (" + FormatNumber(f_ss_N) + " N)");
  c.Require(k_s_lo_N_per_s <= k_s_hi_N_per_s, "k_s_lo_N_per_s", k_s_lo_N_per_s, "N/s",
            "must be <= k_s_hi_N_per_s (" + FormatNumber(k_s_hi_N_per_s) + " N/s)");
}

void DragFitParams::Check(const config::Checker& c) const {
  c.Require(temperature_max_C > temperature_min_C, "temperature_max_C", temperature_max_C, "degC",
            "must be > temperature_min_C (" + FormatNumber(temperature_min_C) + " degC)");
  c.Require(speed_max_rad_per_s > speed_min_rad_per_s, "speed_max_rad_per_s", speed_max_rad_per_s, "rad/s",
            "must be > speed_min_rad_per_s (" + FormatNumber(speed_min_rad_per_s) + " rad/s)");
}

void ControllerParams::Check(const config::Checker& c) const {
  // Two predictions cannot both be the feedback: the thesis' (observer) or transport.feedback's.
  const bool predictor = transport.Uses(TransportFeedback::kSmith) || transport.Uses(TransportFeedback::kKalman);
  c.RequireThat(!(observer.prediction_for_feedback && predictor), "observer.prediction_for_feedback",
                "must be false when controller.transport.feedback or one of controller.transport.feedback_per_state "
                "is \"smith\" or \"kalman\" (the predictor already is the feedback)");
}

void CheckAgainstPlant(const ControllerParams& controller, const PlantParams& plant, const std::string& path,
                       const config::SourceMap& sources) {
  const double a1 = plant.hydraulics.area_1_m2, a2 = plant.hydraulics.area_2_m2;
  const double p_max = plant.hydraulics.max_pressure_Pa;
  const double back = controller.state_machine.back_pressure_Pa;
  const config::Checker machine(config::JoinPath(path, "state_machine"), sources);
  machine.Require(back <= p_max, "back_pressure_Pa", back, "Pa",
                  "must be <= plant.hydraulics.max_pressure_Pa (" + FormatNumber(p_max) + " Pa)");
  const config::Checker sync(config::JoinPath(path, "sync"), sources);
  const double f_max = controller.sync.f_max_N;
  const double limit_pos = a1 * p_max - a2 * back;
  sync.Require(f_max <= limit_pos, "f_max_N", f_max, "N",
               "must be <= A_1 p_max - A_2 back_pressure = " + FormatNumber(limit_pos) +
                   " N (line 1 would saturate before reaching f_max)");
  const double limit_neg = a2 * p_max - a1 * back;
  sync.Require(f_max * a2 / a1 <= limit_neg, "f_max_N", f_max, "N",
               "the negative side's f_max A_2/A_1 = " + FormatNumber(f_max * a2 / a1) +
                   " N must be <= A_2 p_max - A_1 back_pressure = " + FormatNumber(limit_neg) +
                   " N (line 2 would saturate before reaching it)");
}

}  // namespace dctsync::sim
