#include "sim/plant/dog_teeth.hpp"

#include <cmath>

namespace dctsync::sim::plant {

DogTeeth::DogTeeth(const SleeveParams& sleeve, double input_inertia_kg_m2) {
  const DogTeethParams& p = sleeve.dog_teeth;
  const double alpha = p.chamfer_angle_from_axial_deg * M_PI / 180.0;
  pitch_m_ = p.pitch_m();
  radius_m_ = p.pitch_radius_m;
  tip_m_ = sleeve.tooth_tip_m();
  mesh_m_ = sleeve.dogging_end_m;
  backlash_m_ = p.backlash_m;
  land_edge_m_ = 0.5 * p.backlash_m + p.chamfer_width_m();
  sin_alpha_ = std::sin(alpha);
  cos_alpha_ = std::cos(alpha);
  tan_alpha_ = std::tan(alpha);
  friction_ = p.chamfer_friction;
  restitution_ = p.restitution;
  sleeve_mass_kg_ = sleeve.mass_kg;
  y_mass_kg_ = input_inertia_kg_m2 / (radius_m_ * radius_m_);
  inv_q_ = 1.0 / sleeve_mass_kg_;
  inv_y_ = 1.0 / y_mass_kg_;
}

double DogTeeth::OnFlankPlane(int flank, double y_m) const {
  double q = mesh_m_ - (flank * y_m - 0.5 * backlash_m_) * cos_alpha_ / sin_alpha_;
  while (FlankGap(flank, q, y_m) < 0.0) q = std::nextafter(q, -1.0);
  return q;
}

double DogTeeth::Wrap(double y_m) const { return y_m - pitch_m_ * std::floor(y_m / pitch_m_ + 0.5); }

ToothImpact DogTeeth::Impact(double n_q, double n_y, double t_q, double t_y, const ToothVelocity& v) const {
  const double w_nn = inv_q_ * n_q * n_q + inv_y_ * n_y * n_y;
  const double w_nt = inv_q_ * n_q * t_q + inv_y_ * n_y * t_y;
  const double w_tt = inv_q_ * t_q * t_q + inv_y_ * t_y * t_y;
  const double v_n = n_q * v.q_m_per_s + n_y * v.y_m_per_s;
  const double v_t = t_q * v.q_m_per_s + t_y * v.y_m_per_s;
  ToothImpact out;
  // Newton's restitution along n: P_n = −(1 + e)·v_n / W_nn.
  double p_n = -(1.0 + restitution_) * v_n / w_nn;
  // The Coulomb impulse against the tangential speed then left, |P_t| ≤ μ·P_n, at most the impulse
  // −v_t'/W_tt that stops it (sticking): between 0 and that, an impulse along t never adds energy,
  // which Newton's law solved with friction at once does not ensure where W_nt ≠ 0 (Kane's paradox).
  const double v_t_after_normal = v_t + w_nt * p_n;
  const double stopping = -v_t_after_normal / w_tt;
  out.stuck = std::abs(stopping) <= friction_ * p_n;
  const double p_t = out.stuck ? stopping : std::copysign(friction_ * p_n, stopping);
  // The friction impulse moves v_n by W_nt·P_t; a contact it left closing takes a plastic normal impulse.
  const double v_n_after = v_n + w_nn * p_n + w_nt * p_t;
  if (v_n_after < 0.0) p_n -= v_n_after / w_nn;
  out.normal_impulse_N_s = p_n;
  out.after.q_m_per_s = v.q_m_per_s + inv_q_ * (p_n * n_q + p_t * t_q);
  out.after.y_m_per_s = v.y_m_per_s + inv_y_ * (p_n * n_y + p_t * t_y);
  return out;
}

ToothImpact DogTeeth::FlankImpact(int flank, const ToothVelocity& before) const {
  return Impact(-sin_alpha_, -flank * cos_alpha_, cos_alpha_, -flank * sin_alpha_, before);
}

ToothVelocity DogTeeth::OntoFlank(int flank, const ToothVelocity& v) const {
  const double n_q = -sin_alpha_, n_y = -flank * cos_alpha_;
  const double w_nn = inv_q_ * n_q * n_q + inv_y_ * n_y * n_y;
  const double p_n = -(n_q * v.q_m_per_s + n_y * v.y_m_per_s) / w_nn;
  return {v.q_m_per_s + inv_q_ * p_n * n_q, v.y_m_per_s + inv_y_ * p_n * n_y};
}

ToothImpact DogTeeth::TipImpact(const ToothVelocity& before) const {
  return Impact(-1.0, 0.0, 0.0, before.y_m_per_s >= 0.0 ? 1.0 : -1.0, before);
}

ToothForce DogTeeth::FlankSliding(int flank, int slide, double applied_q_N, double applied_y_N,
                                  double* normal_N) const {
  // n = (−sin α, −d·cos α), t = (cos α, −d·sin α); contact force λ·n − μ·s·λ·t, and δ̈ = n·a = 0.
  const double n_q = -sin_alpha_, n_y = -flank * cos_alpha_;
  const double t_q = cos_alpha_, t_y = -flank * sin_alpha_;
  const double f_q = n_q - friction_ * slide * t_q, f_y = n_y - friction_ * slide * t_y;
  const double lambda = -(n_q * inv_q_ * applied_q_N + n_y * inv_y_ * applied_y_N) / (n_q * inv_q_ * f_q + n_y * inv_y_ * f_y);
  *normal_N = lambda;
  return {lambda * f_q, lambda * f_y};
}

ToothForce DogTeeth::FlankHolding(int flank, double applied_q_N, double applied_y_N, double* normal_N,
                                  double* tangential_N) const {
  const double n_q = -sin_alpha_, n_y = -flank * cos_alpha_;
  const double t_q = cos_alpha_, t_y = -flank * sin_alpha_;
  *normal_N = -(n_q * applied_q_N + n_y * applied_y_N);
  *tangential_N = -(t_q * applied_q_N + t_y * applied_y_N);
  return {-applied_q_N, -applied_y_N};
}

int DogTeeth::FlankPushDirection(int flank, double applied_q_N, double applied_y_N) const {
  return cos_alpha_ * applied_q_N - flank * sin_alpha_ * applied_y_N >= 0.0 ? 1 : -1;
}

}  // namespace dctsync::sim::plant
