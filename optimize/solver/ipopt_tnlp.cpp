#include "optimize/solver/ipopt_tnlp.hpp"

#include <cmath>
#include <cstring>
#include <exception>

#include "optimize/parallel/parallel_map.hpp"
#include "optimize/solver/finite_difference.hpp"

namespace dctsync::optimize {

namespace {
constexpr double kIpoptInfinity = 1e19;  // Ipopt's default nlp_lower/upper_bound_inf
}

// Every TNLP override runs its body through this guard: no exception may reach Ipopt.
#define DCTSYNC_IPOPT_GUARD(body)                          \
  try {                                                    \
    body                                                   \
  } catch (const std::exception& e) {                      \
    internal_error_ = e.what();                            \
    return false;                                          \
  } catch (...) {                                          \
    internal_error_ = "unknown exception";                 \
    return false;                                          \
  }

FiniteDifferenceTnlp::FiniteDifferenceTnlp(const Problem& problem, const Options& options,
                                           const VariableScaling& scaling,
                                           const std::vector<double>& start_point,
                                           StartRecorder& recorder)
    : problem_(problem),
      options_(options),
      scaling_(scaling),
      recorder_(recorder),
      start_u_(scaling.ToScaled(start_point)),
      n_(problem.Dimension()),
      m_(problem.num_constraints) {}

bool FiniteDifferenceTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                        Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = n_;
  m = m_;
  nnz_jac_g = n_ * m_;  // dense
  nnz_h_lag = 0;        // limited-memory Hessian
  index_style = C_STYLE;
  return true;
}

bool FiniteDifferenceTnlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                           Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (Ipopt::Index i = 0; i < n; ++i) {
    x_l[i] = std::fmax(scaling_.ScaledLower()[static_cast<std::size_t>(i)], -kIpoptInfinity);
    x_u[i] = std::fmin(scaling_.ScaledUpper()[static_cast<std::size_t>(i)], kIpoptInfinity);
  }
  for (Ipopt::Index j = 0; j < m; ++j) {
    g_l[j] = -kIpoptInfinity;
    g_u[j] = 0.0;  // g(x) <= 0
  }
  return true;
}

bool FiniteDifferenceTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                                              bool init_z, Ipopt::Number*, Ipopt::Number*,
                                              Ipopt::Index, bool init_lambda, Ipopt::Number*) {
  if (init_z || init_lambda) return false;  // never asked for with our options
  if (init_x)
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = start_u_[static_cast<std::size_t>(i)];
  return true;
}

bool FiniteDifferenceTnlp::SameAs(const std::vector<double>& cached, const Ipopt::Number* u) const {
  return std::memcmp(cached.data(), u, static_cast<std::size_t>(n_) * sizeof(double)) == 0;
}

const PointValue* FiniteDifferenceTnlp::Center(const Ipopt::Number* u) {
  if (have_center_ && SameAs(center_u_, u)) return &center_;
  if (!recorder_.CanEvaluate(1)) {
    if (!recorder_.MustStop()) recorder_.MarkBudgetSpent();
    return nullptr;
  }
  center_ = EvaluatePoint(problem_, scaling_.ToUser(u));
  center_u_.assign(u, u + n_);
  have_center_ = true;
  recorder_.Record(center_);
  return &center_;
}

