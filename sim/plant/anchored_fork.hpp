#pragma once
// The sliding fork on the fork–sleeve spring and damper while the sleeve is held still (blocked at
// ±l_synch or resting at an end stop), solved in closed form. With the sleeve at l_s and the
// sliding direction d fixed, eqs. 2.3–2.6 are linear:
//   m_f·ẍ + (c_fs + μ_a,vf)·ẋ + k_fs·(x − l_s) = F_0 + F_1·e^(−t/a_h),
// F_0 = A_1·r_1 − A_2·r_2 − d·f_coulomb (the valve requests r), F_1 = A_1·(p_1 − r_1) − A_2·(p_2 − r_2)
// (the part of the piston force still following the valve lag). Its solution is the equilibrium,
// the particular W·e^(−t/a_h) and the homogeneous oscillator, whatever its damping ratio, so the
// step is not bounded by the stiff fork mode (|λ| up to ≈ 3000 1/s at k_fs = 1e6 N/m).

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// The fork sliding against a held sleeve, in closed form.
class AnchoredFork {
 public:
  /// The fork after a step and the coupling force integrated over it.
  struct Motion {
    double position_m = 0.0;
    double velocity_m_per_s = 0.0;
    double coupling_impulse_N_s = 0.0;  // ∫ F_fs dt over the step
  };

  /// Builds the closed form from validated parameters.
  AnchoredFork(const ForkParams& fork, const CouplingParams& coupling, const HydraulicsParams& hydraulics);

  /// Returns false when 1/a_h is (nearly) a root of the fork's characteristic polynomial, where W is ill-conditioned.
  bool available() const { return available_; }

  /// The factors of the closed form that depend on the step length t alone (see Kernel()).
  struct Kernel {
    double t_s = 0.0;
    double decay = 1.0;       // e^(−t/a_h)
    double envelope_c = 1.0;  // e^(st)·C(t): C = cosh(δt), cos(ωt) or 1
    double envelope_s = 0.0;  // e^(st)·S(t): S = sinh(δt)/δ, sin(ωt)/ω or t
  };

  /// Returns the kernel of a step of `t_s` seconds whose valve decay is `decay` = e^(−t/a_h).
  Kernel KernelOf(double t_s, double decay) const;
  /// Returns the kernel of twice `half`'s length (`decay` over that length) by the double-angle
  /// identities, without a transcendental function.
  Kernel Doubled(const Kernel& half, double decay) const;

  /// Returns an instant in (0, `t_s`) at which the velocity of the fork starting at (x0, v0) has
  /// reversed against `direction` (the extremum of v·e^(t/a_h)), when it reverses inside the step;
  /// `t_s` otherwise. It finds the reversals no guard shows, where the velocity passes zero twice and
  /// has the same sign at both ends. Exact for the overdamped fork, where v(t)·e^(t/a_h) is
  /// A·e^(α₁t) + B·e^(α₂t) + C with one extremum at most; `t_s` for any other.
  double HiddenReversal(double t_s, double x0_m, double v0_m_per_s, double sleeve_m, int direction,
                        double piston_constant_N, double piston_decaying_N) const;

  /// Returns the fork a step `k` after (x0, v0) with the sleeve at `sleeve_m`, sliding direction
  /// `direction`, the constant piston force `piston_constant_N` and its lagging part `piston_decaying_N`.
  Motion After(const Kernel& k, double x0_m, double v0_m_per_s, double sleeve_m, int direction,
               double piston_constant_N, double piston_decaying_N) const;

 private:
  double mass_kg_;
  double stiffness_N_per_m_;
  double coupling_damping_N_s_per_m_;
  double damping_N_s_per_m_;  // c_fs + μ_a,vf
  double coulomb_N_;
  double time_constant_s_;
  // The closed form's constants for a start (x0, v0): the equilibrium offset x_eq − l_s, the lag's
  // particular amplitude W, and the homogeneous part's h0, ḣ0 and β = ḣ0 − s·h0.
  struct Start {
    double offset_m, w_m, h0_m, hd0_m_per_s, beta_m_per_s;
  };
  Start StartOf(double x0_m, double v0_m_per_s, double sleeve_m, int direction, double piston_constant_N,
                double piston_decaying_N) const;

  double particular_per_N_;  // W / F_1 = 1 / (m/a_h² − C/a_h + k)
  double real_part_per_s_;   // s = −C/(2m)
  double delta_squared_;     // δ² = s² − k/m; roots s ± δ
  double delta_;             // δ where δ² > 0 (the overdamped fork), else 0
  bool available_;
};

}  // namespace dctsync::sim::plant
