#pragma once
// A hand-made tune result with known numbers, for the tests of tune.json, the gain tables and tune.html.

#include "optimize/tuning/tune_run.hpp"

namespace dctsync::reports::testing {

/// Returns the base configuration the fixture result was "run" from (oil at 60 °C).
config::Config FixtureBase();

/// Returns one operating point at sample time `T_s` and oil temperature `oil_C`: baseline before_sync
/// K = 1000 N/m, K_i = 52 1/s, K_d = 0.00481 s, f_max = 150 N; tuned K = 1500 N/m, f_max = 200 N,
/// k_s,hi = 25000 N/s; objective 2 → 1.5; the baseline's min gain margin and the engaging loop's
/// gain margin are infinite/absent; a Monte Carlo case drawn from seed 7; five history entries,
/// three line-scan points and two Pareto points; a validation of `normal` (tuned: unclean) and
/// one draw (tuned: not engaged), both regressions, with one figure.
optimize::TunePointResult FixturePoint(double T_s, double oil_C);

/// Returns a result with one point per (T_s, oil) pair, wall_s = 3.5 s, 42 evaluations.
optimize::TuneResult FixtureResult(const std::vector<std::pair<double, double>>& points = {{3.125e-3, 60.0}});

}  // namespace dctsync::reports::testing
