#pragma once
// Input-shaft drag estimation (section 4.2.3): M = k(τ)ω + m(τ), k and m quartic in τ (eq. 4.6).

#include <array>
#include <functional>

#include "sim/params/controller_params.hpp"
#include "sim/params/plant_params.hpp"

namespace dctsync::sim {

/// The affine-in-speed drag model with quartic temperature coefficients of eq. 4.6 (erratum 3:
/// eq. 4.7 drops the τ⁴; eq. 4.6 is the model). Temperatures in degC as in fig. 4.3.
struct DragModel {
  std::array<double, 5> c_k{};  // c_k0 … c_k4, N m s per rad (k(τ) = Σ c_kj τ^j)
  std::array<double, 5> c_m{};  // c_m0 … c_m4, N m

  /// Returns k(τ) in N m per rad/s.
  double K(double temperature_C) const;
  /// Returns m(τ) in N m.
  double M(double temperature_C) const;
  /// Returns the estimated drag torque in N m, k ω + sign(ω) m: the affine fit of the
  /// positive-speed branch, extended antisymmetrically to negative speeds (drag opposes rotation).
  double TorqueAt(double speed_rad_per_s, double temperature_C) const;
};

/// Returns the drag torque in N m of the affine model k ω + sign(ω) m at `speed_rad_per_s`, with k
/// in N m per rad/s and m in N m (eq. 2.16, extended antisymmetrically to negative speeds).
double AffineDragTorque(double k_N_m_s, double m_N_m, double speed_rad_per_s);

/// Returns the least-squares affine fit (k, m) of `torque` over `speeds` at one temperature.
std::array<double, 2> FitAffine(const std::vector<double>& speeds, const std::vector<double>& torques);

/// Returns the least-squares quartic coefficients (c_0 … c_4) of `values` over `temperatures`
/// (solved in a centred and scaled variable, then expanded, for conditioning).
std::array<double, 5> FitQuartic(const std::vector<double>& temperatures, const std::vector<double>& values);

/// Fits the model to `truth(speed, temperature)` over the grid of `grid`: first an affine fit per
/// temperature (eq. 2.16), then the quartic fits of its two coefficients (eq. 4.6).
DragModel FitDragModel(const std::function<double(double, double)>& truth, const DragFitParams& grid);

/// Fits the model to the nominal plant's drag DragParams::TorqueAt.
DragModel FitDragModel(const DragParams& drag, const DragFitParams& grid);

}  // namespace dctsync::sim
