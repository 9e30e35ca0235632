#pragma once
// Physical parameters of the synchronizer plant (thesis chapter 2), SI, with documented defaults.
//
// This file is the one place where every default is chosen. Each value names its source: the
// thesis (Gustavsson 2009, LITH-ISY-EX--09/4191--SE), a derivation from its table 4.5 and
// figures (see docs/reference.md), or a plausible-range estimate (erratum 8, docs/model.md: the
// thesis leaves most plant parameters out; these were chosen so that the published figures are
// reproduced, and `dctsync reproduce` measures how well).

#include <cstddef>
#include <vector>

#include "sim/config/fields.hpp"

namespace dctsync::sim {

using config::Rule;

/// Two hydraulic lines with valve lag and actuator delay (section 2.1.1, eqs. 2.1–2.2).
struct HydraulicsParams {
  // T_ad. Derived: table 4.5 gives L = T_ad + T_cd = 2 T_d = 9.62 ms; with T_cd = T_s = 3.125 ms
  // this is 6.5 ms.
  double delay_s = 6.5e-3;
  // a_h. Thesis: below the sample time (5.5). Chosen with the masses so that the discrete loop's
  // largest stable gains land on fig. 4.6 (PID ≈ 3.1e4) and 4.3.1 (PD ≈ 3.5e4).
  double valve_time_constant_s = 1.5e-3;
  // p_max. Typical gear-actuator line pressure 10–20 bar (docs/reference.md); 15 bar leaves the
  // chosen f_max unsaturated on both sides (erratum 7).
  double max_pressure_Pa = 15.0e5;
  // A_1: piston of Ø20 mm (docs/reference.md typical 15–25 mm).
  double area_1_m2 = 3.1416e-4;
  // A_2 < A_1 (fig. 2.3): the same piston minus a Ø10 mm rod.
  double area_2_m2 = 2.3562e-4;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("delay_s", s.delay_s, Rule::NonNegative(), "s");
    v.Number("valve_time_constant_s", s.valve_time_constant_s, Rule::Positive(), "s");
    v.Number("max_pressure_Pa", s.max_pressure_Pa, Rule::Positive(), "Pa");
    v.Number("area_1_m2", s.area_1_m2, Rule::Positive(), "m2");
    v.Number("area_2_m2", s.area_2_m2, Rule::Positive(), "m2");
  }
};

/// Piston and fork as one mass with viscous, static and Coulomb friction (section 2.1.2).
struct ForkParams {
  // m_f: docs/reference.md range 0.3–1.0 kg for fork + piston. With m_s = 0.25 kg, a_h = 1.5 ms and
  // k_fs = 1e6 N/m the discrete loop of 4.3.1 has k_max = 3.01e4 (PID) and 3.49e4 (PD),
  // against the thesis' 3.1e4 (fig. 4.6) and 3.5e4.
  double mass_kg = 0.30;
  // μ_a,vf: table 4.5 gives b = 1/(μ_a,vf + μ_s,df) = 3.33e-3 m/(N s), so the two add to 300;
  // the thesis says μ_s,df is the smaller one (2.2.1).
  double viscous_friction_N_s_per_m = 200.0;
  // f_a,static: uncertain (2.1.2); small against the forces used, f_coulomb < f_static.
  double static_friction_N = 8.0;
  // f_a,coulomb.
  double coulomb_friction_N = 5.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("mass_kg", s.mass_kg, Rule::Positive(), "kg");
    v.Number("viscous_friction_N_s_per_m", s.viscous_friction_N_s_per_m, Rule::NonNegative(), "N s/m");
    v.Number("static_friction_N", s.static_friction_N, Rule::NonNegative(), "N");
    v.Number("coulomb_friction_N", s.coulomb_friction_N, Rule::NonNegative(), "N");
  }
  void Check(const config::Checker& c) const {
    c.Require(coulomb_friction_N <= static_friction_N, "coulomb_friction_N", coulomb_friction_N, "N",
              "must be <= static_friction_N (" + config::FormatNumber(static_friction_N) + " N)");
  }
};

