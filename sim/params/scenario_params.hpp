#pragma once
// A simulated case: gear-request schedule, operating point, duration, and the plant's truth
// where it differs from what the controller believes (chapter 5).

#include <optional>
#include <string>
#include <vector>

#include "sim/config/fields.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// Gear the driver (or shift strategy) requests.
enum class Gear { kNeutral = 0, kPositive = 1, kNegative = -1 };

inline const config::Choices<Gear>& GearChoices() {
  static const config::Choices<Gear> choices = {
      {"neutral", Gear::kNeutral}, {"positive", Gear::kPositive}, {"negative", Gear::kNegative}};
  return choices;
}

/// One change of the gear request.
struct GearRequest {
  double time_s = 0.0;
  Gear gear = Gear::kNeutral;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("time_s", s.time_s, Rule::NonNegative(), "s");
    v.Choice("gear", s.gear, GearChoices());
  }
};

/// Most points of a pressure profile (a 1 kHz log of 100 s).
inline constexpr std::size_t kMaxProfilePoints = 100000;

/// Pressure requests for open-loop runs, held between points (docs/commands/simulate.md).
struct PressureProfile {
  std::vector<double> t_s = {0.0, 0.05, 0.25};
  std::vector<double> p1_req_Pa = {0.0, 8.0e5, 0.0};
  std::vector<double> p2_req_Pa = {0.0, 1.0e5, 0.0};

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Numbers("t_s", s.t_s, Rule::NonNegative().AtMostElements(kMaxProfilePoints), "s");
    v.Numbers("p1_req_Pa", s.p1_req_Pa, Rule::NonNegative().AtMostElements(kMaxProfilePoints), "Pa");
    v.Numbers("p2_req_Pa", s.p2_req_Pa, Rule::NonNegative().AtMostElements(kMaxProfilePoints), "Pa");
  }
  void Check(const config::Checker& c) const;
};

/// Multiplicative factors on the plant's truth, the controller's beliefs unchanged: table 5.1's
/// parameters, and what chapter 6 names uncertain beyond it (docs/model.md, what is
/// uncertain): the detent profile, the input-shaft drag, the masses and J_i.
struct TruthFactors {
  double actuator_delay = 1.0;          // T_ad
  double valve_time_constant = 1.0;     // a_h
  double fork_viscous_friction = 1.0;   // μ_a,vf
  double fork_coulomb_friction = 1.0;   // f_a,coulomb
  double fork_static_friction = 1.0;    // f_a,static
  double coupling_stiffness = 1.0;      // k_fs
  double coupling_damping = 1.0;        // c_fs
  double sleeve_dynamic_friction = 1.0; // μ_s,df
  double cone_friction = 1.0;           // μ_cone
  double fork_mass = 1.0;               // m_f
  double sleeve_mass = 1.0;             // m_s
  double input_inertia = 1.0;           // J_i
  double detent_force = 1.0;            // every force of the true detent table
  double detent_position = 1.0;         // every breakpoint position of the true detent table
  double drag = 1.0;                    // the drag law's static, viscous and churning coefficients
  // ν(100 °C) of the true oil with ν(40 °C) kept: moves the drag's temperature law (Walther slope).
  double drag_viscosity_100C = 1.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("actuator_delay", s.actuator_delay, Rule::Positive());
    v.Number("valve_time_constant", s.valve_time_constant, Rule::Positive());
    v.Number("fork_viscous_friction", s.fork_viscous_friction, Rule::Positive());
    v.Number("fork_coulomb_friction", s.fork_coulomb_friction, Rule::Positive());
    v.Number("fork_static_friction", s.fork_static_friction, Rule::Positive());
    v.Number("coupling_stiffness", s.coupling_stiffness, Rule::Positive());
    v.Number("coupling_damping", s.coupling_damping, Rule::Positive());
    v.Number("sleeve_dynamic_friction", s.sleeve_dynamic_friction, Rule::Positive());
    v.Number("cone_friction", s.cone_friction, Rule::Positive());
    v.Number("fork_mass", s.fork_mass, Rule::Positive());
    v.Number("sleeve_mass", s.sleeve_mass, Rule::Positive());
    v.Number("input_inertia", s.input_inertia, Rule::Positive());
    v.Number("detent_force", s.detent_force, Rule::Positive());
    v.Number("detent_position", s.detent_position, Rule::Positive());
    v.Number("drag", s.drag, Rule::Positive());
    v.Number("drag_viscosity_100C", s.drag_viscosity_100C, Rule::Positive());
  }
};

