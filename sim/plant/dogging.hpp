#pragma once
// Dogging (thesis 2.2.1, eqs. 2.11–2.12) as tooth-chamfer contact that must turn the input shaft.
//
// When the sleeve teeth reach the gear-wheel teeth at the random start l̃ = l_dogg,start +
// λ·(l_dogg,end − l_dogg,start) (eq. 2.11; λ = 0 is the worst case of fig. 2.9, λ → 1 no dogging)
// they touch a chamfer flank. Sliding along the flank (angle β to the circumferential direction,
// spline radius r) turns the input shaft relative to the gear by dφ = k·dq, k = 1/(r·tan β), with
// q = σ·l_s the outward sleeve position on side σ and d = ±1 the flank's turning direction.
// In contact the constraint d·slip = k·q̇ holds, so
//   (m_s + J_i·k²)·q̈ = σ·F_s,r + k·d·M_drag,          dogging force F_c = J_i·k²·q̈ − k·d·M_drag,
// i.e. the shaft inertia is reflected onto the sleeve and the drag resists (or helps) the turning.
// First touch is a plastic impact conserving the generalised momentum m_s·q̇ + J_i·k·d·slip; it
// happens only if the sleeve closes on the flank, k·q̇ > d·slip (a shaft turning away faster
// never touches). The contact is one-sided: it ends when F_c would pull (F_c < 0, the shaft runs
// ahead), when the sleeve withdraws below l̃, or at l_dogg,end, where the splines mesh and the
// input shaft is locked to the gear. The force thus depends on sleeve speed (the entry impulse),
// position (the zone) and slip, as eq. 2.12 asks. Simplification: once the chamfer of a side was
// passed or lost, it is not touched again until the sleeve returns to the synchronization position.

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// The chamfer contact between sleeve and gear-wheel teeth.
class Dogging {
 public:
  /// Builds the contact from validated sleeve parameters and the input-shaft inertia J_i (kg m²).
  Dogging(const SleeveParams& params, double input_inertia_kg_m2);

  /// Returns |l̃_dogg,start| in m for a uniform draw `lambda` in [0, 1) (eq. 2.11).
  double Start(double lambda) const { return start_m_ + lambda * (end_m_ - start_m_); }
  /// Returns true when a sleeve moving outward at `outward_m_per_s` closes on a flank that the shaft
  /// turns away from at `flank_slip_rad_per_s` = d·slip.
  bool Touches(double outward_m_per_s, double flank_slip_rad_per_s) const {
    return turn_rad_per_m_ * outward_m_per_s > flank_slip_rad_per_s;
  }
  /// Returns the outward sleeve speed in m/s just after first touch (plastic, momentum-conserving).
  double SpeedAfterTouch(double outward_m_per_s, double flank_slip_rad_per_s) const;
  /// Returns the outward acceleration q̈ in m/s² in contact, given σ·F_s,r (N) and d·M_drag (N m).
  double Acceleration(double outward_force_N, double flank_drag_Nm) const {
    return (outward_force_N + turn_rad_per_m_ * flank_drag_Nm) / effective_mass_kg_;
  }
  /// Returns the axial chamfer force F_c in N (≥ 0 while in contact) for q̈ and d·M_drag.
  double ContactForce(double outward_m_per_s2, double flank_drag_Nm) const {
    return reflected_mass_kg_ * outward_m_per_s2 - turn_rad_per_m_ * flank_drag_Nm;
  }
  /// Returns k = 1/(r·tan β) in rad/m.
  double turn_rad_per_m() const { return turn_rad_per_m_; }

 private:
  double start_m_;
  double end_m_;
  double sleeve_mass_kg_;
  double input_inertia_kg_m2_;
  double turn_rad_per_m_;
  double reflected_mass_kg_;  // J_i·k²
  double effective_mass_kg_;  // m_s + J_i·k²
};

}  // namespace dctsync::sim::plant
