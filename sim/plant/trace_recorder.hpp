#pragma once
// Records plant trajectories as rows at a fixed interval, with the trace.csv columns of
// docs/formats.md that the plant knows. Rows between integration steps come from Plant::Within, the
// step repeated to the row's time (steps never straddle an event, so no discontinuity is smeared;
// long held steps keep their closed forms). A closed loop adds its own columns (state,
// gear_request, controller_force_N, ...) as "extra" columns: it names them at construction and
// sets their held values with SetExtra before each Advance.

#include <cstddef>
#include <string>
#include <vector>

#include "sim/plant/plant.hpp"

namespace dctsync::sim::plant {

/// A PlantRecorder that keeps a table of rows.
class TraceRecorder : public PlantRecorder {
 public:
  /// Records a row every `interval_s` seconds (> 0) with columns t_s, `extra_columns`, then the
  /// plant's; throws std::invalid_argument for a non-positive interval.
  explicit TraceRecorder(double interval_s, std::vector<std::string> extra_columns = {});

  /// Sets the value extra column `index` holds from now on; throws std::out_of_range for a bad index.
  void SetExtra(std::size_t index, double value);
  /// Chooses which gear's slip `slip_rad_per_s` shows while the sleeve is at neutral (+1 or −1).
  void SetNeutralSide(int side) { neutral_side_ = side >= 0 ? 1 : -1; }
  /// Records a row for `state` now if its time is due (call once at the start of a run).
  void Record(const Plant& plant, const PlantState& state);
  /// Records the rows due within the step (interpolated).
  void OnStep(const Plant& plant, const Kinematics& before, const PlantState& after) override;

  /// Returns the column names.
  const std::vector<std::string>& columns() const { return columns_; }
  /// Returns the number of rows recorded.
  std::size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  /// Returns the value in `row` of the column named `column`; throws std::out_of_range if unknown.
  double Value(std::size_t row, const std::string& column) const;
  /// Returns the whole table as CSV text with a header row.
  std::string ToCsv() const;

 private:
  void Append(const Plant& plant, const PlantState& state, const Kinematics& x);

  double interval_s_;
  std::vector<double> extras_;
  std::vector<std::string> columns_;
  std::vector<double> values_;
  std::size_t next_index_ = 0;
  int neutral_side_ = 1;
};

}  // namespace dctsync::sim::plant