/// Fork–sleeve spring and damper (eq. 2.5): k_fs = f_app/x_fork, c_fs = 1e-3·k_fs.
struct CouplingParams {
  // k_fs: estimate, 150 N of synchronization force displaces the fork 0.15 mm against the
  // sleeve (fig. 2.4). The thesis' fork stays close to its sleeve: at the end stop l_f ≈ l_s
  // (fig. 5.3), and only the softer springs of 5.5 (k_fs × 0.61…0.80) leave a gap large enough to
  // spoil the detent estimate, which reads the fork but acts on the sleeve. With 1e5 N/m the fork
  // sat 1.5 mm ahead of the blocked sleeve, the detent estimate was 30 N off during every
  // synchronization, so compensating the true profile, none or a wrong one gave the same sync
  // times (5.4: ≈80 ms apart) and the prediction of 5.6 had nothing to improve.
  double stiffness_N_per_m = 1.0e6;
  // c_fs = 1e-3 s · k_fs, as section 2.1.2 approximates it.
  double damping_N_s_per_m = 1.0e3;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("stiffness_N_per_m", s.stiffness_N_per_m, Rule::Positive(), "N/m");
    v.Number("damping_N_s_per_m", s.damping_N_s_per_m, Rule::NonNegative(), "N s/m");
  }
};

/// Fork position sensor y_1 and the shaft speed sensors y_2, y_3.
struct SensorParams {
  // L_b (eq. 2.7): 0 nominally; 0.2 mm in the parameter-variation cases (5.5).
  double backlash_m = 0.0;
  // Position quantisation; the thesis takes it from [6] without a number: 0.01 mm assumed.
  double resolution_m = 1.0e-5;
  // Standard deviation of white measurement noise (seeded); 0 = none.
  double position_noise_m = 0.0;
  double speed_noise_rad_per_s = 0.0;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("backlash_m", s.backlash_m, Rule::NonNegative(), "m");
    v.Number("resolution_m", s.resolution_m, Rule::NonNegative(), "m");
    v.Number("position_noise_m", s.position_noise_m, Rule::NonNegative(), "m");
    v.Number("speed_noise_rad_per_s", s.speed_noise_rad_per_s, Rule::NonNegative(), "rad/s");
  }
};

/// Most points of the detent table (a measured profile at 1 µm over 10 mm).
inline constexpr std::size_t kMaxDetentPoints = 10000;

/// Detent force as a function of sleeve position (eq. 2.10), linear between table points.
struct DetentTable {
  // Shape of fig. 2.8 as the thesis describes it (2.2.1, 5.1, fig. 5.3): pulls towards neutral
  // right after neutral (steep), about constant to 3.5 mm where it is smallest, rises through
  // zero at 4.5 mm, pushes towards the end stop (counteracting when disengaging) beyond 4.5 mm.
  // The push is a 120 N plateau from 5.5 mm to the end stop (docs/reference.md range 30–150 N): 5.1
  // says the detent accelerates the sleeve "the last interval towards the end stop" to ≈0.4 m/s.
  // The compensation reads the detent T_ad + T_cd late, so on the rise from 4.5 to 5.5 mm it
  // lags the push, and the sleeve leaves the rise fast; fork and sleeve then follow the plateau's
  // residual within m/(μ_a,vf + μ_s,df) ≈ 2 ms. End-stop speeds of the normal case (positive /
  // negative gear): plateau 100 N 0.23 / 0.39 m/s, 110 N 0.26 / 0.43, 120 N 0.30 / 0.46, 130 N
  // 0.34 / 0.50; the earlier table rising 50 → 100 N over 5.5–8 mm gave 0.18 / 0.25 once the
  // coupling was stiffened (k_fs) and the fork no longer lagged its sleeve by a millimetre.
  // Antisymmetric: F(−l) = −F(l).
  std::vector<double> positions_m = {-8.0e-3, -5.5e-3, -4.5e-3, -3.5e-3, -3.0e-3, -0.8e-3, -0.3e-3, 0.0,
                                     0.3e-3,  0.8e-3,  3.0e-3,  3.5e-3,  4.5e-3,  5.5e-3,  8.0e-3};
  std::vector<double> forces_N = {-120.0, -120.0, 0.0, 40.0, 30.0, 30.0, 40.0, 0.0,
                                  -40.0,  -30.0,  -30.0, -40.0, 0.0, 120.0, 120.0};

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Numbers("positions_m", s.positions_m, Rule::Any().AtMostElements(kMaxDetentPoints), "m");
    v.Numbers("forces_N", s.forces_N, Rule::Any().AtMostElements(kMaxDetentPoints), "N");
  }
  void Check(const config::Checker& c) const;
  /// Returns the detent force at sleeve position `position_m` (linear interpolation, held flat outside).
  double ForceAt(double position_m) const;
  /// Returns ForceAt(position_m) given `upper`, the number of table positions ≤ position_m.
  double ForceAt(double position_m, std::size_t upper) const;
};

