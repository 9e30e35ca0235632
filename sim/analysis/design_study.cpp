#include "sim/analysis/design_study.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "design/frequency_function.hpp"
#include "design/pid.hpp"
#include "design/zoh.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"
#include "sim/control/kalman_predictor.hpp"
#include "sim/model/transport_model.hpp"

namespace dctsync::sim {
namespace {

design::PidController ToPid(const DesignControllerParams& c) {
  const bool integral = c.type == ControllerType::kPi || c.type == ControllerType::kPid;
  const bool derivative = c.type == ControllerType::kPd || c.type == ControllerType::kPid;
  return {c.K, integral ? c.Ki_per_s : 0.0, derivative ? c.Kd_s : 0.0};
}

// Rethrows a design/ validation message as the input error of the design.* field it concerns.
template <typename F>
auto AsInputError(const std::string& field, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw config::InputError(field + ": " + e.what());
  }
}

// Refuses a continuous loop whose delay phase over its analysed band is beyond the limit
// (design/frequency_function.hpp): its analysis would take minutes and gigabytes.
void CheckDelayPhaseSpan(const design::TransferFunction& loop, const std::string& field) {
  const design::FrequencyFunction f = design::ToFrequencyFunction(loop);
  const double span = design::DelayPhaseSpan_rad(f);
  if (span > design::kMaxDelayPhaseSpan_rad)
    throw config::InputError(field + ": a continuous loop with " + config::FormatNumber(f.delay_s) +
                             " s of delay and dynamics up to " + config::FormatNumber(f.NaturalRange().second / 100.0) +
                             " rad/s turns its delay phase through " + config::FormatNumber(span) +
                             " rad over the analysed band; must be <= " + config::FormatNumber(design::kMaxDelayPhaseSpan_rad) +
                             " rad (the limit on delay × bandwidth of a continuous analysis); analyse it in the discrete "
                             "domain (design.domain = \"discrete\"), whose band ends at π/T");
}

design::TransferFunction UserPlant(const UserPlantParams& p) {
  design::TransferFunction g{design::Polynomial(p.num), design::Polynomial(p.den), p.input_delay_s};
  AsInputError("design.plant", [&] { design::ValidatePlant(g); });
  return g;
}

design::DiscreteTransferFunction UserPlantInZ(const UserPlantParams& p, double sample_time_s) {
  design::DiscreteTransferFunction g{design::Polynomial(p.num), design::Polynomial(p.den), sample_time_s,
                                     p.delay_samples};
  AsInputError("design.plant", [&] { design::ValidatePlant(g); });
  return g;
}

// Why the integrating-process rules cannot be used on this plant, or "" when they can.
std::string IntegratingRuleObstacle(const DesignStudy& s) {
  if (!s.continuous) return "the plant is given in z; the rule needs the continuous model b/s·e^{-sL}";
  const int poles = s.continuous->den.RootMultiplicityAtZero();
  if (poles != 1)
    return "the plant has " + std::to_string(poles) + " free integrator(s) (type " + std::to_string(poles) +
           "); the rule is for an integrating process b/s·e^{-sL} (type 1)";
  if (!s.integrating) return "num(0) = 0: the integrator is cancelled by a zero at s = 0";
  if (!(s.integrating->model.b > 0.0))
    return "the integrator gain b = lim s·G(s) is negative (a reverse-acting plant); the rule is for b > 0";
  if (!(s.integrating->model.L_s > 0.0))
    return "the loop has no dead time (L = 0 s): the rule's gain, proportional to 1/(bL), is unbounded; it needs L > 0";
  return "";
}

std::string UltimateCycleObstacle(const design::GainLimit& g) {
  switch (g.status) {
    case design::GainLimitStatus::kUnlimited: return "P control is stable for every gain K > 0: there is no ultimate cycle";
    case design::GainLimitStatus::kUnstableForSmallGain:
      return "P control is unstable for small gains: there is no ultimate cycle";
    case design::GainLimitStatus::kLimited: break;
  }
  return "P control loses stability through a real root (ω = 0 or the Nyquist frequency's z = -1 with no "
         "oscillation at ω > 0) or at infinite frequency: no finite ultimate period";
}

// Ziegler–Nichols, AMIGO and SIMC from the integrating model; the ultimate-cycle rule from the
// exact stability limit of P control on the analysed loop. Rules that do not apply say why.
std::vector<TuningRow> TuningRows(const DesignStudy& s, const design::GainLimit& p_limit) {
  std::vector<TuningRow> rows = {
      {"ziegler_nichols_step", "Ziegler–Nichols step response (thesis table 4.5)",
       "Ziegler & Nichols 1942, Trans. ASME 64:759–768; Åström & Hägglund 2006", {}, true, {}},
      {"amigo", "AMIGO, integrating process", "Åström & Hägglund 2006, Advanced PID Control, ch. 7", {}, true, {}},
      {"simc", "SIMC, integrating process (τc = L)", "Skogestad 2003, J. Process Control 13:291–309", {}, true, {}}};
  const std::string obstacle = IntegratingRuleObstacle(s);
  for (auto& row : rows) {
    row.applicable = obstacle.empty();
    row.reason = obstacle;
  }
  if (obstacle.empty()) {
    const auto& m = s.integrating->model;
    rows[0].setting = design::ZieglerNicholsStep(m);
    rows[1].setting = design::AmigoIntegrating(m);
    rows[2].setting = design::SimcIntegrating(m);
  }
  TuningRow ultimate{"ziegler_nichols_ultimate", "Ziegler–Nichols ultimate cycle (exact Ku, Tu of the loop)",
                     "Ziegler & Nichols 1942, Trans. ASME 64:759–768", {}, true, {}};
  if (s.ultimate) {
    ultimate.setting = design::ZieglerNicholsUltimate(*s.ultimate);
  } else {
    ultimate.applicable = false;
    ultimate.reason = UltimateCycleObstacle(p_limit);
  }
  rows.push_back(std::move(ultimate));
  return rows;
}

bool HasOneFreeIntegrator(const design::TransferFunction& g) {
  return g.den.RootMultiplicityAtZero() == 1 && g.num.RootMultiplicityAtZero() == 0;
}

double PeakOver(const design::FrequencyResponse& r, double low_rad_per_s, double high_rad_per_s) {
  double best = 0.0;
  for (std::size_t i = 0; i < r.frequency_rad_per_s.size(); ++i)
    if (r.frequency_rad_per_s[i] >= low_rad_per_s && r.frequency_rad_per_s[i] <= high_rad_per_s)
      best = std::max(best, r.magnitude[i]);
  return best;
}

}  // namespace

