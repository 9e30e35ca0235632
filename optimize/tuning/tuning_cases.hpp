#pragma once
// The case sets a candidate controller is simulated on: the tuning set (named scenarios and
// seeded draws of the uncertainty set) and the held-out validation set (every built-in scenario
// and draws from an independent stream).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optimize/tuning/uncertainty_set.hpp"
#include "sim/config/config.hpp"

namespace dctsync::optimize {

/// Resolves the configuration of a scenario (nullopt: the base configuration's own scenario) with
/// the user's --config/--set and then `extra_sets` ("PATH=VALUE", e.g. an operating point) applied.
using CaseResolver =
    std::function<config::Config(const std::optional<std::string>& scenario, const std::vector<std::string>& extra_sets)>;

/// One simulated case.
struct TuningCase {
  std::string name;         // the scenario name, or "monte_carlo_<k>" / "validation_<k>"
  config::Config config;    // resolved; the design vector is applied onto it
  bool monte_carlo = false;
  UncertaintyDraw draw;     // the drawn values when monte_carlo (order of the uncertainty set)
};

/// Returns the uncertainty set of `config` (its nominal plant, tune.monte_carlo_factor_low/high),
/// narrowed to the calibrated intervals of tune.uncertainty_from when given.
std::vector<UncertainParameter> UncertaintySetOf(const config::Config& config);

/// Returns draws `first` … `first` + `count` − 1 of `stream` on `nominal` (its scenario), draw k
/// named "<prefix><k + 1>".
std::vector<TuningCase> DrawnCases(const config::Config& nominal, DrawStream stream, int count,
                                   const std::string& prefix, int first = 0);

/// Returns the tuning set of `tune`: each of tune.scenarios, then tune.monte_carlo_draws draws of
/// the tuning stream on the base scenario. Throws config::InputError (from `resolve`) for an
/// unknown scenario name.
std::vector<TuningCase> BuildTuningCases(const config::Config& base, const CaseResolver& resolve,
                                         const std::vector<std::string>& extra_sets);

/// Returns the screening pool of the case generation: tune.screening_draws further draws of the
/// tuning stream, after the tuning set's own (never the validation stream).
std::vector<TuningCase> BuildScreeningCases(const config::Config& base, const CaseResolver& resolve,
                                            const std::vector<std::string>& extra_sets);

/// Returns the validation set: every built-in scenario with its own settings, then
/// tune.validation_draws draws of the validation stream on the base scenario.
std::vector<TuningCase> BuildValidationCases(const config::Config& base, const CaseResolver& resolve,
                                             const std::vector<std::string>& extra_sets);

/// Returns the ensemble's selection set: tune.selection_draws draws of the selection stream on the
/// base scenario (neither tuned on nor validated on).
std::vector<TuningCase> BuildSelectionCases(const config::Config& base, const CaseResolver& resolve,
                                            const std::vector<std::string>& extra_sets);

}  // namespace dctsync::optimize
