#include "sim/plant/trace_recorder.hpp"

#include <algorithm>
#include <stdexcept>

#include "sim/config/format.hpp"

namespace dctsync::sim::plant {

namespace {
// The plant's own columns, after t_s and the extra columns.
const char* const kPlantColumns[] = {
    "fork_position_m",   "measured_position_m",     "fork_velocity_m_per_s",   "sleeve_position_m",
    "sleeve_velocity_m_per_s", "p1_Pa",             "p2_Pa",                   "p1_req_Pa",
    "p2_req_Pa",         "actuator_force_N",        "coupling_force_N",        "fork_friction_N",
    "sync_force_N",      "detent_force_N",          "dogging_force_N",         "end_stop_force_N",
    "input_speed_rad_per_s", "slip_rad_per_s",      "slip_positive_rad_per_s", "slip_negative_rad_per_s",
    "sync_torque_Nm",    "dogging_torque_Nm",       "drag_torque_Nm",          "impact_impulse_N_m_s",
    "sleeve_mode",       "locked_gear",             "tooth_offset_positive_m", "tooth_offset_negative_m",
    "tooth_contact_force_positive_N", "tooth_contact_force_negative_N"};
}  // namespace

TraceRecorder::TraceRecorder(double interval_s, std::vector<std::string> extra_columns)
    : interval_s_(interval_s), extras_(extra_columns.size(), 0.0) {
  if (!(interval_s > 0.0)) throw std::invalid_argument("TraceRecorder: the interval must be > 0 s");
  columns_.push_back("t_s");
  for (auto& name : extra_columns) columns_.push_back(std::move(name));
  for (const char* name : kPlantColumns) columns_.emplace_back(name);
}

void TraceRecorder::SetExtra(std::size_t index, double value) { extras_.at(index) = value; }

void TraceRecorder::Record(const Plant& plant, const PlantState& state) {
  if (next_index_ * interval_s_ > state.x.t_s) return;
  Append(plant, state, state.x);
  next_index_ = static_cast<std::size_t>(state.x.t_s / interval_s_) + 1;
}

void TraceRecorder::OnStep(const Plant& plant, const Kinematics& before, const PlantState& after) {
  for (double t = next_index_ * interval_s_; t <= after.x.t_s; t = ++next_index_ * interval_s_) {
    Kinematics x = t >= after.x.t_s ? after.x : plant.Within(before, after, std::max(t, before.t_s));
    x.t_s = t;
    Append(plant, after, x);
  }
}

void TraceRecorder::Append(const Plant& plant, const PlantState& state, const Kinematics& x) {
  const PlantSignals f = plant.Signals(state.mode, x);
  const double y1 = plant.Measure(x, nullptr).y1_fork_position_m;
  const int side = x.sleeve_position_m > 0.0 ? 1 : x.sleeve_position_m < 0.0 ? -1 : neutral_side_;
  // The teeth's axial force on the sleeve on the side it touches (0 on the other).
  const bool touching = state.mode.sleeve == SleeveMode::kOnFlank || state.mode.sleeve == SleeveMode::kOnTip;
  const double contact_N = touching ? std::abs(f.dogging_force_N) : 0.0;
  values_.push_back(x.t_s);
  values_.insert(values_.end(), extras_.begin(), extras_.end());
  const double plant_values[] = {x.fork_position_m,
                                 y1,
                                 x.fork_velocity_m_per_s,
                                 x.sleeve_position_m,
                                 x.sleeve_velocity_m_per_s,
                                 x.p1_Pa,
                                 x.p2_Pa,
                                 state.p1_request_Pa,
                                 state.p2_request_Pa,
                                 f.actuator_force_N,
                                 f.coupling_force_N,
                                 f.fork_friction_N,
                                 f.sync_force_N,
                                 f.detent_force_N,
                                 f.dogging_force_N,
                                 f.end_stop_force_N,
                                 x.input_speed_rad_per_s,
                                 side > 0 ? f.slip_positive_rad_per_s : f.slip_negative_rad_per_s,
                                 f.slip_positive_rad_per_s,
                                 f.slip_negative_rad_per_s,
                                 f.sync_torque_Nm,
                                 f.dogging_torque_Nm,
                                 f.drag_torque_Nm,
                                 state.impact_impulse_N_m_s,
                                 static_cast<double>(state.mode.sleeve),
                                 static_cast<double>(static_cast<int>(state.mode.locked_gear)),
                                 plant.ToothOffset(state, x, 1),
                                 plant.ToothOffset(state, x, -1),
                                 touching && state.mode.side > 0 ? contact_N : 0.0,
                                 touching && state.mode.side < 0 ? contact_N : 0.0};
  static_assert(std::size(plant_values) == std::size(kPlantColumns));
  values_.insert(values_.end(), std::begin(plant_values), std::end(plant_values));
}

double TraceRecorder::Value(std::size_t row, const std::string& column) const {
  const auto it = std::find(columns_.begin(), columns_.end(), column);
  if (it == columns_.end()) throw std::out_of_range("TraceRecorder: no column '" + column + "'");
  return values_.at(row * columns_.size() + static_cast<std::size_t>(it - columns_.begin()));
}

std::string TraceRecorder::ToCsv() const {
  std::string out;
  for (std::size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + columns_[c];
  out += "\n";
  for (std::size_t i = 0; i < values_.size(); ++i) {
    out += config::ShortestNumber(values_[i]);
    out += (i + 1) % columns_.size() == 0 ? "\n" : ",";
  }
  return out;
}

}  // namespace dctsync::sim::plant