std::vector<SensitivityBand> CompareSensitivities(const LoopStudy& first, const LoopStudy& second) {
  const auto& grid = first.analysis.sensitivities.sensitivity.frequency_rad_per_s;
  const double wc = first.analysis.margins.gain_crossover_rad_per_s.value_or(std::sqrt(grid.front() * grid.back()));
  std::vector<SensitivityBand> bands = {{"low", wc / 20.0, wc / 2.0},
                                        {"crossover", wc / 2.0, 2.0 * wc},
                                        {"high", 2.0 * wc, grid.back()}};
  for (auto& b : bands) {
    b.first_max_s = PeakOver(first.analysis.sensitivities.sensitivity, b.low_rad_per_s, b.high_rad_per_s);
    b.second_max_s = PeakOver(second.analysis.sensitivities.sensitivity, b.low_rad_per_s, b.high_rad_per_s);
    b.first_max_t = PeakOver(first.analysis.sensitivities.complementary, b.low_rad_per_s, b.high_rad_per_s);
    b.second_max_t = PeakOver(second.analysis.sensitivities.complementary, b.low_rad_per_s, b.high_rad_per_s);
  }
  return bands;
}

namespace {
// The discrete loop with a Smith predictor whose model is `plant` with its input delay scaled by
// `model_delay_factor`, plus the loop's control delay, and without any delay.
design::SmithLoopAnalysis SmithLoop(const design::TransferFunction& plant, const design::DiscreteTransferFunction& path,
                                    const DesignStudy& s, const design::PidController& pid, double model_delay_factor,
                                    const design::LoopAnalysisOptions& options) {
  design::TransferFunction model = plant;
  model.input_delay_s = plant.input_delay_s * model_delay_factor + s.control_delay_samples * s.sample_time_s;
  design::TransferFunction delay_free = plant;
  delay_free.input_delay_s = 0.0;
  return design::AnalyzeSmithLoop(path, design::Discretize(model, s.sample_time_s),
                                  design::Discretize(delay_free, s.sample_time_s), pid, options);
}

// The discrete loop with the controller's Kalman predictor (its fork model, valve lag and noise;
// T_ad scaled by design.kalman_model_delay_factor) at the design's sample time and control delay.
design::PredictorLoopAnalysis KalmanLoop(const config::Config& config, const design::DiscreteTransferFunction& path,
                                         const DesignStudy& s, const design::PidController& pid,
                                         const design::LoopAnalysisOptions& options) {
  ControllerParams controller = config.controller;
  controller.sample_time_s = s.sample_time_s;
  controller.control_delay_samples = s.control_delay_samples;
  const double actuator_delay_s = config.plant.hydraulics.delay_s * config.design.kalman_model_delay_factor;
  const KalmanPredictor predictor(
      MakeKalmanPredictorModel(MakeForkModel(config.plant, controller), config.plant, controller, actuator_delay_s));
  return design::AnalyzePredictorLoop(path, predictor.Linearized(), pid, options);
}
}  // namespace

