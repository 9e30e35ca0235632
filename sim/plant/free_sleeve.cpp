#include "sim/plant/free_sleeve.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/params/memo.hpp"

namespace dctsync::sim::plant {

namespace {

using Complex = std::complex<double>;

// Below this |x| φ₁(x) = (eˣ − 1)/x is summed as its series (to x⁵: truncation < |x|⁶/5040 ≈ 2e-16).
constexpr double kSeriesBound = 1e-2;
// A segment whose eigenvector matrix is worse conditioned than this (nearly defective modes) is left to RK4.
constexpr double kMaxCondition = 1e10;
// Closed forms kept for this many distinct parameter sets (a tuning set's cases and more).
constexpr std::size_t kKeptTables = 256;

// Returns t·φ₁(x) for x = λt given e = eˣ and 1/λ (the series where |x| is small; then 1/λ is unused).
template <class T>
T TimesPhi1(T x, double t, T e, T inverse_lambda) {
  if (std::abs(x) < kSeriesBound)
    return t * (1.0 + x * (1.0 / 2.0 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x * (1.0 / 120.0 + x * (1.0 / 720.0))))));
  return (e - 1.0) * inverse_lambda;
}

// The modal increment of FreeSleeve's closed form for one mode (see the header), in T = double or complex.
template <class T>
T ModalIncrement(T lambda, T inverse_lambda, T inverse_lagged, T w0, T beta, T gamma, double t, double decay,
                 double lag_rate) {
  const T x = lambda * t;
  const T e = std::exp(x);
  T dw = TimesPhi1(x, t, e, inverse_lambda) * (lambda * w0 + beta);
  // e^(−t/a)·t·φ₁((λ + 1/a)t) with e^((λ + 1/a)t) = eˣ / decay.
  if (gamma != 0.0) dw += decay * TimesPhi1(x + lag_rate * t, t, e / decay, inverse_lagged) * gamma;
  return dw;
}

}  // namespace

template <int N>
FreeSleeve::Modes<N> FreeSleeve::Diagonalise(const double (&a)[N][N], double lag_rate) {
  using Matrix = Eigen::Matrix<double, N, N>;
  using ComplexMatrix = Eigen::Matrix<Complex, N, N>;
  Matrix m;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) m(r, c) = a[r][c];
  Modes<N> out;
  Eigen::EigenSolver<Matrix> solver(m);
  if (solver.info() != Eigen::Success) return out;
  const ComplexMatrix v = solver.eigenvectors();
  const ComplexMatrix inverse = v.inverse();
  const double condition = v.cwiseAbs().rowwise().sum().maxCoeff() * inverse.cwiseAbs().rowwise().sum().maxCoeff();
  if (!std::isfinite(condition) || condition > kMaxCondition) return out;
  out.real = true;
  for (int i = 0; i < N; ++i) {
    const Complex lambda = solver.eigenvalues()(i);
    out.eigenvalue[i] = lambda;
    out.inverse_eigenvalue[i] = lambda == 0.0 ? 0.0 : 1.0 / lambda;
    out.inverse_lagged[i] = lambda + lag_rate == 0.0 ? 0.0 : 1.0 / (lambda + lag_rate);
    if (lambda.imag() != 0.0) out.real = false;
    for (int j = 0; j < N; ++j) {
      out.vectors[i][j] = v(i, j);
      out.inverse[i][j] = inverse(i, j);
      if (v(i, j).imag() != 0.0 || inverse(i, j).imag() != 0.0) out.real = false;
    }
  }
  out.available = true;
  return out;
}

template <int N>
std::array<double, N> FreeSleeve::Modes<N>::After(const std::array<double, N>& z0, const std::array<double, N>& b0,
                                                   const std::array<double, N>& b1, double t, double decay,
                                                   double lag_rate) const {
  // The increment z(t) − z(0), mode by mode: (e^(λt) − 1)·w0 = λ·t·φ₁(λt)·w0.
  std::array<double, N> z = z0;
  if (real) {
    std::array<double, N> dw{};
    for (int i = 0; i < N; ++i) {
      double w0 = 0.0, beta = 0.0, gamma = 0.0;
      for (int j = 0; j < N; ++j) {
        const double u = inverse[i][j].real();
        w0 += u * z0[j];
        beta += u * b0[j];
        gamma += u * b1[j];
      }
      dw[i] = ModalIncrement(eigenvalue[i].real(), inverse_eigenvalue[i].real(), inverse_lagged[i].real(), w0, beta,
                             gamma, t, decay, lag_rate);
    }
    for (int r = 0; r < N; ++r)
      for (int i = 0; i < N; ++i) z[r] += vectors[r][i].real() * dw[i];
    return z;
  }
  std::array<Complex, N> dw{};
  for (int i = 0; i < N; ++i) {
    Complex w0 = 0.0, beta = 0.0, gamma = 0.0;
    for (int j = 0; j < N; ++j) {
      w0 += inverse[i][j] * z0[j];
      beta += inverse[i][j] * b0[j];
      gamma += inverse[i][j] * b1[j];
    }
    dw[i] = ModalIncrement(eigenvalue[i], inverse_eigenvalue[i], inverse_lagged[i], w0, beta, gamma, t, decay, lag_rate);
  }
  for (int r = 0; r < N; ++r) {
    Complex sum = 0.0;
    for (int i = 0; i < N; ++i) sum += vectors[r][i] * dw[i];
    z[r] += sum.real();
  }
  return z;
}

