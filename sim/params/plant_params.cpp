#include "sim/params/plant_params.hpp"

#include <algorithm>
#include <cmath>

namespace dctsync::sim {

using config::FormatNumber;

void DetentTable::Check(const config::Checker& c) const {
  c.RequireThat(positions_m.size() == forces_N.size(), "forces_N",
                "has " + std::to_string(forces_N.size()) + " values but positions_m has " +
                    std::to_string(positions_m.size()) + "; must be the same length");
  c.RequireThat(positions_m.size() >= 2, "positions_m", "needs at least 2 points");
  // The messages are built only for a failing point (validation runs once per tuning evaluation).
  for (std::size_t i = 1; i < positions_m.size(); ++i) {
    if (positions_m[i] > positions_m[i - 1]) continue;
    c.Require(false, ("positions_m[" + std::to_string(i) + "]").c_str(), positions_m[i], "m",
              "must be > positions_m[" + std::to_string(i - 1) + "] (strictly increasing)");
  }
  // Antisymmetry F(−l) = −F(l): each point must have its mirror point with the opposite force.
  const double scale = std::max(std::abs(positions_m.front()), std::abs(positions_m.back()));
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    const std::size_t j = positions_m.size() - 1 - i;
    const bool mirrored = std::abs(positions_m[i] + positions_m[j]) <= 1e-9 * scale &&
                          std::abs(forces_N[i] + forces_N[j]) <= 1e-9 * (1.0 + std::abs(forces_N[i]));
    if (mirrored) continue;
    c.Require(false, ("forces_N[" + std::to_string(i) + "]").c_str(), forces_N[i], "N",
              "the table must be antisymmetric, F(-l) = -F(l): point " + std::to_string(i) + " (" +
                  FormatNumber(positions_m[i]) + " m) does not mirror point " + std::to_string(j) + " (" +
                  FormatNumber(positions_m[j]) + " m, " + FormatNumber(forces_N[j]) + " N)");
  }
}

double DetentTable::ForceAt(double position_m) const {
  const auto upper = std::upper_bound(positions_m.begin(), positions_m.end(), position_m);
  return ForceAt(position_m, static_cast<std::size_t>(upper - positions_m.begin()));
}

double DetentTable::ForceAt(double position_m, std::size_t i) const {
  if (position_m <= positions_m.front()) return forces_N.front();
  if (position_m >= positions_m.back()) return forces_N.back();
  const double w = (position_m - positions_m[i - 1]) / (positions_m[i] - positions_m[i - 1]);
  return forces_N[i - 1] + w * (forces_N[i] - forces_N[i - 1]);
}

void DogTeethParams::Check(const config::Checker& c) const {
  c.Require(backlash_m < pitch_m(), "backlash_m", backlash_m, "m",
            "must be < the pitch 2*pi*pitch_radius_m/tooth_count = " + FormatNumber(pitch_m()) + " m");
  c.Require(backlash_m + tip_flat_m < pitch_m(), "tip_flat_m", tip_flat_m, "m",
            "must leave room for the chamfers: backlash_m + tip_flat_m < the pitch " + FormatNumber(pitch_m()) + " m");
}

void SleeveParams::Check(const config::Checker& c) const {
  const double tip = tooth_tip_m();
  c.Require(sync_position_m < tip, "sync_position_m", sync_position_m, "m",
            "must be < the tooth tips' position " + FormatNumber(tip) + " m (dogging_end_m minus the dog_teeth roof, " +
                FormatNumber(dog_teeth.roof_length_m()) + " m long at this tooth count, radius, backlash, tip flat and "
                "chamfer angle)");
  c.Require(dogging_end_m < end_stop_m, "dogging_end_m", dogging_end_m, "m",
            "must be < end_stop_m (" + FormatNumber(end_stop_m) + " m)");
}

void PlantParams::Check(const config::Checker& c) const {
  // A sliding chamfer contact is well posed (no Painlevé paradox) when the normal direction's inverse
  // mass outweighs the friction's coupling: W_nn > μ_c·|W_nt| in the (axial, circumferential) plane.
  const double alpha = sleeve.dog_teeth.chamfer_angle_from_axial_deg * M_PI / 180.0;
  const double a = 1.0 / sleeve.mass_kg;
  const double b = sleeve.dog_teeth.pitch_radius_m * sleeve.dog_teeth.pitch_radius_m / shafts.input_inertia_kg_m2;
  const double w_nn = std::sin(alpha) * std::sin(alpha) * a + std::cos(alpha) * std::cos(alpha) * b;
  const double w_nt = std::sin(alpha) * std::cos(alpha) * std::abs(b - a);
  c.Require(sleeve.dog_teeth.chamfer_friction * w_nt < w_nn, "sleeve.dog_teeth.chamfer_friction",
            sleeve.dog_teeth.chamfer_friction, "",
            "must be < " + FormatNumber(w_nn / w_nt) +
                " with this chamfer angle, sleeve mass and input inertia (else sliding on a chamfer is ill-posed: Painleve)");
}

void SynchronizerParams::Check(const config::Checker& c) const {
  // Section 2.2.2: μ_cone / sin θ_cone < 1, else the cone would self-lock.
  const double ratio = cone_friction / std::sin(cone_half_angle_deg * M_PI / 180.0);
  c.Require(ratio < 1.0, "cone_friction", cone_friction, "",
            "must satisfy cone_friction / sin(cone_half_angle) < 1 (thesis 2.2.2); it is " + FormatNumber(ratio));
}

double DragParams::ViscosityAt(double temperature_C) const {
  // Walther / ASTM D341: log10(log10(ν + 0.7)) = A − B·log10(T), T in kelvin.
  auto walther = [](double nu) { return std::log10(std::log10(nu + 0.7)); };
  const double t40 = std::log10(313.15), t100 = std::log10(373.15);
  const double b = (walther(viscosity_40C_mm2_per_s) - walther(viscosity_100C_mm2_per_s)) / (t100 - t40);
  const double a = walther(viscosity_40C_mm2_per_s) + b * t40;
  const double w = a - b * std::log10(temperature_C + 273.15);
  return std::pow(10.0, std::pow(10.0, w)) - 0.7;
}

double DragCoefficients::TorqueAt(double speed_rad_per_s) const {
  const double w = std::abs(speed_rad_per_s);
  const double magnitude = static_N_m + viscous_N_m_s * w + churning * w * std::sqrt(w);
  // tanh saturates to ±1 in double precision beyond 20 smoothing speeds; skip it (and its division) there.
  if (w > 20.0 * smoothing_speed_rad_per_s) return speed_rad_per_s > 0.0 ? -magnitude : magnitude;
  return -std::tanh(speed_rad_per_s / smoothing_speed_rad_per_s) * magnitude;
}

DragCoefficients DragParams::CoefficientsAt(double temperature_C) const {
  const double r = ViscosityAt(temperature_C) / viscosity_40C_mm2_per_s;
  return {static_torque_N_m * std::sqrt(r), viscous_coefficient_N_m_s * r, churning_coefficient * std::pow(r, 0.25),
          smoothing_speed_rad_per_s};
}

double DragParams::TorqueAt(double speed_rad_per_s, double temperature_C) const {
  return CoefficientsAt(temperature_C).TorqueAt(speed_rad_per_s);
}

}  // namespace dctsync::sim
