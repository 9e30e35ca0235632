#include "optimize/tuning/tuning_cases.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "optimize/solver/random.hpp"

namespace dctsync::optimize {

namespace {

// Stream of DeriveSeed reserved for the tuning set's Monte Carlo draws (others: the optimizer's starts).
constexpr std::uint64_t kMonteCarloStream = 0x7475'6e65'0000'0000ULL;  // "tune"

// The parameters of table 5.1, in the table's order (the order of the draws).
using Factor = double sim::TruthFactors::*;
constexpr Factor kTable51[] = {&sim::TruthFactors::actuator_delay,        &sim::TruthFactors::valve_time_constant,
                               &sim::TruthFactors::fork_viscous_friction, &sim::TruthFactors::fork_coulomb_friction,
                               &sim::TruthFactors::fork_static_friction,  &sim::TruthFactors::coupling_stiffness,
                               &sim::TruthFactors::coupling_damping,      &sim::TruthFactors::sleeve_dynamic_friction,
                               &sim::TruthFactors::cone_friction};

}  // namespace

sim::TruthFactors DrawTruthFactors(std::uint64_t seed, int draw, double low, double high,
                                   const sim::PlantParams& nominal) {
  std::mt19937_64 rng(DeriveSeed(seed, kMonteCarloStream + static_cast<std::uint64_t>(draw)));
  auto factor = [&](double hi) { return low + (hi - low) * Uniform01(rng); };
  const auto& cone = nominal.synchronizer;
  const double self_locking = 0.95 * std::sin(cone.cone_half_angle_deg * M_PI / 180.0) / cone.cone_friction;
  sim::TruthFactors f;
  for (Factor m : kTable51)
    f.*m = factor(m == &sim::TruthFactors::cone_friction ? std::max(low, std::min(high, self_locking)) : high);
  return f;
}

std::vector<TuningCase> BuildTuningCases(const config::Config& base, const CaseResolver& resolve,
                                         const std::vector<std::string>& extra_sets) {
  const auto& tune = base.tune;
  std::vector<TuningCase> cases;
  for (const auto& name : tune.scenarios) cases.push_back({name, resolve(name, extra_sets)});
  const config::Config nominal = resolve(std::nullopt, extra_sets);
  for (int k = 0; k < tune.monte_carlo_draws; ++k) {
    TuningCase c{"monte_carlo_" + std::to_string(k + 1), nominal, true};
    const auto drawn =
        DrawTruthFactors(base.seed, k, tune.monte_carlo_factor_low, tune.monte_carlo_factor_high, nominal.plant);
    for (Factor m : kTable51) c.config.scenario.truth.factors.*m *= drawn.*m;
    c.config.scenario.name = c.name;
    c.config.scenario.description = "Monte Carlo draw " + std::to_string(k + 1) + " of the table 5.1 parameters";
    cases.push_back(std::move(c));
  }
  return cases;
}

}  // namespace dctsync::optimize
