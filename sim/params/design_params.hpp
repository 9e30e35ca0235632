#pragma once
// The `design` section: linear analysis of the DCT transport loop or of any user plant.

#include <optional>
#include <string>
#include <vector>

#include "sim/config/fields.hpp"

namespace dctsync::sim {

using config::Rule;

/// The variable a user plant's polynomials are written in.
enum class PlantVariable { kS, kZ };

/// Highest degree of a user plant's polynomials: root finding and the ZOH are O(n³), and beyond
/// this degree double-precision coefficients no longer determine the roots.
inline constexpr std::size_t kMaxPlantDegree = 100;

/// A user's plant, coefficients in descending powers: a continuous transfer function in s with an
/// input delay, or (variable "z") a discrete one at design.sample_time_s with a delay in samples.
struct UserPlantParams {
  std::vector<double> num = {1.0};
  std::vector<double> den = {1.0, 1.0};
  double input_delay_s = 0.0;
  PlantVariable variable = PlantVariable::kS;
  int delay_samples = 0;  // z^-delay_samples; only for variable "z"

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Numbers("num", s.num, Rule::Any().AtMostElements(kMaxPlantDegree + 1));
    v.Numbers("den", s.den, Rule::Any().AtMostElements(kMaxPlantDegree + 1));
    v.Number("input_delay_s", s.input_delay_s, Rule::NonNegative(), "s");
    v.Choice("variable", s.variable, config::Choices<PlantVariable>{{"s", PlantVariable::kS}, {"z", PlantVariable::kZ}});
    v.Integer("delay_samples", s.delay_samples, Rule::Between(0, 1000), "samples");
  }
  void Check(const config::Checker& c) const;
};

/// Controller structure of a loop to analyse.
enum class ControllerType { kGain, kPi, kPd, kPid };

inline const config::Choices<ControllerType>& ControllerTypeChoices() {
  static const config::Choices<ControllerType> choices = {{"gain", ControllerType::kGain},
                                                          {"pi", ControllerType::kPi},
                                                          {"pd", ControllerType::kPd},
                                                          {"pid", ControllerType::kPid}};
  return choices;
}

/// One controller K(1 + K_i/s + K_d s) to analyse (terms absent from `type` are ignored).
struct DesignControllerParams {
  std::string name = "P";
  ControllerType type = ControllerType::kGain;
  double K = 1.0;
  double Ki_per_s = 0.0;
  double Kd_s = 0.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("name", s.name);
    v.Choice("type", s.type, ControllerTypeChoices());
    v.Number("K", s.K, Rule::Positive());
    v.Number("Ki_per_s", s.Ki_per_s, Rule::NonNegative(), "1/s");
    v.Number("Kd_s", s.Kd_s, Rule::NonNegative(), "s");
  }
  void Check(const config::Checker& c) const;
};

/// Analysis domain of the loops.
enum class DesignDomain { kContinuous, kDiscrete };

/// The `design` section (docs/commands/design.md, docs/formats.md design.json).
struct DesignParams {
  // Absent: the transport model G_t(s) of the `plant` section; present: the user's plant.
  std::optional<UserPlantParams> plant;
  DesignDomain domain = DesignDomain::kDiscrete;
  // Null: controller.sample_time_s for the DCT model; required for a discrete user plant.
  std::optional<double> sample_time_s;
  // Null: controller.control_delay_samples for the DCT model, 0 for a user plant.
  std::optional<double> control_delay_samples;
  // Empty for the DCT model: the thesis' PID and PD loops at K = gain_factor·K̃.
  std::vector<DesignControllerParams> controllers;
  double gain_factor = 0.3;
  int frequency_points = 2000;
  // The part of each loop's stabilizing (K, K_i) region drawn as meeting the margins.
  double min_gain_margin_dB = 6.0;
  double min_phase_margin_deg = 45.0;
  int region_points = 150;  // initial samples per D-decomposition boundary curve
  // Each discrete loop of a plant in s is also analysed with a Smith predictor whose
  // model has this times the plant's input delay (1: a perfect model; the control delay is exact).
  double smith_model_delay_factor = 1.0;
  // Each discrete loop of the transport model is also analysed with the Kalman predictor of
  // controller.transport.kalman, whose model has this times the plant's T_ad (1: the
  // nominal delay; T_cd is exact). Its fork model omits the spring and backlash whatever this is.
  double kalman_model_delay_factor = 1.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Optional("plant", s.plant);
    v.Choice("domain", s.domain,
             config::Choices<DesignDomain>{{"continuous", DesignDomain::kContinuous},
                                           {"discrete", DesignDomain::kDiscrete}});
    v.Number("sample_time_s", s.sample_time_s, Rule::Above(0.0, 1.0e3), "s");
    v.Number("control_delay_samples", s.control_delay_samples, Rule::Between(0.0, 100.0), "samples");
    v.List("controllers", s.controllers);
    v.Number("gain_factor", s.gain_factor, Rule::Positive());
    v.Integer("frequency_points", s.frequency_points, Rule::Between(10, 100000));
    v.Number("min_gain_margin_dB", s.min_gain_margin_dB, Rule::Between(0.0, 60.0), "dB");
    v.Number("min_phase_margin_deg", s.min_phase_margin_deg, Rule::Between(0.0, 89.0), "deg");
    v.Integer("region_points", s.region_points, Rule::Between(8, 20000));
    v.Number("smith_model_delay_factor", s.smith_model_delay_factor, Rule::Between(0.0, 10.0));
    v.Number("kalman_model_delay_factor", s.kalman_model_delay_factor, Rule::Between(0.0, 10.0));
  }
  void Check(const config::Checker& c) const;
};

}  // namespace dctsync::sim
