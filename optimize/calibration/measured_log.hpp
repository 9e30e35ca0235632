#pragma once
// A measured log: a CSV file with a header row, read through an experiment's column map and units.
//
// Handled as docs/calibrate.md states: rows may be unevenly spaced (time must increase strictly);
// an empty cell or NaN/NA is a missing sample (a missing request holds the previous one, a
// missing measurement is left out of the fit); quantisation is the experiment's `resolution`,
// whose step²/12 joins the noise variance. Every malformed input throws config::InputError
// naming the file, the line, the column and the rule.

#include <array>
#include <string>
#include <vector>

#include "sim/params/calibrate_params.hpp"

namespace dctsync::optimize::calibration {

/// The signals of one log in SI, one value per row (NaN where missing).
struct MeasuredLog {
  std::string file;
  std::vector<double> t_s;
  std::array<std::vector<double>, sim::kLogSignals.size()> signals;  // empty: not in the log
  std::array<std::string, sim::kLogSignals.size()> columns;          // the CSV column each came from

  /// Returns the values of `signal` (empty when the log does not have it).
  const std::vector<double>& Signal(const std::string& signal) const;
  /// Returns true when the log has `signal`.
  bool Has(const std::string& signal) const { return !Signal(signal).empty(); }
};

/// Parses CSV `text` of `file` for `experiment` (`field` names it in messages, e.g.
/// "calibrate.experiments[0]"); throws config::InputError for an empty file, a missing or
/// misnamed column, a unit that does not parse, a cell that is not a number, a row of the wrong
/// width, a missing or non-increasing time, fewer than two rows, or a span above sim::kMaxDuration_s.
MeasuredLog ParseMeasuredLog(const std::string& text, const std::string& file, const sim::ExperimentParams& experiment,
                             const std::string& field);

/// Reads `experiment.file` (config::ReadInputFile: the input-file size limit) and parses it
/// (ParseMeasuredLog); throws config::InputError when it cannot be read or is too large.
MeasuredLog ReadMeasuredLog(const sim::ExperimentParams& experiment, const std::string& field);

}  // namespace dctsync::optimize::calibration
