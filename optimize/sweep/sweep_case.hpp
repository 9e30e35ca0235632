#pragma once
// One case of a sweep: its configuration per scenario (the base with the axis values set through
// --set, so every rule applies), its analyses, and its rows of results.csv.

#include <cstdint>
#include <string>
#include <vector>

#include "optimize/sweep/sweep_plan.hpp"

namespace dctsync::optimize::sweep {

/// Everything the cases share, resolved and checked before any case runs.
struct SweepSetup {
  config::Config base;                               // resolved without a scenario: sweep section, seed
  std::vector<config::ResolvedConfig> scenario_bases;  // one per sweep.scenarios entry
  SweepPlan plan;
  std::vector<std::vector<double>> nominals;  // [scenario][axis]: the base value (NaN when null)
  std::vector<std::string> columns;  // the results.csv header, fixed before the first case
};

/// The rows of one case (one complete CSV line per scenario) and whether any of them failed.
struct CaseOutput {
  std::string rows;
  int failed_rows = 0;
};

/// Resolves the base of every sweep scenario from `request` (its scenario_name must be empty) and
/// checks the sweep; throws config::InputError for any bad input (an unknown scenario included).
SweepSetup PrepareSweep(const config::ConfigRequest& request);

/// Returns the results.csv columns: case, scenario, the axis paths, status, the metrics, message.
/// Closed-loop metrics are every field of a metrics.json engagement as `<gear>.<field>` (a
/// gear's second request in a run `<gear>_2.<field>`, and so on; booleans 1/0), taken from the
/// metrics of a run that did not happen, so new metrics appear without changes here; margins are
/// `<state>.gain_margin_dB`, `.phase_margin_deg`, `.delay_margin_s`, `.k_max`, `.stable`.
std::vector<std::string> SweepColumns(const config::Config& base, const std::vector<config::ResolvedConfig>& scenario_bases,
                                      const SweepPlan& plan);

/// Runs case `case_index` of every scenario; never throws for a bad combination of values or a
/// numerical outcome (those are rows with their status: invalid_config, diverged, stalled,
/// wall_clock_limit, not_engaged, unstable_loop, analysis_error).
CaseOutput RunSweepCase(const SweepSetup& setup, std::size_t case_index);

/// Returns `value` for a CSV cell: the shortest form that round-trips, empty when not finite.
std::string CsvNumber(double value);

}  // namespace dctsync::optimize::sweep
