#pragma once
// gain_table.json, gain_table.csv and gain_table.md of `dctsync tune`: per operating point the
// transport PID gains per state, the seven manual-controller parameters and the state machine's
// post-release motion, baseline beside tuned.

#include <string>

#include "optimize/tuning/tune_run.hpp"
#include "sim/config/config.hpp"

namespace dctsync::reports {

/// Returns gain_table.json: envelope of `base` and "points", each with sample_time_s,
/// oil_temperature_C, status, objective, "transport" {state: baseline, tuned gains, margins} and
/// "sync" and "state_machine" {parameter: unit, baseline, tuned}, read from each point's baseline and
/// tuned configuration.
config::Json GainTableJson(const optimize::TuneResult& result, const config::Config& base);

/// Returns gain_table.csv: one row per operating point (the gain schedule) with sample_time_s,
/// oil_temperature_C, status, objective_baseline, objective_tuned, then <block>.<parameter>.baseline
/// and .tuned for every transport gain, manual-controller and state-machine parameter; empty cells for
/// non-finite values.
std::string GainTableCsv(const optimize::TuneResult& result);

/// Returns gain_table.md: per operating point the PID table, the manual-parameter table with
/// change in per cent, the objective and the loop margins, with units.
std::string GainTableMarkdown(const optimize::TuneResult& result);

}  // namespace dctsync::reports