DesignStudy RunDesignStudy(const config::Config& config) {
  const DesignParams& d = config.design;
  DesignStudy s;
  s.transport_model = !d.plant.has_value();
  s.domain = d.domain;
  if (s.transport_model) {
    s.continuous = TransportModel(config.plant);
    s.sample_time_s = d.sample_time_s.value_or(config.controller.sample_time_s);
    s.control_delay_samples =
        static_cast<int>(d.control_delay_samples.value_or(config.controller.control_delay_samples));
  } else {
    s.sample_time_s = d.sample_time_s.value_or(0.0);
    s.control_delay_samples = static_cast<int>(d.control_delay_samples.value_or(0.0));
    if (d.plant->variable == PlantVariable::kZ) s.discrete = UserPlantInZ(*d.plant, s.sample_time_s);
    else s.continuous = UserPlant(*d.plant);
  }
  // The delay of the loop beyond the plant's own (eq. 4.9: T_cd).
  const double extra_delay_s = s.sample_time_s > 0.0 ? s.control_delay_samples * s.sample_time_s : 0.0;
  if (s.continuous && s.sample_time_s > 0.0) s.discrete = design::Discretize(*s.continuous, s.sample_time_s);
  if (s.continuous && HasOneFreeIntegrator(*s.continuous))
    s.integrating = design::FitIntegratingModel(*s.continuous, extra_delay_s);

  // The path the controller drives: the plant with every delay of the loop.
  design::DiscreteTransferFunction discrete_path;
  design::TransferFunction continuous_path;
  design::GainLimit p_limit;
  if (s.domain == DesignDomain::kDiscrete) {
    discrete_path = *s.discrete;
    discrete_path.delay_samples += s.control_delay_samples;
    p_limit = design::LargestStableGain(discrete_path);
    s.ultimate = design::FindUltimateCycle(discrete_path);
  } else {
    continuous_path = *s.continuous;
    continuous_path.input_delay_s += extra_delay_s;
    CheckDelayPhaseSpan(continuous_path, "design.plant");
    p_limit = design::LargestStableGain(continuous_path);
    s.ultimate = design::FindUltimateCycle(continuous_path);
  }
  s.tuning = TuningRows(s, p_limit);

  std::vector<std::pair<std::string, design::PidController>> controllers;
  if (d.controllers.empty()) {
    if (!s.tuning[0].applicable)
      throw config::InputError("design.controllers: empty, and the Ziegler–Nichols seed of the default PID/PD loops "
                               "does not apply: " + s.tuning[0].reason + "; list the controllers to analyse");
    // Section 4.3.1: PID and PD at K = 0.3·K̃, K_i = 1/T_i for the PID, the same K_d for both.
    design::PidController pid = design::ToController(s.tuning[0].setting);
    pid.K *= d.gain_factor;
    controllers.emplace_back("PID", pid);
    controllers.emplace_back("PD", design::PidController{pid.K, 0.0, pid.Kd_s});
  } else {
    for (const auto& c : d.controllers) controllers.emplace_back(c.name, ToPid(c));
  }
  design::LoopAnalysisOptions options;
  options.frequency_points = d.frequency_points;
  design::StabilityRegionOptions region;
  region.curve_points = d.region_points;
  region.min_gain_margin_dB = d.min_gain_margin_dB;
  region.min_phase_margin_deg = d.min_phase_margin_deg;
  // Derivative action on a biproper continuous plant is refused before any loop is analysed.
  const bool biproper_continuous = s.domain == DesignDomain::kContinuous &&
                                   continuous_path.num.Trimmed().Degree() == continuous_path.den.Degree();
  for (std::size_t i = 0; i < controllers.size() && biproper_continuous; ++i) {
    const double Kd = controllers[i].second.Kd_s;
    if (Kd > 0.0)
      throw config::InputError("design.controllers[" + std::to_string(i) + "].Kd_s = " + std::to_string(Kd) +
                               " s; a continuous controller with derivative action on a biproper plant (degree(num) "
                               "= degree(den)) makes an improper loop; use a strictly proper plant or the discrete domain");
  }
  for (std::size_t i = 0; i < controllers.size() && s.domain == DesignDomain::kContinuous; ++i)
    CheckDelayPhaseSpan(design::Series(design::ContinuousPid(controllers[i].second), continuous_path),
                        "design.controllers[" + std::to_string(i) + "] (" + controllers[i].first + ")");
  // One region per K_d (the default PID and PD share theirs), traced once for all its loops.
  std::map<double, std::vector<std::size_t>> by_Kd;
  for (std::size_t i = 0; i < controllers.size(); ++i) by_Kd[controllers[i].second.Kd_s].push_back(i);
  std::vector<design::StabilityRegion> regions(controllers.size());
  for (const auto& [Kd, members] : by_Kd) {
    std::vector<design::PidController> loops;
    for (std::size_t i : members) loops.push_back(controllers[i].second);
    const auto located = s.domain == DesignDomain::kDiscrete ? design::ComputeStabilityRegions(discrete_path, loops, region)
                                                             : design::ComputeStabilityRegions(continuous_path, loops, region);
    for (std::size_t k = 0; k < members.size(); ++k) regions[members[k]] = located[k];
  }
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const auto& [name, pid] = controllers[i];
    s.loops.push_back({name,
                       s.domain == DesignDomain::kDiscrete ? design::AnalyzeLoop(discrete_path, pid, 0, options)
                                                           : design::AnalyzeLoop(continuous_path, pid, options),
                       std::move(regions[i]), std::nullopt, std::nullopt});
    // Only a loop with a delay has something for a Smith predictor to remove.
    if (s.domain == DesignDomain::kDiscrete && s.continuous &&
        s.continuous->input_delay_s + s.control_delay_samples * s.sample_time_s > 0.0)
      s.loops.back().smith = SmithLoop(*s.continuous, discrete_path, s, pid, d.smith_model_delay_factor, options);
    if (s.domain == DesignDomain::kDiscrete && s.transport_model)
      s.loops.back().kalman = KalmanLoop(config, discrete_path, s, pid, options);
  }
  return s;
}

}  // namespace dctsync::sim
