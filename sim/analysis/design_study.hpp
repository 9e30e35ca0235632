#pragma once
// The linear analysis behind `dctsync design`: the transport loop of chapter 3 / section 4.3.1,
// or any user plant, with tuning-rule seeds and one LoopAnalysis per controller.

#include <optional>
#include <string>
#include <vector>

#include "design/loop_analysis.hpp"
#include "design/smith_loop.hpp"
#include "design/stability_region.hpp"
#include "design/tuning_rules.hpp"
#include "sim/config/config.hpp"

namespace dctsync::sim {

/// One tuning rule's result with its literature reference; a rule that does not apply to the
/// plant keeps a zero setting and says why.
struct TuningRow {
  std::string id;         // JSON key, e.g. "ziegler_nichols_step"
  std::string name;       // e.g. "Ziegler–Nichols step response"
  std::string reference;  // literature
  design::PidSetting setting;
  bool applicable = true;
  std::string reason;     // why not, when !applicable
};

/// One analysed loop with its stabilizing (K, K_i) region at its K_d.
struct LoopStudy {
  std::string name;
  design::LoopAnalysis analysis;
  design::StabilityRegion region;
  // The same PID with a Smith predictor (discrete loops of a plant in s; design.smith_model_delay_factor).
  std::optional<design::SmithLoopAnalysis> smith;
  // The same PID on the Kalman predictor's position (discrete loops of the transport model;
  // controller.transport.kalman, design.kalman_model_delay_factor).
  std::optional<design::PredictorLoopAnalysis> kalman;
};

/// Everything `dctsync design` reports.
struct DesignStudy {
  bool transport_model = true;  // true: G_t(s) of the plant section; false: design.plant
  DesignDomain domain = DesignDomain::kDiscrete;
  double sample_time_s = 0.0;   // 0 for a continuous user analysis without a sample time
  int control_delay_samples = 0;
  std::optional<design::TransferFunction> continuous;       // the plant in s, input delay included (absent for a plant in z)
  std::optional<design::DiscreteTransferFunction> discrete; // ZOH of `continuous` (or the plant in z), no control delay
  std::optional<design::IntegratingFit> integrating;        // when the plant has one free integrator
  std::optional<design::UltimateCycle> ultimate;            // of P control on the analysed loop
  std::vector<TuningRow> tuning;
  std::vector<LoopStudy> loops;
};

/// Peak |S| and |T| of two loops over one frequency band.
struct SensitivityBand {
  std::string name;
  double low_rad_per_s = 0.0, high_rad_per_s = 0.0;
  double first_max_s = 0.0, second_max_s = 0.0;
  double first_max_t = 0.0, second_max_t = 0.0;
};

/// Compares loop `first` with loop `second` (thesis fig. 4.8, row T7 of docs/reference.md): peak |S| and |T|
/// over three bands relative to `first`'s gain crossover ω_c — low [ω_c/20, ω_c/2], crossover
/// [ω_c/2, 2ω_c], high [2ω_c, top of the grid] — each loop on its own frequency grid.
std::vector<SensitivityBand> CompareSensitivities(const LoopStudy& first, const LoopStudy& second);

/// Runs the analysis that `config.design` asks for on any proper plant (any type, delay, order,
/// open-loop unstable, in s or z); throws config::InputError only for a plant or controller the
/// analysis cannot take (naming the design.* field), never for a numerical outcome.
DesignStudy RunDesignStudy(const config::Config& config);

}  // namespace dctsync::sim
