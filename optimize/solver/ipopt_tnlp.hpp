#pragma once
// The Ipopt TNLP of a Problem on scaled variables, with finite-difference derivatives.

#include <IpTNLP.hpp>

#include <vector>

#include "optimize/solver/evaluation.hpp"
#include "optimize/solver/options.hpp"
#include "optimize/solver/problem.hpp"
#include "optimize/solver/scaling.hpp"

namespace dctsync::optimize {

/// Ipopt's view of a Problem: dense Jacobian, no Hessian (limited-memory), evaluations recorded
/// in a StartRecorder. Every method catches all exceptions (none reach Ipopt) and returns false.
class FiniteDifferenceTnlp final : public Ipopt::TNLP {
 public:
  /// Wraps the problem for one start beginning at start_point (user units).
  FiniteDifferenceTnlp(const Problem& problem, const Options& options,
                       const VariableScaling& scaling, const std::vector<double>& start_point,
                       StartRecorder& recorder);

  /// Returns the SolverReturn given to finalize_solution (UNASSIGNED before).
  Ipopt::SolverReturn FinalStatus() const { return final_status_; }
  /// Returns the message of the last internal error caught in a callback ("" if none).
  const std::string& InternalError() const { return internal_error_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  // Returns the values at scaled point u (cached), nullptr if the budget refuses it.
  const PointValue* Center(const Ipopt::Number* u);
  // Returns the (1+m) x n derivative matrix at u (cached), nullptr if it cannot be formed.
  const std::vector<double>* Derivatives(const Ipopt::Number* u);
  bool SameAs(const std::vector<double>& cached, const Ipopt::Number* u) const;

  const Problem& problem_;
  const Options& options_;
  const VariableScaling& scaling_;
  StartRecorder& recorder_;
  std::vector<double> start_u_;
  int n_, m_;

  bool have_center_ = false;
  std::vector<double> center_u_;
  PointValue center_;
  bool have_derivatives_ = false;
  std::vector<double> derivatives_u_;
  std::vector<double> derivatives_;

  Ipopt::SolverReturn final_status_ = Ipopt::UNASSIGNED;
  std::string internal_error_;
};

}  // namespace dctsync::optimize
