#pragma once
// Gauss–Newton uncertainty and identifiability of a least-squares fit at its optimum.
//
// With J the Jacobian of the weighted residuals r on the box-scaled parameters u (each
// parameter's box, or log box, mapped to [0, 1]) and J = U Σ Vᵀ, the covariance is
// s²·V Σ⁻² Vᵀ, s² = Σ r²/(N − p) (the residual variance, ≈ 1 when the noise σ are right).
// A direction v_k the data cannot determine is one whose 95 % interval, 2·1.96·s/σ_k, is wider
// than the whole box (or σ_k < 1e-8·σ_max: numerically zero); it is left out of the covariance
// (a pseudo-inverse), and a parameter that loads on such directions (Σ v_jk² > 0.1) is reported
// as not identifiable, with no standard error.

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace dctsync::optimize::calibration {

/// What the Jacobian at the optimum says about the estimates (in box-scaled units).
struct Uncertainty {
  bool ok = false;
  std::string message = "not run";
  int residuals = 0;
  int degrees_of_freedom = 0;            // N − p
  double residual_variance = 0.0;        // s²
  std::vector<double> singular_values;   // of J, descending
  Eigen::MatrixXd covariance;            // p × p on u, zero rows/columns for unidentifiable parameters
  std::vector<bool> identifiable;
  std::vector<std::string> unidentifiable;  // each undetermined direction in words
};

/// Analyses the N × p Jacobian `jacobian` (on u) with the residuals `residuals` at the optimum;
/// `names` name the parameters in the sentences. A numerical outcome (N ≤ p) is ok = false.
Uncertainty AnalyseUncertainty(const Eigen::MatrixXd& jacobian, const std::vector<double>& residuals,
                               const std::vector<std::string>& names);

}  // namespace dctsync::optimize::calibration
