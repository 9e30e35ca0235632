#include "optimize/calibration/measured_log.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "optimize/calibration/signal_units.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"
#include "sim/config/input_limits.hpp"
#include "sim/params/scenario_params.hpp"

namespace dctsync::optimize::calibration {

namespace {

using config::InputError;

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\"");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\"");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool IsMissing(const std::string& cell) {
  return cell.empty() || cell == "NaN" || cell == "nan" || cell == "NAN" || cell == "NA" || cell == "-nan";
}

// The signals a log of `kind` must have besides the fitted ones.
bool Required(const std::string& signal, const sim::ExperimentParams& e) {
  if (signal == "t_s") return true;
  if (e.kind == sim::ExperimentKind::kOpenLoop && (signal == "p1_req_Pa" || signal == "p2_req_Pa")) return true;
  for (const auto& f : e.fit)
    if (f == signal) return true;
  return false;
}

}  // namespace

const std::vector<double>& MeasuredLog::Signal(const std::string& signal) const {
  static const std::vector<double> kNone;
  const int i = sim::LogSignalIndex(signal);
  return i < 0 ? kNone : signals[static_cast<std::size_t>(i)];
}

MeasuredLog ParseMeasuredLog(const std::string& text, const std::string& file, const sim::ExperimentParams& experiment,
                             const std::string& field) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
  }
  while (!lines.empty() && Trim(lines.back()).empty()) lines.pop_back();
  if (lines.empty() || Trim(lines.front()).empty())
    throw InputError(file + ": line 1: the file is empty; a log needs a header row naming its columns and data rows");
  const std::vector<std::string> header = SplitCells(lines.front());
  MeasuredLog log;
  log.file = file;
  const std::size_t n_signals = sim::kLogSignals.size();
  std::vector<int> column_of(n_signals, -1);
  std::vector<UnitConversion> conversion(n_signals);
  for (std::size_t s = 0; s < n_signals; ++s) {
    const std::string signal = sim::kLogSignals[s];
    const std::string& mapped = experiment.columns.value[s];
    const std::string name = mapped.empty() ? signal : mapped;
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) column_of[s] = static_cast<int>(c);
    if (column_of[s] < 0) {
      if (!Required(signal, experiment) && mapped.empty()) continue;
      throw InputError(file + ": line 1 (header): no column '" + name + "' for signal " + signal +
                       (mapped.empty() ? "" : " (" + field + ".columns." + signal + ")") + config::DidYouMean(name, header) +
                       "; the header has: " + lines.front() +
                       (mapped.empty() ? "; map another column onto it with " + field + ".columns." + signal : ""));
    }
    const std::string& unit = experiment.units.value[s];
    const auto parsed = ParseUnit(signal, unit);
    if (!parsed)
      throw InputError(file + ": line 1, column " + std::to_string(column_of[s] + 1) + " ('" + name + "'): " + field +
                       ".units." + signal + " = \"" + unit + "\"; the unit does not parse for " + signal +
                       "; expected one of " + AcceptedUnits(signal));
    conversion[s] = *parsed;
    log.columns[s] = name;
  }
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const std::string line_no = std::to_string(r + 1);
    const std::vector<std::string> cells = SplitCells(lines[r]);
    if (cells.size() != header.size())
      throw InputError(file + ": line " + line_no + ": has " + std::to_string(cells.size()) + " cells but the header has " +
                       std::to_string(header.size()) + " columns; every row must have one cell per column");
    for (std::size_t s = 0; s < n_signals; ++s) {
      if (column_of[s] < 0) continue;
      const std::size_t c = static_cast<std::size_t>(column_of[s]);
      const std::string where = file + ": line " + line_no + ", column " + std::to_string(c + 1) + " ('" + header[c] + "')";
      double value = NAN;
      if (!IsMissing(cells[c])) {
        char* end = nullptr;
        value = std::strtod(cells[c].c_str(), &end);
        if (end == cells[c].c_str() || *end != '\0')
          throw InputError(where + ": '" + cells[c] + "' is not a number; a cell must be a number, or empty or NaN when missing");
        value = conversion[s].factor * value + conversion[s].offset;
      }
      if (s == 0) {
        if (!std::isfinite(value))
          throw InputError(where + ": the time is missing or not finite; every row needs its time");
        if (!log.t_s.empty() && !(value > log.t_s.back()))
          throw InputError(where + ": t = " + config::FormatNumber(value) + " s is not after the previous row's " +
                           config::FormatNumber(log.t_s.back()) + " s; time must increase strictly");
        log.t_s.push_back(value);
      }
      log.signals[s].push_back(value);
    }
  }
  if (log.t_s.size() < 2)
    throw InputError(file + ": line " + std::to_string(lines.size()) + ": has " + std::to_string(log.t_s.size()) +
                     " data rows; a log needs at least 2");
  const double span_s = log.t_s.back() - log.t_s.front();
  if (!(span_s <= sim::kMaxDuration_s))
    throw InputError(file + ": line " + std::to_string(lines.size()) + ": the log spans " + config::FormatNumber(span_s) +
                     " s; must be <= " + config::FormatNumber(sim::kMaxDuration_s) +
                     " s (the limit on a log's duration, as on scenario.duration_s)");
  return log;
}

MeasuredLog ReadMeasuredLog(const sim::ExperimentParams& experiment, const std::string& field) {
  std::string text;
  try {
    text = config::ReadInputFile(experiment.file);
  } catch (const InputError& e) {
    throw InputError(field + ".file = \"" + experiment.file + "\": " + e.what());
  }
  return ParseMeasuredLog(text, experiment.file, experiment, field);
}

}  // namespace dctsync::optimize::calibration
