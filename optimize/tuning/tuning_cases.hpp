#pragma once
// The tuning set: the named scenarios and the Monte Carlo draws of the uncertain plant parameters
// (table 5.1) every candidate controller is simulated on.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/config/config.hpp"

namespace dctsync::optimize {

/// Resolves the configuration of a scenario (nullopt: the base configuration's own scenario) with
/// the user's --config/--set and then `extra_sets` ("PATH=VALUE", e.g. an operating point) applied.
using CaseResolver =
    std::function<config::Config(const std::optional<std::string>& scenario, const std::vector<std::string>& extra_sets)>;

/// One simulated case of the tuning set.
struct TuningCase {
  std::string name;         // the scenario name, or "monte_carlo_<k>"
  config::Config config;    // resolved; the design vector is applied onto it
  bool monte_carlo = false;
};

/// Returns the truth factors of Monte Carlo draw `draw`: each table 5.1 factor uniform in
/// [low, high] from DeriveSeed(seed, draw), except the cone friction's, whose upper end is cut
/// where μ_cone·f/sin θ_cone would reach 0.95 (a cone at or beyond 1 self-locks, thesis 2.2.2).
sim::TruthFactors DrawTruthFactors(std::uint64_t seed, int draw, double low, double high,
                                   const sim::PlantParams& nominal);

/// Returns the tuning set of `tune`: each of tune.scenarios, then tune.monte_carlo_draws draws on
/// the base scenario (its truth factors multiplied by DrawTruthFactors, seeded from config.seed).
/// Throws config::InputError (from `resolve`) for an unknown scenario name.
std::vector<TuningCase> BuildTuningCases(const config::Config& base, const CaseResolver& resolve,
                                         const std::vector<std::string>& extra_sets);

}  // namespace dctsync::optimize