/// The dog teeth of sleeve and gear wheel as geometry (sim/plant/dog_teeth.hpp): N teeth on the
/// pitch radius r, pitch p = 2πr/N; each tooth end is a roof of two chamfers at α from the axial
/// direction with a tip land between them, and the sleeve tooth fits the gear gap with the
/// circumferential backlash c. The roof's circumferential extent per flank is (p − c − f)/2, so its
/// axial length is h = (p − c − f)/(2·tan α), and the tooth tips stand at l_dogg,end − h.
/// The thesis gives no tooth geometry (2.2.1 only the zone 3.5–5 mm); the defaults are estimates
/// (docs/reference.md, "dog teeth as the field models them"), chosen so that the roof spans the
/// thesis' zone with a passenger-car tooth count, and all of them are uncertain.
struct DogTeethParams {
  // N: 36 teeth, the middle of the 25–45 of passenger-car synchronizers (Modelica TDL: 27 at 28 mm).
  int tooth_count = 36;
  // r: pitch radius of the dog teeth, of the order of the cone radius (35 mm); range 28–45 mm.
  double pitch_radius_m = 0.04;
  // α from the axial direction: 65° makes the roof 1.51 mm long at N = 36, r = 40 mm, c = 0.2 mm,
  // f = 0.3 mm, so the tips stand at 3.49 mm, the thesis' dogging start (range 55–70°).
  double chamfer_angle_from_axial_deg = 65.0;
  // c: circumferential backlash of the sleeve tooth in the gear gap (range 0.05–0.5 mm).
  double backlash_m = 0.2e-3;
  // f: circumferential width of the tip land between a tooth's two chamfers (sleeve and gear tooth
  // together): a sharp roof wears to a land of a few tenths of a millimetre.
  double tip_flat_m = 0.3e-3;
  // μ_c: friction of the chamfer faces in oil, steel on steel (range 0–0.15).
  double chamfer_friction = 0.08;
  // e_n: normal restitution of a tooth impact: hardened steel through an oil film (estimate, below
  // the end stop's ≈ 0.5: the squeeze film of the chamfer faces damps the rebound).
  double restitution = 0.3;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Integer("tooth_count", s.tooth_count, Rule::Between(2, 400));
    v.Number("pitch_radius_m", s.pitch_radius_m, Rule::Positive(), "m");
    v.Number("chamfer_angle_from_axial_deg", s.chamfer_angle_from_axial_deg, Rule::Open(0.0, 90.0), "deg");
    v.Number("backlash_m", s.backlash_m, Rule::NonNegative(), "m");
    v.Number("tip_flat_m", s.tip_flat_m, Rule::NonNegative(), "m");
    v.Number("chamfer_friction", s.chamfer_friction, Rule::Between(0.0, 1.0));
    v.Number("restitution", s.restitution, Rule::Between(0.0, 1.0));
  }
  void Check(const config::Checker& c) const;
  /// Returns the pitch p = 2πr/N in m.
  double pitch_m() const { return 2.0 * M_PI * pitch_radius_m / tooth_count; }
  /// Returns the circumferential extent (p − c − f)/2 of one chamfer in m.
  double chamfer_width_m() const { return 0.5 * (pitch_m() - backlash_m - tip_flat_m); }
  /// Returns the roof's axial length h = (p − c − f)/(2·tan α) in m.
  double roof_length_m() const { return chamfer_width_m() / std::tan(chamfer_angle_from_axial_deg * M_PI / 180.0); }
};

