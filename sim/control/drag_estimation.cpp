#include "sim/control/drag_estimation.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include "sim/params/memo.hpp"

namespace dctsync::sim {

namespace {
// Distinct (plant drag, fit grid) pairs whose fits are kept: every case of a tuning set or a sweep
// over non-drag parameters shares one.
constexpr std::size_t kKeptDragFits = 64;

double Horner(const std::array<double, 5>& c, double x) {
  double y = 0.0;
  for (int j = 4; j >= 0; --j) y = y * x + c[static_cast<std::size_t>(j)];
  return y;
}
}  // namespace

double DragModel::K(double temperature_C) const { return Horner(c_k, temperature_C); }
double DragModel::M(double temperature_C) const { return Horner(c_m, temperature_C); }

double AffineDragTorque(double k_N_m_s, double m_N_m, double speed_rad_per_s) {
  const double sign = speed_rad_per_s > 0 ? 1.0 : (speed_rad_per_s < 0 ? -1.0 : 0.0);
  return k_N_m_s * speed_rad_per_s + sign * m_N_m;
}

double DragModel::TorqueAt(double speed_rad_per_s, double temperature_C) const {
  return AffineDragTorque(K(temperature_C), M(temperature_C), speed_rad_per_s);
}

std::array<double, 2> FitAffine(const std::vector<double>& speeds, const std::vector<double>& torques) {
  if (speeds.size() != torques.size() || speeds.size() < 2)
    throw std::invalid_argument("FitAffine: needs at least 2 (speed, torque) pairs of equal count");
  const Eigen::Index n = static_cast<Eigen::Index>(speeds.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, 0) = speeds[static_cast<std::size_t>(i)];
    a(i, 1) = 1.0;
    b(i) = torques[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector2d x = a.colPivHouseholderQr().solve(b);
  return {x(0), x(1)};
}

std::array<double, 5> FitQuartic(const std::vector<double>& t, const std::vector<double>& v) {
  if (t.size() != v.size() || t.size() < 5)
    throw std::invalid_argument("FitQuartic: needs at least 5 (temperature, value) pairs of equal count");
  double lo = t.front(), hi = t.front();
  for (double x : t) { lo = std::min(lo, x); hi = std::max(hi, x); }
  const double centre = 0.5 * (lo + hi);
  const double scale = hi > lo ? 0.5 * (hi - lo) : 1.0;
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd a(n, 5);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = (t[static_cast<std::size_t>(i)] - centre) / scale;
    double p = 1.0;
    for (int j = 0; j < 5; ++j) { a(i, j) = p; p *= s; }
    b(i) = v[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd d = a.colPivHouseholderQr().solve(b);
  // Expand Σ d_j ((τ − c)/h)^j into Σ c_j τ^j.
  std::array<double, 5> c{};
  for (int j = 0; j < 5; ++j) {
    const double dj = d(j) / std::pow(scale, j);
    // (τ − centre)^j = Σ_i binom(j, i) τ^i (−centre)^{j−i}
    double binom = 1.0;
    for (int i = 0; i <= j; ++i) {
      if (i > 0) binom = binom * (j - i + 1) / i;
      c[static_cast<std::size_t>(i)] += dj * binom * std::pow(-centre, j - i);
    }
  }
  return c;
}

DragModel FitDragModel(const std::function<double(double, double)>& truth, const DragFitParams& g) {
  std::vector<double> temperatures, ks, ms, speeds, torques;
  for (int i = 0; i < g.speed_points; ++i)
    speeds.push_back(g.speed_min_rad_per_s +
                     (g.speed_max_rad_per_s - g.speed_min_rad_per_s) * i / std::max(1, g.speed_points - 1));
  for (int j = 0; j < g.temperature_points; ++j) {
    const double tau = g.temperature_min_C +
                       (g.temperature_max_C - g.temperature_min_C) * j / std::max(1, g.temperature_points - 1);
    torques.clear();
    for (double w : speeds) torques.push_back(truth(w, tau));
    const auto km = FitAffine(speeds, torques);
    temperatures.push_back(tau);
    ks.push_back(km[0]);
    ms.push_back(km[1]);
  }
  DragModel model;
  model.c_k = FitQuartic(temperatures, ks);
  model.c_m = FitQuartic(temperatures, ms);
  return model;
}

DragModel FitDragModel(const DragParams& drag, const DragFitParams& grid) {
  // A fit depends on these two parameter sets alone: computed once per distinct pair.
  static Memo<std::pair<DragParams, DragFitParams>, DragModel> fits(kKeptDragFits);
  return *fits.Get({drag, grid}, [](const std::pair<DragParams, DragFitParams>& key) {
    return FitDragModel([&key](double w, double tau) { return key.first.TorqueAt(w, tau); }, key.second);
  });
}

}  // namespace dctsync::sim
