#pragma once
// The dog teeth of sleeve and gear wheel as geometry (thesis 2.2.1 names the dogging zone; the
// geometry is DogTeethParams'): the contact law between one sleeve tooth and the gear teeth in the
// plane of the axial position and the circumferential offset.
//
// Coordinates per side σ: q = σ·l_s, the sleeve's outward position, and y, the circumferential
// offset of the sleeve tooth's centre from the centre of the nearest gear gap, wrapped to
// [−p/2, p/2); dy/dt = r·slip (the sleeve turns with the input shaft, the gear with the vehicle).
// The tooth tips stand at q_tip, the roofs end (full tooth depth) at q_mesh = q_tip + h. Between
// them the free sleeve tooth lies in the funnel |y| ≤ c/2 + (q_mesh − q)·tan α; the flank d = ±1
// (the one at d·y > 0) is the plane δ_d = (q_mesh − q)·sin α − (d·y − c/2)·cos α = 0, δ_d > 0 free.
// Beyond the chamfers, c/2 + w < |y| ≤ p/2 (w = (p − c − f)/2), the tooth tips meet on their land
// at q = q_tip; y passing ±p/2 there is a tip-over to the next gap (ratcheting).
//
// Masses in this plane: the sleeve m_s along q and the input shaft J_i/r² along y (the gear side,
// tied to the vehicle, does not move). A contact's normal n (unit, pointing from the tooth into free
// space) and tangent t give the inverse masses W_nn = nᵀM⁻¹n, W_nt, W_tt. Impacts are Newton's
// (v_n⁺ = −e_n·v_n⁻ along n) followed by a Coulomb impulse (|P_t| ≤ μ_c·P_n, sticking if it can,
// never adding energy); sustained sliding
// on a flank keeps δ = 0 with the normal force λ ≥ 0 and the friction −μ_c·λ·sign(v_t) along t, so
// the axial force on the sleeve is λ(sin α + μ_c·cos α) while it indexes inward.

#include "sim/params/plant_params.hpp"

namespace dctsync::sim::plant {

/// Velocities in the tooth plane: outward sleeve speed q̇ (m/s) and circumferential speed ẏ = r·slip (m/s).
struct ToothVelocity {
  double q_m_per_s = 0.0;
  double y_m_per_s = 0.0;
};

/// The contact forces on the sleeve tooth: axial (outward positive, N) and circumferential (N).
struct ToothForce {
  double q_N = 0.0;
  double y_N = 0.0;
};

/// What an impact did: the velocities after it, its normal impulse and whether it stuck tangentially.
struct ToothImpact {
  ToothVelocity after;
  double normal_impulse_N_s = 0.0;
  bool stuck = false;  // the friction impulse stopped the tangential motion
};

/// The geometry and contact law of the dog teeth on one gear side.
class DogTeeth {
 public:
  /// Builds the teeth from validated sleeve parameters and the input-shaft inertia J_i (kg m²).
  DogTeeth(const SleeveParams& sleeve, double input_inertia_kg_m2);

  /// Returns y wrapped to [−p/2, p/2) in m.
  double Wrap(double y_m) const;
  /// Returns the pitch p in m.
  double pitch_m() const { return pitch_m_; }
  double radius_m() const { return radius_m_; }
  double tip_m() const { return tip_m_; }
  double mesh_m() const { return mesh_m_; }
  double backlash_m() const { return backlash_m_; }
  /// Returns the edge c/2 + w of the tip land: |y| beyond it meets a tooth tip, not a chamfer.
  double land_edge_m() const { return land_edge_m_; }
  /// Returns k = tan α / r in rad/m: the slip a flank imposes per outward sleeve speed.
  double turn_rad_per_m() const { return tan_alpha_ / radius_m_; }
  double friction() const { return friction_; }

  /// Returns the normal gap δ_d in m of flank `flank` (±1) at (q, y) (y unwrapped within one cell).
  double FlankGap(int flank, double q_m, double y_m) const {
    return (mesh_m_ - q_m) * sin_alpha_ - (flank * y_m - 0.5 * backlash_m_) * cos_alpha_;
  }
  /// Returns the largest q at offset y on flank `flank`'s free side (δ_d ≥ 0 as computed): where a
  /// touch leaves the sleeve, so that the flank's guard starts from zero and fires on the next touch.
  double OnFlankPlane(int flank, double y_m) const;
  /// Returns dδ_d/dt in m/s at velocity `v`.
  double FlankGapRate(int flank, const ToothVelocity& v) const {
    return -sin_alpha_ * v.q_m_per_s - flank * cos_alpha_ * v.y_m_per_s;
  }
  /// Returns the tangential speed v_t along flank `flank` (positive: inward, towards the gap).
  double FlankSlideRate(int flank, const ToothVelocity& v) const {
    return cos_alpha_ * v.q_m_per_s - flank * sin_alpha_ * v.y_m_per_s;
  }

  /// Resolves an impact of the sleeve tooth on flank `flank` (±1) closing at `before`.
  ToothImpact FlankImpact(int flank, const ToothVelocity& before) const;
  /// Returns `v` after a frictionless plastic impulse on flank `flank` that stops its normal motion.
  ToothVelocity OntoFlank(int flank, const ToothVelocity& v) const;
  /// Resolves an impact on the tip land (normal along −q) closing at `before`.
  ToothImpact TipImpact(const ToothVelocity& before) const;

  /// Returns the contact force on the sleeve tooth sliding on flank `flank` in direction `slide`
  /// (the sign of v_t) under the outward axial force `applied_q_N` and circumferential force
  /// `applied_y_N` (the shaft's torque over r); its normal force λ is negative when the contact pulls.
  ToothForce FlankSliding(int flank, int slide, double applied_q_N, double applied_y_N, double* normal_N) const;
  /// Returns the contact force holding the sleeve tooth at rest on flank `flank` against the applied
  /// forces, and sets `normal_N` and `tangential_N` (along t) of it.
  ToothForce FlankHolding(int flank, double applied_q_N, double applied_y_N, double* normal_N,
                          double* tangential_N) const;
  /// Returns the direction (±1) the applied forces slide a resting tooth along flank `flank`.
  int FlankPushDirection(int flank, double applied_q_N, double applied_y_N) const;

  /// Returns the kinetic energy ½·m_s·q̇² + ½·(J_i/r²)·ẏ² in J of the relative motion.
  double Energy(const ToothVelocity& v) const {
    return 0.5 * (sleeve_mass_kg_ * v.q_m_per_s * v.q_m_per_s + y_mass_kg_ * v.y_m_per_s * v.y_m_per_s);
  }

 private:
  // Resolves an impact along unit normal (n_q, n_y) and tangent (t_q, t_y).
  ToothImpact Impact(double n_q, double n_y, double t_q, double t_y, const ToothVelocity& before) const;

  double pitch_m_, radius_m_, tip_m_, mesh_m_, backlash_m_, land_edge_m_;
  double sin_alpha_, cos_alpha_, tan_alpha_;
  double friction_, restitution_;
  double sleeve_mass_kg_, y_mass_kg_;  // m_s and J_i/r²
  double inv_q_, inv_y_;               // 1/m_s and r²/J_i
};

}  // namespace dctsync::sim::plant