/// Synchronizer sleeve: mass, friction, geometry, end stops (section 2.2.1).
struct SleeveParams {
  // m_s: estimate, docs/reference.md range 0.2–0.5 kg.
  double mass_kg = 0.25;
  // μ_s,df: smaller than μ_a,vf (2.2.1); sum 300 N s/m from table 4.5.
  double dynamic_friction_N_s_per_m = 100.0;
  // l_synch = 3 mm (fig. 5.1).
  double sync_position_m = 3.0e-3;
  // l_dogg,end = 5 mm (fig. 5.1): the full depth of the tooth roofs, where the sleeve teeth enter
  // the gear gaps; the tips stand one roof length before it (DogTeethParams).
  double dogging_end_m = 5.0e-3;
  // End stop just beyond the detent's counteracting zone (4.5–7.5 mm, fig. 5.3).
  double end_stop_m = 8.0e-3;
  // One-sided end-stop contact (never pulls): docs/reference.md ranges 1e6–1e9 N/m, 1e3–1e5 N s/m.
  // The plant resolves the impact of the sleeve on this spring–damper in closed form (its
  // duration, ≈0.15 ms, is far below every other time scale): the contact parameters give the
  // coefficient of restitution (≈0.5 here) and the peak penetration per m/s of impact speed.
  double end_stop_stiffness_N_per_m = 1.0e8;
  double end_stop_damping_N_s_per_m = 2.0e3;
  // Thesis' plant (5.2): no blocking force if |slip| < 20 rad/s when the sleeve arrives.
  double min_blocking_slip_rad_per_s = 20.0;
  DetentTable detent;
  DogTeethParams dog_teeth;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("mass_kg", s.mass_kg, Rule::Positive(), "kg");
    v.Number("dynamic_friction_N_s_per_m", s.dynamic_friction_N_s_per_m, Rule::NonNegative(), "N s/m");
    v.Number("sync_position_m", s.sync_position_m, Rule::Positive(), "m");
    v.Number("dogging_end_m", s.dogging_end_m, Rule::Positive(), "m");
    v.Number("end_stop_m", s.end_stop_m, Rule::Positive(), "m");
    v.Number("end_stop_stiffness_N_per_m", s.end_stop_stiffness_N_per_m, Rule::Positive(), "N/m");
    v.Number("end_stop_damping_N_s_per_m", s.end_stop_damping_N_s_per_m, Rule::NonNegative(), "N s/m");
    v.Number("min_blocking_slip_rad_per_s", s.min_blocking_slip_rad_per_s, Rule::NonNegative(), "rad/s");
    v.Group("detent", s.detent);
    v.Group("dog_teeth", s.dog_teeth);
  }
  void Check(const config::Checker& c) const;
  /// Returns the axial position of the dog-tooth tips l_dogg,end − h in m (the thesis' l_dogg,start).
  double tooth_tip_m() const { return dogging_end_m - dog_teeth.roof_length_m(); }
};

/// Cone synchronizer (section 2.2.2, eq. 2.15).
struct SynchronizerParams {
  // μ_cone in oil: docs/reference.md range 0.05–0.12. 0.09 with r_m = 35 mm gives
  // μ r_m/sin θ = 0.028 N m per N of synchronization force, so the warm drag (≈0.5 N m at
  // 300 rad/s, 60 °C) is worth ≈18 N, well below f_end = 35 N: with 0.06 and 25 mm it was worth
  // ≈37 N, the drag compensation cancelled the force at the end of synchronization, the sleeve
  // was released at 16–20 rad/s slip and the positive gear of 5.1 never engaged. Upper end kept
  // below 0.107: table 5.1's factor 1.19 must keep μ/sin θ < 1 (no self-locking, 2.2.2).
  double cone_friction = 0.09;
  // r_m: docs/reference.md range 0.022–0.04 m (see cone_friction).
  double cone_mean_radius_m = 0.035;
  // θ_cone: synchronizer literature 6–7°.
  double cone_half_angle_deg = 6.5;
  // n_r = 1 in all of chapter 5.
  int friction_surfaces = 1;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("cone_friction", s.cone_friction, Rule::Positive());
    v.Number("cone_mean_radius_m", s.cone_mean_radius_m, Rule::Positive(), "m");
    v.Number("cone_half_angle_deg", s.cone_half_angle_deg, Rule::Above(0.0, 90.0), "deg");
    v.Integer("friction_surfaces", s.friction_surfaces, Rule::Between(1, 3));
  }
  void Check(const config::Checker& c) const;
};

/// The drag law at one oil temperature: M = −tanh(ω/ω_s)·(m_0' + c_1'·|ω| + c_2'·|ω|^1.5).
struct DragCoefficients {
  double static_N_m = 0.0;            // m_0·r^0.5
  double viscous_N_m_s = 0.0;         // c_1·r
  double churning = 0.0;              // c_2·r^0.25, N m per (rad/s)^1.5
  double smoothing_speed_rad_per_s = 1.0;

  /// Returns the drag torque in N m at input-shaft speed `speed_rad_per_s`.
  double TorqueAt(double speed_rad_per_s) const;
};

