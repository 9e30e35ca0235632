#include "sim/analysis/design_study.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "design/zoh.hpp"
#include "sim/config/input_error.hpp"
#include "sim/model/transport_model.hpp"

namespace dctsync::sim {
namespace {

design::PidController ToPid(const DesignControllerParams& c) {
  const bool integral = c.type == ControllerType::kPi || c.type == ControllerType::kPid;
  const bool derivative = c.type == ControllerType::kPd || c.type == ControllerType::kPid;
  return {c.K, integral ? c.Ki_per_s : 0.0, derivative ? c.Kd_s : 0.0};
}

design::TransferFunction UserPlant(const UserPlantParams& p) {
  design::TransferFunction g{design::Polynomial(p.num), design::Polynomial(p.den), p.input_delay_s};
  try {
    design::ValidatePlant(g);
  } catch (const std::invalid_argument& e) {
    throw config::InputError("design.plant: " + std::string(e.what()));
  }
  return g;
}

// Ziegler–Nichols, AMIGO and SIMC from the integrating model; the ultimate-cycle rule from the
// exact stability limit of P control on the analysed loop.
std::vector<TuningRow> TuningRows(const DesignStudy& s) {
  std::vector<TuningRow> rows;
  if (s.integrating) {
    const auto& m = s.integrating->model;
    rows.push_back({"ziegler_nichols_step", "Ziegler–Nichols step response (thesis table 4.5)",
                    "Ziegler & Nichols 1942, Trans. ASME 64:759–768; Åström & Hägglund 2006", design::ZieglerNicholsStep(m)});
    rows.push_back({"amigo", "AMIGO, integrating process", "Åström & Hägglund 2006, Advanced PID Control, ch. 7",
                    design::AmigoIntegrating(m)});
    rows.push_back({"simc", "SIMC, integrating process (τc = L)", "Skogestad 2003, J. Process Control 13:291–309",
                    design::SimcIntegrating(m)});
  }
  if (s.ultimate)
    rows.push_back({"ziegler_nichols_ultimate", "Ziegler–Nichols ultimate cycle (exact Ku, Tu of the loop)",
                    "Ziegler & Nichols 1942, Trans. ASME 64:759–768", design::ZieglerNicholsUltimate(*s.ultimate)});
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

DesignStudy RunDesignStudy(const config::Config& config) {
  const DesignParams& d = config.design;
  DesignStudy s;
  s.transport_model = !d.plant.has_value();
  s.domain = d.domain;
  double extra_delay_s = 0.0;  // delay of the loop beyond the plant's own (eq. 4.9: T_cd)
  if (s.transport_model) {
    s.continuous = TransportModel(config.plant);
    s.sample_time_s = d.sample_time_s.value_or(config.controller.sample_time_s);
    s.control_delay_samples =
        static_cast<int>(d.control_delay_samples.value_or(config.controller.control_delay_samples));
  } else {
    s.continuous = UserPlant(*d.plant);
    s.sample_time_s = d.sample_time_s.value_or(0.0);
    s.control_delay_samples = static_cast<int>(d.control_delay_samples.value_or(0.0));
  }
  if (s.sample_time_s > 0.0) {
    s.discrete = design::Discretize(s.continuous, s.sample_time_s);
    extra_delay_s = s.control_delay_samples * s.sample_time_s;
  }
  if (HasOneFreeIntegrator(s.continuous)) s.integrating = design::FitIntegratingModel(s.continuous, extra_delay_s);

  if (s.domain == DesignDomain::kDiscrete) {
    design::DiscreteTransferFunction loop = *s.discrete;
    loop.delay_samples += s.control_delay_samples;
    s.ultimate = design::FindUltimateCycle(loop);
  } else {
    design::TransferFunction loop = s.continuous;
    loop.input_delay_s += extra_delay_s;
    s.ultimate = design::FindUltimateCycle(loop);
  }
  s.tuning = TuningRows(s);

  std::vector<std::pair<std::string, design::PidController>> controllers;
  if (d.controllers.empty()) {
    if (!s.integrating) throw config::InputError("design.controllers: empty, and the plant is not integrating");
    // Section 4.3.1: PID and PD at K = 0.3·K̃, K_i = 1/T_i for the PID, the same K_d for both.
    design::PidController pid = design::ToController(design::ZieglerNicholsStep(s.integrating->model));
    pid.K *= d.gain_factor;
    controllers.emplace_back("PID", pid);
    controllers.emplace_back("PD", design::PidController{pid.K, 0.0, pid.Kd_s});
  } else {
    for (const auto& c : d.controllers) controllers.emplace_back(c.name, ToPid(c));
  }
  design::LoopAnalysisOptions options;
  options.frequency_points = d.frequency_points;
  for (const auto& [name, pid] : controllers) {
    if (s.domain == DesignDomain::kDiscrete) {
      s.loops.push_back({name, design::AnalyzeLoop(*s.discrete, pid, s.control_delay_samples, options)});
    } else {
      design::TransferFunction plant = s.continuous;
      plant.input_delay_s += extra_delay_s;
      s.loops.push_back({name, design::AnalyzeLoop(plant, pid, options)});
    }
  }
  return s;
}

}  // namespace dctsync::sim
