#pragma once
// Synchronizer sleeve (thesis 2.2.1): mass and dynamic friction (eq. 2.8), the detent table
// (eq. 2.10), the geometry of blocking and engagement (fig. 2.7), and the end stops.
//
// End stops are one-sided spring–dampers that never pull. Their contact lasts ≈ π/ω_n ≈ 0.15 ms
// (ω_n = √(k/m_s)), far below the fork–sleeve period (≈ 8 ms), so the plant resolves an impact
// in closed form instead of integrating through it: the contact ODE m_s·ẍ = −k·x − c·ẋ, ended
// when k·x + c·ẋ reaches zero (the contact would start to pull), is solved in closed form for a
// unit impact speed; being linear, it gives the coefficient of restitution and the peak
// penetration per m/s for every impact. A rebound slower than `contact_rest_speed_m_per_s` rests.

#include "sim/params/plant_params.hpp"
#include "sim/plant/segment_index.hpp"

namespace dctsync::sim::plant {

/// The sleeve's own forces and its geometry.
class Sleeve {
 public:
  /// Builds the sleeve from validated parameters, with `detent` the true detent profile.
  Sleeve(const SleeveParams& params, const DetentTable& detent);

  /// Returns the detent force F_s,det in N at sleeve position `position_m` (eq. 2.10).
  double Detent(double position_m) const { return detent_.ForceAt(position_m, detent_segment_(position_m)); }
  /// Returns the dynamic friction force F_s,df = −μ_s,df·l̇_s in N (eq. 2.8).
  double Friction(double velocity_m_per_s) const { return -friction_N_s_per_m_ * velocity_m_per_s; }

  double mass_kg() const { return mass_kg_; }
  /// Returns the acceleration in m/s² of the free sleeve under the net force `force_N`.
  double Acceleration(double force_N) const { return force_N * per_mass_; }
  double sync_position_m() const { return sync_position_m_; }
  double dogging_end_m() const { return dogging_end_m_; }
  double end_stop_m() const { return end_stop_m_; }
  double min_blocking_slip_rad_per_s() const { return min_blocking_slip_rad_per_s_; }
  /// Returns the end-stop coefficient of restitution (rebound speed / impact speed).
  double restitution() const { return restitution_; }
  /// Returns the end-stop peak dynamic penetration per unit impact speed, in m per m/s.
  double penetration_per_speed_s() const { return penetration_per_speed_s_; }
  /// Returns the static end-stop penetration in m under a pressing force `force_N`.
  double StaticPenetration(double force_N) const { return force_N > 0.0 ? force_N / end_stop_stiffness_N_per_m_ : 0.0; }

 private:
  DetentTable detent_;
  SegmentIndex detent_segment_;
  double mass_kg_;
  double per_mass_;  // 1/m_s (a product instead of a division per evaluation)
  double friction_N_s_per_m_;
  double sync_position_m_;
  double dogging_end_m_;
  double end_stop_m_;
  double end_stop_stiffness_N_per_m_;
  double min_blocking_slip_rad_per_s_;
  double restitution_ = 0.0;
  double penetration_per_speed_s_ = 0.0;
};

}  // namespace dctsync::sim::plant