/// Input-shaft drag truth model: oil viscosity (Walther law) × speed terms plus a static part.
///
/// M_drag = −sign(ω)·[m_0·r^0.5 + c_1·r·|ω| + c_2·r^0.25·|ω|^1.5], r = ν(τ)/ν(40 °C), with
/// log10 log10(ν + 0.7) = A − B·log10(T/K) fitted to ν(40 °C), ν(100 °C). The thesis' plant used
/// a script of [7] for an ordinary manual transmission; this form (viscous Couette term, a
/// churning term and a static part) is nonlinear in ω and τ, as that script's output is, and is
/// larger than the speed-dependent part at the speeds of chapter 5 (fig. 4.3). Magnitudes:
/// ≈0.5 N m at 300 rad/s and 60 °C, ≈1.4 N m at 200 rad/s and 10 °C (docs/reference.md ranges).
struct DragParams {
  double viscosity_40C_mm2_per_s = 34.5;   // an ATF data sheet (docs/reference.md)
  double viscosity_100C_mm2_per_s = 7.4;   // the same ATF
  double static_torque_N_m = 0.4;          // m_0 at 40 °C
  double viscous_coefficient_N_m_s = 0.8e-3;  // c_1 at 40 °C, N m per rad/s
  double churning_coefficient = 1.5e-5;    // c_2 at 40 °C, N m per (rad/s)^1.5
  double smoothing_speed_rad_per_s = 1.0;  // sign(ω) smoothed as tanh(ω/this) near standstill

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("viscosity_40C_mm2_per_s", s.viscosity_40C_mm2_per_s, Rule::Positive(), "mm2/s");
    v.Number("viscosity_100C_mm2_per_s", s.viscosity_100C_mm2_per_s, Rule::Positive(), "mm2/s");
    v.Number("static_torque_N_m", s.static_torque_N_m, Rule::NonNegative(), "N m");
    v.Number("viscous_coefficient_N_m_s", s.viscous_coefficient_N_m_s, Rule::NonNegative(), "N m s");
    v.Number("churning_coefficient", s.churning_coefficient, Rule::NonNegative(), "N m s^1.5");
    v.Number("smoothing_speed_rad_per_s", s.smoothing_speed_rad_per_s, Rule::Positive(), "rad/s");
  }
  void Check(const config::Checker& c) const {
    c.Require(viscosity_100C_mm2_per_s < viscosity_40C_mm2_per_s, "viscosity_100C_mm2_per_s",
              viscosity_100C_mm2_per_s, "mm2/s", "must be < viscosity_40C_mm2_per_s (oil thins when hot)");
  }
  /// Returns the kinematic viscosity in mm²/s at oil temperature `temperature_C` (Walther law).
  double ViscosityAt(double temperature_C) const;
  /// Returns the drag law at oil temperature `temperature_C` (viscosity ratio folded into the coefficients).
  DragCoefficients CoefficientsAt(double temperature_C) const;
  /// Returns the drag torque in N m on the input shaft at speed `speed_rad_per_s` and `temperature_C`.
  double TorqueAt(double speed_rad_per_s, double temperature_C) const;
  /// Compares every field exactly (the key of the memoised drag fit).
  bool operator==(const DragParams&) const = default;
};

/// Input and output shafts (section 2.3).
struct ShaftParams {
  // J_i: docs/reference.md range 0.001–0.004 kg m² (DCT sub-shaft); with the cone parameters it
  // gives the 5.1 synchronization times.
  double input_inertia_kg_m2 = 3.0e-3;
  // i_p, i_n: the positive gear is the lower one; with ω_o = 100 rad/s the slip to the
  // negative gear is 125 rad/s once the positive gear is engaged (chapter 5).
  double gear_ratio_positive = 2.0;
  double gear_ratio_negative = 0.75;
  DragParams drag;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Number("input_inertia_kg_m2", s.input_inertia_kg_m2, Rule::Positive(), "kg m2");
    v.Number("gear_ratio_positive", s.gear_ratio_positive, Rule::Positive());
    v.Number("gear_ratio_negative", s.gear_ratio_negative, Rule::Positive());
    v.Group("drag", s.drag);
  }
};

/// The whole plant of chapter 2.
struct PlantParams {
  HydraulicsParams hydraulics;
  ForkParams fork;
  CouplingParams coupling;
  SensorParams sensor;
  SleeveParams sleeve;
  SynchronizerParams synchronizer;
  ShaftParams shafts;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Group("hydraulics", s.hydraulics);
    v.Group("fork", s.fork);
    v.Group("coupling", s.coupling);
    v.Group("sensor", s.sensor);
    v.Group("sleeve", s.sleeve);
    v.Group("synchronizer", s.synchronizer);
    v.Group("shafts", s.shafts);
  }
  void Check(const config::Checker& c) const;
};

}  // namespace dctsync::sim
