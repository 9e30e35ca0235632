#include "optimize/tuning/tuning_cases.hpp"

#include "optimize/calibration/calibrated_uncertainty.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace dctsync::optimize {

std::vector<UncertainParameter> UncertaintySetOf(const config::Config& config) {
  auto set = UncertaintySet(config.plant, config.tune.monte_carlo_factor_low, config.tune.monte_carlo_factor_high);
  const std::string& from = config.tune.uncertainty_from;
  if (from.empty()) return set;
  return calibration::NarrowToCalibration(std::move(set), config, config::ReadJsonFile(from), from);
}

std::vector<TuningCase> DrawnCases(const config::Config& nominal, DrawStream stream, int count,
                                   const std::string& prefix, int first) {
  const auto set = UncertaintySetOf(nominal);
  std::vector<TuningCase> cases;
  for (int k = first; k < first + count; ++k) {
    TuningCase c{prefix + std::to_string(k + 1), nominal, true, Draw(set, nominal.seed, stream, k)};
    ApplyDraw(set, c.draw, c.config);
    c.config.scenario.name = c.name;
    c.config.scenario.description = "Draw " + std::to_string(k + 1) + " of the uncertainty set on " + nominal.scenario.name;
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<TuningCase> BuildTuningCases(const config::Config& base, const CaseResolver& resolve,
                                         const std::vector<std::string>& extra_sets) {
  std::vector<TuningCase> cases;
  for (const auto& name : base.tune.scenarios) cases.push_back({name, resolve(name, extra_sets), false, {}});
  for (auto& c : DrawnCases(resolve(std::nullopt, extra_sets), DrawStream::kTuning, base.tune.monte_carlo_draws,
                            "monte_carlo_"))
    cases.push_back(std::move(c));
  return cases;
}

std::vector<TuningCase> BuildScreeningCases(const config::Config& base, const CaseResolver& resolve,
                                            const std::vector<std::string>& extra_sets) {
  return DrawnCases(resolve(std::nullopt, extra_sets), DrawStream::kTuning, base.tune.screening_draws, "monte_carlo_",
                    base.tune.monte_carlo_draws);
}

std::vector<TuningCase> BuildValidationCases(const config::Config& base, const CaseResolver& resolve,
                                             const std::vector<std::string>& extra_sets) {
  std::vector<TuningCase> cases;
  for (const auto& s : sim::BuiltinScenarios()) cases.push_back({s.name, resolve(s.name, extra_sets), false, {}});
  for (auto& c : DrawnCases(resolve(std::nullopt, extra_sets), DrawStream::kValidation, base.tune.validation_draws,
                            "validation_"))
    cases.push_back(std::move(c));
  return cases;
}

std::vector<TuningCase> BuildSelectionCases(const config::Config& base, const CaseResolver& resolve,
                                            const std::vector<std::string>& extra_sets) {
  return DrawnCases(resolve(std::nullopt, extra_sets), DrawStream::kSelection, base.tune.selection_draws, "selection_");
}

}  // namespace dctsync::optimize