/// The plant's truth relative to the nominal `plant` section the controller is built from. (The
/// sensor group `plant.sensor` is truth already: the control software never reads it.)
struct TruthParams {
  TruthFactors factors;
  // When set, the plant's real detent profile (the controller keeps compensating with its own);
  // factors.detent_force and detent_position scale it.
  std::optional<DetentTable> detent;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Group("factors", s.factors);
    v.Optional("detent", s.detent);
  }
  /// Returns `nominal` with the true detent table and every factor applied: the plant as it really is.
  PlantParams ApplyTo(const PlantParams& nominal) const;
};

/// Checks the true plant (`truth` applied to `nominal`) by every rule of the nominal plant; throws
/// config::InputError naming the broken rule on the true value and the sources of the nominal
/// field and of `scenario.truth` (from `sources`).
void CheckTruePlant(const PlantParams& nominal, const TruthParams& truth, const config::SourceMap& sources);

/// Longest simulated time: an engagement takes under a second; an hour is a drag coast-down and more.
inline constexpr double kMaxDuration_s = 3600.0;

/// One simulated case (chapter 5 setup by default: section 5 bullet list).
struct ScenarioParams {
  std::string name = "normal";
  std::string description = "Normal conditions (5.1): 60 °C, positive gear at 0.1 s, negative at 0.7 s";
  double oil_temperature_C = 60.0;
  double output_speed_rad_per_s = 100.0;
  // Slip ω_i − RotSpeedReference to the first requested gear at t = 0; sets ω_i(0).
  double initial_slip_rad_per_s = 300.0;
  // When set, replaces initial_slip_rad_per_s: ω_i(0) is solved so that the slip to the first
  // requested gear is this when the sleeve first reaches the synchronization position (only the
  // drag turns the input shaft until then). Closed loop only.
  std::optional<double> slip_at_sync_start_rad_per_s;
  double duration_s = 1.2;
  // The dog teeth's circumferential offset y₀ at each release, as a fraction f of the pitch
  // (y₀ = (f − ½)·p: 0.5 is a sleeve tooth centred on a gear gap). Unset: drawn uniformly from `seed`,
  // which is what a real engagement sees (the slip over a synchronization turns many pitches).
  std::optional<double> tooth_offset_fraction;
  std::vector<GearRequest> gear_requests = {{0.1, Gear::kPositive}, {0.7, Gear::kNegative}};
  TruthParams truth;
  PressureProfile pressure_profile;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("name", s.name);
    v.Text("description", s.description);
    v.Number("oil_temperature_C", s.oil_temperature_C, Rule::Between(-40.0, 150.0), "degC");
    v.Number("output_speed_rad_per_s", s.output_speed_rad_per_s, Rule::NonNegative(), "rad/s");
    v.Number("initial_slip_rad_per_s", s.initial_slip_rad_per_s, Rule::Any(), "rad/s");
    v.Number("slip_at_sync_start_rad_per_s", s.slip_at_sync_start_rad_per_s, Rule::Any(), "rad/s");
    v.Number("duration_s", s.duration_s, Rule::Above(0.0, kMaxDuration_s), "s");
    v.Number("tooth_offset_fraction", s.tooth_offset_fraction, Rule::Fraction(), "");
    v.List("gear_requests", s.gear_requests);
    v.Group("truth", s.truth);
    v.Group("pressure_profile", s.pressure_profile);
  }
  void Check(const config::Checker& c) const;
};

}  // namespace dctsync::sim
