#include "optimize/calibration/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dctsync::optimize::calibration {

namespace {

constexpr double kZ95 = 1.959963984540054;  // the standard normal's 97.5 % quantile

// "a", "a and b", "a, b and c".
std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out;
}

// The parameters that make up the undetermined direction `v` (|v_j| ≥ 0.3, largest first) in words.
std::string DescribeDirection(const Eigen::VectorXd& v, const std::vector<std::string>& names) {
  std::vector<int> order(static_cast<std::size_t>(v.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(v[a]) > std::abs(v[b]); });
  std::vector<std::string> members;
  for (int j : order)
    if (members.empty() || std::abs(v[j]) >= 0.3) members.push_back(names[static_cast<std::size_t>(j)]);
  if (members.size() == 1)
    return members.front() + " is not determined by the data (its 95 % interval would be wider than its bounds)";
  return JoinNames(members) + " are only determined together (the data fix a combination of them, not each)";
}

}  // namespace

Uncertainty AnalyseUncertainty(const Eigen::MatrixXd& jacobian, const std::vector<double>& residuals,
                               const std::vector<std::string>& names) {
  Uncertainty out;
  const int n = static_cast<int>(jacobian.rows()), p = static_cast<int>(jacobian.cols());
  out.residuals = n;
  out.degrees_of_freedom = n - p;
  out.identifiable.assign(static_cast<std::size_t>(p), false);
  out.covariance = Eigen::MatrixXd::Zero(p, p);
  if (n <= p) {
    out.message = "fewer residuals (" + std::to_string(n) + ") than parameters + 1: no residual variance";
    return out;
  }
  double ssr = 0.0;
  for (double r : residuals) ssr += r * r;
  out.residual_variance = ssr / out.degrees_of_freedom;
  const double s = std::sqrt(out.residual_variance);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinV);
  const Eigen::VectorXd sigma = svd.singularValues();
  const Eigen::MatrixXd& v = svd.matrixV();
  out.singular_values.assign(sigma.data(), sigma.data() + sigma.size());
  const double largest = sigma.size() > 0 ? sigma[0] : 0.0;
  Eigen::VectorXd null_loading = Eigen::VectorXd::Zero(p);
  for (int k = 0; k < p; ++k) {
    const bool determined = sigma[k] > 1e-8 * largest && 2.0 * kZ95 * s < sigma[k];
    if (determined) {
      out.covariance += out.residual_variance / (sigma[k] * sigma[k]) * v.col(k) * v.col(k).transpose();
    } else {
      null_loading += v.col(k).cwiseAbs2();
      out.unidentifiable.push_back(DescribeDirection(v.col(k), names));
    }
  }
  for (int j = 0; j < p; ++j) {
    out.identifiable[static_cast<std::size_t>(j)] = null_loading[j] <= 0.1;
    if (!out.identifiable[static_cast<std::size_t>(j)]) {
      out.covariance.row(j).setZero();
      out.covariance.col(j).setZero();
    }
  }
  out.ok = true;
  out.message = out.unidentifiable.empty() ? "every parameter is determined by the data"
                                           : std::to_string(out.unidentifiable.size()) +
                                                 " parameter direction(s) are not determined by the data";
  return out;
}

}  // namespace dctsync::optimize::calibration
