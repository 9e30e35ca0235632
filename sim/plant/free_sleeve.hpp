#pragma once
// The free sleeve (no blocking, dogging or end-stop contact) on the fork–sleeve spring and damper,
// solved in closed form between detent breakpoints. On one segment of the piecewise-linear detent
// table (F_s,det = F_lo + σ·(l_s − l_lo)) and with the fork mode fixed, eqs. 2.2–2.10 are linear:
//   sliding fork:  m_f·v̇_f = F_0 + F_1·e^(−t/a_h) − F_fs − μ_a,vf·v_f,   F_0 = A_1·r_1 − A_2·r_2 − d·f_coulomb
//   stuck fork:    v_f = 0, l_f fixed
//   sleeve:        m·v̇_s = F_fs − μ_s,df·v_s + F_lo + σ·(l_s − l_lo) + F_e,   F_fs = k_fs·(l_f − l_s) + c_fs·(v_f − v_s)
// (F_1: the part of the piston force still following the valve lag; m the mass moving with the sleeve,
// m_s when free, more on a dog-tooth flank that turns the input shaft with it (DogTeeth); F_e a
// constant force of the caller's, such as the drag's share through a flank). With ż = A·z + b_0 + b_1·e^(−t/a_h),
// A = V·Λ·V⁻¹ once per distinct slope σ, each mode w = V⁻¹z moves as
//   w(t) = e^(λt)·w(0) + t·φ₁(λt)·V⁻¹b_0 + e^(−t/a_h)·t·φ₁((λ + 1/a_h)t)·V⁻¹b_1,  φ₁(x) = (eˣ − 1)/x,
// exact for any step length, also where the rigid mode of a flat segment (λ = 0) makes a constant
// force a drift, and at the valve-lag resonance λ = −1/a_h. The plant takes steps up to the next
// located event or breakpoint instead of the stiff coupling's ≈ 1e-4 s.

#include <array>
#include <complex>
#include <cstddef>
#include <memory>
#include <vector>

#include "sim/params/plant_params.hpp"
#include "sim/plant/segment_index.hpp"

namespace dctsync::sim::plant {

/// The free sleeve and its fork in closed form, segment by segment of the detent table.
class FreeSleeve {
 public:
  /// The fork and sleeve after a step.
  struct Motion {
    double fork_position_m = 0.0;
    double fork_velocity_m_per_s = 0.0;
    double sleeve_position_m = 0.0;
    double sleeve_velocity_m_per_s = 0.0;
  };

  /// Builds the closed forms of every detent segment from validated parameters (`detent`: the true
  /// table) for a sleeve moving with mass `sleeve_mass_kg` and viscous friction `sleeve_friction_N_s_per_m`.
  FreeSleeve(const ForkParams& fork, const CouplingParams& coupling, double sleeve_mass_kg,
             double sleeve_friction_N_s_per_m, const DetentTable& detent, const HydraulicsParams& hydraulics);

  /// Returns the detent segment holding `position_m`: [lower, upper) bounds, ±inf beyond the table.
  std::size_t Segment(double position_m) const { return tables_->segment(position_m); }
  double lower_m(std::size_t segment) const { return tables_->segments[segment].lower_m; }
  double upper_m(std::size_t segment) const { return tables_->segments[segment].upper_m; }

  /// Returns false when the modes of the segment holding `position_m` are (nearly) defective: the
  /// caller integrates numerically there.
  bool available_at(double position_m, bool fork_sliding) const {
    return (fork_sliding ? tables_->all_sliding_available : tables_->all_stuck_available) ||
           available(Segment(position_m), fork_sliding);
  }

  /// Returns the fork and sleeve `t_s` after the given state on `segment` (the sleeve must stay inside
  /// it), with the fork sliding in `direction` (±1) or stuck (0), the constant piston force
  /// `piston_constant_N`, its lagging part `piston_decaying_N`, `decay` = e^(−t/a_h) and the constant
  /// force `sleeve_force_N` on the sleeve.
  Motion After(std::size_t segment, int direction, double t_s, double decay, double fork_m, double fork_m_per_s,
               double sleeve_m, double sleeve_m_per_s, double piston_constant_N, double piston_decaying_N,
               double sleeve_force_N) const;

 private:
  // ż = A·z + b_0 + b_1·e^(−t/a) diagonalised: z = Re(V·w); real arithmetic when every λ is real.
  template <int N>
  struct Modes {
    bool available = false;
    bool real = false;
    std::array<std::complex<double>, N> eigenvalue{};
    std::array<std::complex<double>, N> inverse_eigenvalue{};      // 1/λ (0 for λ = 0)
    std::array<std::complex<double>, N> inverse_lagged{};          // 1/(λ + 1/a) (0 at the resonance)
    std::array<std::array<std::complex<double>, N>, N> vectors{};  // V[row][mode]
    std::array<std::array<std::complex<double>, N>, N> inverse{};  // V⁻¹[mode][row]
    // Returns z(t) for z(0) = z0 and the inputs b0, b1 (decay = e^(−t/a), lag_rate = 1/a).
    std::array<double, N> After(const std::array<double, N>& z0, const std::array<double, N>& b0,
                                const std::array<double, N>& b1, double t, double decay, double lag_rate) const;
  };
  template <int N>
  static Modes<N> Diagonalise(const double (&a)[N][N], double lag_rate);

  struct Segment_ {
    double lower_m;
    double upper_m;
    double force_at_lower_N;
    double slope_N_per_m;
    std::size_t modes;  // index into Tables::sliding / stuck (one per distinct slope)
  };

  // What the closed forms depend on (the key of their memo).
  struct Key {
    double fork_mass_kg, sleeve_mass_kg, stiffness_N_per_m, damping_N_s_per_m;
    double fork_viscous_N_s_per_m, sleeve_friction_N_s_per_m, lag_rate_per_s;
    std::vector<double> positions_m, forces_N;
    bool operator==(const Key&) const = default;
  };
  // The segments and the modes of each distinct slope.
  struct Tables {
    SegmentIndex segment;
    std::vector<Segment_> segments;
    std::vector<Modes<4>> sliding;  // [l_f, v_f, l_s, v_s]
    std::vector<Modes<2>> stuck;    // [l_s, v_s]
    bool all_sliding_available = true;
    bool all_stuck_available = true;
  };
  static Tables Build(const Key& key);

  bool available(std::size_t segment, bool fork_sliding) const;

  double fork_mass_kg_;
  double sleeve_mass_kg_;
  double stiffness_N_per_m_;
  double coulomb_N_;
  double lag_rate_per_s_;  // 1/a_h
  std::shared_ptr<const Tables> tables_;
};

}  // namespace dctsync::sim::plant
