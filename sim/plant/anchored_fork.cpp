#include "sim/plant/anchored_fork.hpp"

#include <cmath>
#include <limits>

namespace dctsync::sim::plant {

namespace {

// |m/a_h² − C/a_h + k| below this fraction of m/a_h² + C/a_h + k leaves the closed form to RK4.
constexpr double kResonanceMargin = 1e-3;
// A step moving the fork by less than this many roundings (ε·|x|) of its position leaves it at rest.
constexpr double kRestRoundings = 8.0;

}  // namespace

AnchoredFork::AnchoredFork(const ForkParams& fork, const CouplingParams& coupling, const HydraulicsParams& hydraulics)
    : mass_kg_(fork.mass_kg),
      stiffness_N_per_m_(coupling.stiffness_N_per_m),
      coupling_damping_N_s_per_m_(coupling.damping_N_s_per_m),
      damping_N_s_per_m_(coupling.damping_N_s_per_m + fork.viscous_friction_N_s_per_m),
      coulomb_N_(fork.coulomb_friction_N),
      time_constant_s_(hydraulics.valve_time_constant_s) {
  const double m = mass_kg_, c = damping_N_s_per_m_, k = stiffness_N_per_m_, a = time_constant_s_;
  const double resonance = m / (a * a) - c / a + k;
  available_ = std::abs(resonance) > kResonanceMargin * (m / (a * a) + c / a + k);
  particular_per_N_ = 1.0 / resonance;
  real_part_per_s_ = -c / (2.0 * m);
  delta_squared_ = real_part_per_s_ * real_part_per_s_ - k / m;
  delta_ = delta_squared_ > 0.0 ? std::sqrt(delta_squared_) : 0.0;
}

AnchoredFork::Kernel AnchoredFork::KernelOf(double t, double decay) const {
  const double s = real_part_per_s_;
  Kernel k{t, decay, 1.0, t};
  if (delta_squared_ > 0.0) {
    // Overdamped, roots s ∓ δ: e^(st)·cosh(δt) and e^(st)·sinh(δt)/δ from two exponentials, the
    // difference through expm1 where it would cancel.
    const double delta = delta_, slow = std::exp((s - delta) * t);
    if (2.0 * delta * t <= 1.0) {
      const double grown = std::expm1(2.0 * delta * t);
      k.envelope_c = slow * (1.0 + 0.5 * grown);
      k.envelope_s = slow * grown / (2.0 * delta);
    } else {
      const double fast = std::exp((s + delta) * t);
      k.envelope_c = 0.5 * (fast + slow);
      k.envelope_s = (fast - slow) / (2.0 * delta);
    }
    return k;
  }
  const double envelope = std::exp(s * t);
  k.envelope_c = envelope;
  k.envelope_s = envelope * t;
  if (delta_squared_ < 0.0) {
    const double omega = std::sqrt(-delta_squared_);
    k.envelope_c = envelope * std::cos(omega * t);
    k.envelope_s = envelope * std::sin(omega * t) / omega;
  }
  return k;
}

AnchoredFork::Kernel AnchoredFork::Doubled(const Kernel& half, double decay) const {
  // C(2t) = C² + δ²·S², S(2t) = 2·C·S in all three cases (cosh, cos and the critical 1, t).
  const double c = half.envelope_c, s = half.envelope_s;
  return {2.0 * half.t_s, decay, c * c + delta_squared_ * s * s, 2.0 * c * s};
}

AnchoredFork::Start AnchoredFork::StartOf(double x0, double v0, double sleeve_m, int direction,
                                          double piston_constant_N, double piston_decaying_N) const {
  const double offset = (piston_constant_N - direction * coulomb_N_) / stiffness_N_per_m_;
  const double w = piston_decaying_N * particular_per_N_;
  const double h0 = x0 - sleeve_m - offset - w, hd0 = v0 + w / time_constant_s_;
  return {offset, w, h0, hd0, hd0 - real_part_per_s_ * h0};
}

double AnchoredFork::HiddenReversal(double t, double x0, double v0, double sleeve_m, int direction,
                                    double piston_constant_N, double piston_decaying_N) const {
  if (delta_squared_ <= 0.0 || direction == 0) return t;  // the overdamped fork only
  const double s = real_part_per_s_, delta = delta_;
  const auto [offset, w, h0, hd0, beta] = StartOf(x0, v0, sleeve_m, direction, piston_constant_N, piston_decaying_N);
  // v(t) = A·e^(r₁t) + B·e^(r₂t) + C·e^(−t/a_h), r₁,₂ = s ∓ δ (After's velocity, expanded).
  const double even = 0.5 * hd0, odd = (s * beta + delta_squared_ * h0) / (2.0 * delta);
  const double a = even - odd, b = even + odd, c = -w / time_constant_s_;
  const double alpha_1 = s - delta + 1.0 / time_constant_s_, alpha_2 = s + delta + 1.0 / time_constant_s_;
  // Two zeros with the same sign at both ends need a minimum of direction·v(t)·e^(t/a_h) inside, so
  // that function falls at the start (most steps end here, without a transcendental function).
  if (direction * (a * alpha_1 + b * alpha_2) >= 0.0) return t;
  // The extremum of v(t)·e^(t/a_h): A·α₁·e^(α₁t) + B·α₂·e^(α₂t) = 0.
  const double ratio = -b * alpha_2 / (a * alpha_1);
  if (!(ratio > 0.0)) return t;
  const double at = std::log(ratio) / (alpha_1 - alpha_2);
  if (!(at > 0.0 && at < t)) return t;
  const double velocity =
      a * std::exp((s - delta) * at) + b * std::exp((s + delta) * at) + c * std::exp(-at / time_constant_s_);
  return direction * velocity < 0.0 && direction * v0 > 0.0 ? at : t;
}

AnchoredFork::Motion AnchoredFork::After(const Kernel& kernel, double x0, double v0, double sleeve_m, int direction,
                                         double piston_constant_N, double piston_decaying_N) const {
  const double k = stiffness_N_per_m_, s = real_part_per_s_, t = kernel.t_s, decay = kernel.decay;
  // Homogeneous part h = e^(st)·(C(t)·h0 + S(t)·(ḣ0 − s·h0)), with C' = δ²·S and S' = C.
  const auto [offset, w, h0, hd0, beta] = StartOf(x0, v0, sleeve_m, direction, piston_constant_N, piston_decaying_N);
  const double h = kernel.envelope_c * h0 + kernel.envelope_s * beta;
  const double hd = s * h + delta_squared_ * kernel.envelope_s * h0 + kernel.envelope_c * beta;
  // The position advances by its increment, as an integrator's does. A fork that would move by less
  // than a few roundings of its position is at rest on its equilibrium and is left as it is: RK4's
  // increments round away there too, while the closed form would snap it onto x_eq's double (which
  // at the defaults lies on a half count of the position sensor, l_s − f_coulomb/k_fs = 7.995 mm).
  const double displacement = w * (decay - 1.0) + (h - h0);
  if (std::abs(displacement) < kRestRoundings * std::numeric_limits<double>::epsilon() * std::abs(x0))
    return {x0, v0, (k * (x0 - sleeve_m) + coupling_damping_N_s_per_m_ * v0) * t};
  Motion out;
  out.position_m = x0 + displacement;
  out.velocity_m_per_s = -w * decay / time_constant_s_ + hd;
  // k·∫h dt follows from the homogeneous equation: m·ḧ + C·ḣ + k·h = 0.
  const double k_integral_h = -mass_kg_ * (hd - hd0) - damping_N_s_per_m_ * (h - h0);
  out.coupling_impulse_N_s = k * (offset * t + w * time_constant_s_ * (1.0 - decay)) + k_integral_h +
                             coupling_damping_N_s_per_m_ * displacement;
  return out;
}

}  // namespace dctsync::sim::plant