FreeSleeve::Tables FreeSleeve::Build(const Key& key) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double>& p = key.positions_m;
  const std::vector<double>& f = key.forces_N;
  Tables t{SegmentIndex(p), {}, {}, {}, true, true};
  std::vector<double> slopes;
  for (std::size_t i = 0; i <= p.size(); ++i) {
    Segment_ s{};
    s.lower_m = i == 0 ? -inf : p[i - 1];
    s.upper_m = i == p.size() ? inf : p[i];
    s.force_at_lower_N = i == 0 ? f.front() : f[i - 1];
    s.slope_N_per_m = i == 0 || i == p.size() ? 0.0 : (f[i] - f[i - 1]) / (p[i] - p[i - 1]);
    const auto known = std::find(slopes.begin(), slopes.end(), s.slope_N_per_m);
    s.modes = static_cast<std::size_t>(known - slopes.begin());
    if (known == slopes.end()) slopes.push_back(s.slope_N_per_m);
    t.segments.push_back(s);
  }
  const double mf = key.fork_mass_kg, ms = key.sleeve_mass_kg, k = key.stiffness_N_per_m, c = key.damping_N_s_per_m;
  const double mu_a = key.fork_viscous_N_s_per_m, mu_s = key.sleeve_friction_N_s_per_m;
  for (const double sigma : slopes) {
    const double sliding[4][4] = {{0.0, 1.0, 0.0, 0.0},
                                  {-k / mf, -(c + mu_a) / mf, k / mf, c / mf},
                                  {0.0, 0.0, 0.0, 1.0},
                                  {k / ms, c / ms, (sigma - k) / ms, -(c + mu_s) / ms}};
    const double stuck[2][2] = {{0.0, 1.0}, {(sigma - k) / ms, -(c + mu_s) / ms}};
    t.sliding.push_back(Diagonalise<4>(sliding, key.lag_rate_per_s));
    t.stuck.push_back(Diagonalise<2>(stuck, key.lag_rate_per_s));
    t.all_sliding_available = t.all_sliding_available && t.sliding.back().available;
    t.all_stuck_available = t.all_stuck_available && t.stuck.back().available;
  }
  return t;
}

FreeSleeve::FreeSleeve(const ForkParams& fork, const CouplingParams& coupling, double sleeve_mass_kg,
                       double sleeve_friction_N_s_per_m, const DetentTable& detent, const HydraulicsParams& hydraulics)
    : fork_mass_kg_(fork.mass_kg),
      sleeve_mass_kg_(sleeve_mass_kg),
      stiffness_N_per_m_(coupling.stiffness_N_per_m),
      coulomb_N_(fork.coulomb_friction_N),
      lag_rate_per_s_(1.0 / hydraulics.valve_time_constant_s) {
  // The closed forms depend on these parameters alone: built once per distinct set (every run of a
  // tuning case after its first takes them from the memo; the eigendecompositions were most of a
  // closed loop's construction).
  static Memo<Key, Tables> built(kKeptTables);
  tables_ = built.Get({fork.mass_kg, sleeve_mass_kg, coupling.stiffness_N_per_m, coupling.damping_N_s_per_m,
                       fork.viscous_friction_N_s_per_m, sleeve_friction_N_s_per_m, lag_rate_per_s_,
                       detent.positions_m, detent.forces_N},
                      Build);
}

bool FreeSleeve::available(std::size_t segment, bool fork_sliding) const {
  const std::size_t m = tables_->segments[segment].modes;
  return fork_sliding ? tables_->sliding[m].available : tables_->stuck[m].available;
}

FreeSleeve::Motion FreeSleeve::After(std::size_t segment, int direction, double t, double decay, double fork_m,
                                     double fork_m_per_s, double sleeve_m, double sleeve_m_per_s,
                                     double piston_constant_N, double piston_decaying_N, double sleeve_force_N) const {
  const Segment_& s = tables_->segments[segment];
  // The detent as σ·l_s + (F_lo − σ·l_lo) (beyond the table σ = 0 and F_lo the end value), with F_e.
  const double detent_offset_N =
      s.force_at_lower_N - (s.slope_N_per_m == 0.0 ? 0.0 : s.slope_N_per_m * s.lower_m) + sleeve_force_N;
  Motion out;
  if (direction == 0) {
    // The fork rests at fork_m: k_fs·l_f (its velocity is zero) is a constant force on the sleeve.
    const std::array<double, 2> z = tables_->stuck[s.modes].After(
        {sleeve_m, sleeve_m_per_s}, {0.0, (stiffness_N_per_m_ * fork_m + detent_offset_N) / sleeve_mass_kg_}, {0.0, 0.0},
        t, decay, lag_rate_per_s_);
    out.fork_position_m = fork_m;
    out.fork_velocity_m_per_s = 0.0;
    out.sleeve_position_m = z[0];
    out.sleeve_velocity_m_per_s = z[1];
    return out;
  }
  const std::array<double, 4> z = tables_->sliding[s.modes].After(
      {fork_m, fork_m_per_s, sleeve_m, sleeve_m_per_s},
      {0.0, (piston_constant_N - direction * coulomb_N_) / fork_mass_kg_, 0.0, detent_offset_N / sleeve_mass_kg_},
      {0.0, piston_decaying_N / fork_mass_kg_, 0.0, 0.0}, t, decay, lag_rate_per_s_);
  out.fork_position_m = z[0];
  out.fork_velocity_m_per_s = z[1];
  out.sleeve_position_m = z[2];
  out.sleeve_velocity_m_per_s = z[3];
  return out;
}

}  // namespace dctsync::sim::plant