const std::vector<double>* FiniteDifferenceTnlp::Derivatives(const Ipopt::Number* u) {
  if (have_derivatives_ && SameAs(derivatives_u_, u)) return &derivatives_;
  const PointValue* center = Center(u);
  if (center == nullptr) return nullptr;
  std::vector<double> uu(u, u + n_);
  const FiniteDifferenceStencil stencil(uu, scaling_.ScaledLower(), scaling_.ScaledUpper(),
                                        options_.central_differences, options_.fd_relative_step);
  const auto& points = stencil.Points();
  const int k = static_cast<int>(points.size());
  if (!recorder_.CanEvaluate(k)) {
    // Not enough budget for a whole gradient: evaluate none of it and stop.
    if (!recorder_.MustStop()) recorder_.MarkBudgetSpent();
    return nullptr;
  }
  // The user's functions run concurrently; recording happens afterwards in index order, so the
  // history and the best point do not depend on the thread count.
  std::vector<PointValue> results = ParallelMap(
      points.size(),
      [&](std::size_t i) { return EvaluatePoint(problem_, scaling_.ToUser(points[i].data())); },
      options_.threads);
  std::vector<std::vector<double>> values(points.size());
  std::vector<bool> ok(points.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    recorder_.Record(results[i]);
    ok[i] = !results[i].failed;
    values[i].push_back(results[i].objective);
    values[i].insert(values[i].end(), results[i].constraints.begin(), results[i].constraints.end());
  }
  std::vector<double> c{center->objective};
  c.insert(c.end(), center->constraints.begin(), center->constraints.end());
  if (!stencil.Combine(c, !center->failed, values, ok, derivatives_)) {
    have_derivatives_ = false;
    return nullptr;
  }
  derivatives_u_ = std::move(uu);
  have_derivatives_ = true;
  return &derivatives_;
}

bool FiniteDifferenceTnlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool,
                                  Ipopt::Number& obj_value) {
  DCTSYNC_IPOPT_GUARD({
    const PointValue* v = Center(x);
    if (v == nullptr || v->failed) return false;  // Ipopt cuts the step back
    obj_value = v->objective;
    return true;
  })
}

bool FiniteDifferenceTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m,
                                  Ipopt::Number* g) {
  DCTSYNC_IPOPT_GUARD({
    const PointValue* v = Center(x);
    if (v == nullptr || v->failed) return false;
    for (Ipopt::Index j = 0; j < m; ++j) g[j] = v->constraints[static_cast<std::size_t>(j)];
    return true;
  })
}

bool FiniteDifferenceTnlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                                       Ipopt::Number* grad_f) {
  DCTSYNC_IPOPT_GUARD({
    const std::vector<double>* d = Derivatives(x);
    if (d == nullptr) return false;
    for (Ipopt::Index i = 0; i < n; ++i) grad_f[i] = (*d)[static_cast<std::size_t>(i)];
    return true;
  })
}

bool FiniteDifferenceTnlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
                                      Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                      Ipopt::Number* values) {
  DCTSYNC_IPOPT_GUARD({
    if (values == nullptr) {  // structure: dense, row-major
      for (Ipopt::Index j = 0; j < m; ++j)
        for (Ipopt::Index i = 0; i < n; ++i) {
          iRow[j * n + i] = j;
          jCol[j * n + i] = i;
        }
      return true;
    }
    const std::vector<double>* d = Derivatives(x);
    if (d == nullptr) return false;
    // Rows 1..m of the derivative matrix are the constraints.
    for (Ipopt::Index k = 0; k < n * m; ++k) values[k] = (*d)[static_cast<std::size_t>(n + k)];
    return true;
  })
}

void FiniteDifferenceTnlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index,
                                             const Ipopt::Number*, const Ipopt::Number*,
                                             const Ipopt::Number*, Ipopt::Index,
                                             const Ipopt::Number*, const Ipopt::Number*,
                                             Ipopt::Number, const Ipopt::IpoptData*,
                                             Ipopt::IpoptCalculatedQuantities*) {
  // The best point comes from the recorder (it saw every evaluation), not from Ipopt's x.
  final_status_ = status;
}

bool FiniteDifferenceTnlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number,
                                                 Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                                 Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                                 Ipopt::Number, Ipopt::Index,
                                                 const Ipopt::IpoptData*,
                                                 Ipopt::IpoptCalculatedQuantities*) {
  // Returning false makes Ipopt stop with User_Requested_Stop: budget, time, callback, or a
  // callback exception recorded by the recorder.
  return !recorder_.MustStop();
}

#undef DCTSYNC_IPOPT_GUARD

}  // namespace dctsync::optimize
