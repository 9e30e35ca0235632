#include "optimize/calibration/calibration_run.hpp"

#include <chrono>
#include <cmath>

#include "optimize/calibration/default_parameters.hpp"
#include "optimize/calibration/residual_model.hpp"
#include "optimize/parallel/parallel_map.hpp"
#include "optimize/solver/finite_difference.hpp"
#include "optimize/solver/optimizer.hpp"
#include "optimize/solver/scaling.hpp"
#include "sim/config/format.hpp"
#include "sim/config/input_error.hpp"

namespace dctsync::optimize::calibration {

namespace {

constexpr double kZ95 = 1.959963984540054;

// The fit works on x = log θ for log-scaled parameters, on θ otherwise.
double ToFit(const BoundParameter& p, double theta) { return p.spec.log ? std::log(theta) : theta; }
double FromFit(const BoundParameter& p, double x) { return p.spec.log ? std::exp(x) : x; }

std::vector<double> Theta(const CalibrationParameters& parameters, const std::vector<double>& x) {
  std::vector<double> theta(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) theta[i] = FromFit(parameters.parameters()[i], x[i]);
  return theta;
}

Problem MakeProblem(const CalibrationParameters& parameters, const ResidualModel& model) {
  Problem problem;
  for (const auto& p : parameters.parameters()) {
    problem.lower.push_back(ToFit(p, p.spec.min));
    problem.upper.push_back(ToFit(p, p.spec.max));
    problem.start.push_back(ToFit(p, p.nominal));
    problem.scale.push_back(problem.upper.back() - problem.lower.back());
    problem.variable_names.push_back(p.spec.path);
  }
  problem.objective = [&parameters, &model](const std::vector<double>& x) {
    std::vector<double> r;
    if (!model.Residuals(Theta(parameters, x), r)) return std::numeric_limits<double>::quiet_NaN();
    double chi2 = 0.0;
    for (double v : r) chi2 += v * v;
    return chi2;
  };
  return problem;
}

Options SolverOptions(const config::Config& base, const ProgressCallback& progress) {
  const auto& s = base.calibrate.solver;
  Options o;
  o.algorithm = s.algorithm;
  o.max_evaluations = s.max_evaluations;
  o.max_time_s = s.max_time_s;
  o.multi_start = s.multi_start;
  o.restarts = s.restarts;
  o.threads = s.threads;
  o.xtol_rel = s.xtol_rel;
  o.ftol_rel = s.ftol_rel;
  o.seed = base.calibrate.seed != 0 ? base.calibrate.seed : base.seed;
  o.record_history = false;
  o.progress = progress;
  return o;
}

// The Jacobian of the residuals on the box-scaled parameters u at `x`, by the solver's central
// finite-difference stencil (one-sided at a bound); false when it cannot be formed.
bool Jacobian(const Problem& problem, const CalibrationParameters& parameters, const ResidualModel& model,
              const std::vector<double>& x, double relative_step, int threads, const std::vector<double>& center,
              Eigen::MatrixXd& jacobian) {
  const VariableScaling scaling(problem);
  const FiniteDifferenceStencil stencil(scaling.ToScaled(x), scaling.ScaledLower(), scaling.ScaledUpper(), true,
                                        relative_step);
  const auto& points = stencil.Points();
  struct Point {
    bool ok;
    std::vector<double> r;
  };
  const auto values = ParallelMap(
      points.size(),
      [&](std::size_t k) {
        Point p;
        p.ok = model.Residuals(Theta(parameters, scaling.ToUser(points[k].data())), p.r);
        return p;
      },
      threads);
  std::vector<std::vector<double>> rows;
  std::vector<bool> ok;
  for (const auto& v : values) rows.push_back(v.r), ok.push_back(v.ok);
  std::vector<double> derivative;
  if (!stencil.Combine(center, true, rows, ok, derivative)) return false;
  const auto n = static_cast<Eigen::Index>(center.size()), p = static_cast<Eigen::Index>(x.size());
  jacobian = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(derivative.data(), n, p);
  return true;
}

double SumOfSquares(const std::vector<double>& r) {
  double sum = 0.0;
  for (double v : r) sum += v * v;
  return sum;
}

// Levenberg–Marquardt steps on the box-scaled parameters from the solver's point `x` (user
// units), with the finite-difference Jacobian: the solvers' models stall on the small jumps that
// located events leave in a sampled simulation, where the least-squares structure still points
// the way. Returns the improved point (the same when no step lowers χ²); `steps` counts the
// accepted ones.
std::vector<double> Polish(const Problem& problem, const CalibrationParameters& parameters, const ResidualModel& model,
                           std::vector<double> x, double relative_step, int threads, int& steps) {
  const VariableScaling scaling(problem);
  std::vector<double> r;
  if (!model.Residuals(Theta(parameters, x), r)) return x;
  double chi2 = SumOfSquares(r), lambda = 1e-3;
  for (int iteration = 0; iteration < 50 && lambda < 1e12; ++iteration) {
    Eigen::MatrixXd j;
    if (!Jacobian(problem, parameters, model, x, relative_step, threads, r, j)) break;
    const Eigen::Map<const Eigen::VectorXd> residual(r.data(), static_cast<Eigen::Index>(r.size()));
    const Eigen::MatrixXd normal = j.transpose() * j;
    const Eigen::VectorXd gradient = j.transpose() * residual;
    bool accepted = false;
    while (!accepted && lambda < 1e12) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += lambda * normal.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
      std::vector<double> u = scaling.ToScaled(x);
      for (std::size_t i = 0; i < u.size(); ++i) u[i] += step[static_cast<Eigen::Index>(i)];
      const std::vector<double> trial = scaling.ToUser(u.data());
      std::vector<double> r_trial;
      if (model.Residuals(Theta(parameters, trial), r_trial) && SumOfSquares(r_trial) < chi2) {
        const double gain = chi2 - SumOfSquares(r_trial);
        x = trial, r = std::move(r_trial), chi2 -= gain, lambda = std::max(lambda / 3.0, 1e-9), ++steps;
        accepted = true;
        if (gain < 1e-10 * chi2) return x;
      } else {
        lambda *= 4.0;
      }
    }
  }
  return x;
}

std::vector<SignalFit> FitSignals(const Experiment& e, const SimulatedRun& before, const SimulatedRun& after) {
  std::vector<SignalFit> out;
  for (const char* name : {"p1_Pa", "p2_Pa", "measured_position_m", "fork_position_m", "sleeve_position_m",
                           "input_speed_rad_per_s"}) {
    const std::string signal = name;
    if (!e.log.Has(signal)) continue;
    SignalFit f;
    f.signal = signal;
    f.fitted = !e.params.holdout && std::find(e.params.fit.begin(), e.params.fit.end(), signal) != e.params.fit.end();
    for (double v : e.log.Signal(signal)) f.samples += std::isfinite(v) ? 1 : 0;
    f.rms_before = RmsError(before.Signal(signal), e.log.Signal(signal));
    f.rms_after = RmsError(after.Signal(signal), e.log.Signal(signal));
    out.push_back(f);
  }
  return out;
}

}  // namespace

std::vector<Experiment> LoadExperiments(const config::Config& base) {
  std::vector<Experiment> experiments;
  bool any_fitted = false;
  for (std::size_t i = 0; i < base.calibrate.experiments.size(); ++i) {
    const auto& params = base.calibrate.experiments[i];
    const std::string field = "calibrate.experiments[" + std::to_string(i) + "]";
    experiments.push_back(MakeExperiment(params, field, ReadMeasuredLog(params, field), base));
    const auto& t = experiments.back().log.t_s;
    const double steps = (t.back() - t.front()) / base.simulation.max_step_s;
    if (steps > sim::kMaxSimulationSteps)
      throw config::InputError(field + ": the log " + params.file + " spans " + config::FormatNumber(t.back() - t.front()) +
                               " s, over simulation.max_step_s = " + config::FormatNumber(base.simulation.max_step_s) +
                               " s asks for " + config::FormatNumber(steps) + " integration steps; must be <= " +
                               config::FormatNumber(sim::kMaxSimulationSteps) + " (the limit on simulation steps)");
    any_fitted = any_fitted || !params.holdout;
  }
  if (!any_fitted)
    throw config::InputError("calibrate.experiments: no experiment to fit; list at least one log that is not holdout");
  return experiments;
}

std::vector<sim::CalibrateParameterParams> ParametersToFit(const config::Config& base,
                                                           const std::vector<Experiment>& experiments) {
  if (!base.calibrate.parameters.empty()) return base.calibrate.parameters;
  bool open_loop = false, coast_down = false;
  for (const auto& e : experiments)
    if (!e.params.holdout) (e.params.kind == sim::ExperimentKind::kOpenLoop ? open_loop : coast_down) = true;
  return DefaultParameters(base, open_loop, coast_down);
}

CalibrationResult RunCalibration(const config::Config& base, const CalibrationParameters& parameters,
                                 const std::vector<Experiment>& experiments, const ProgressCallback& progress) {
  const auto started = std::chrono::steady_clock::now();
  CalibrationResult result;
  std::vector<Experiment> fitted;
  for (const auto& e : experiments)
    if (!e.params.holdout) fitted.push_back(e);
  if (fitted.empty()) throw config::InputError("calibrate.experiments: no experiment to fit; list one that is not holdout");
  if (parameters.size() == 0) throw config::InputError("calibrate.parameters: nothing to fit");
  const ResidualModel model(base, std::move(fitted), parameters);
  const Problem problem = MakeProblem(parameters, model);
  const Options options = SolverOptions(base, progress);
  result.seed = options.seed;
  result.residuals = static_cast<int>(model.size());
  try {
    result.solver = Minimize(problem, options);
  } catch (const std::invalid_argument& e) {
    throw config::InputError(std::string("calibrate.solver: ") + e.what());
  }
  const std::vector<double> nominal = parameters.Nominal();
  result.objective_before = problem.objective(problem.start);
  const auto& solver = base.calibrate.solver;
  const std::vector<double> x = Polish(problem, parameters, model, result.solver.x.empty() ? problem.start : result.solver.x,
                                       solver.jacobian_relative_step, solver.threads, result.polish_steps);
  const std::vector<double> theta = Theta(parameters, x);

  std::vector<double> center;
  const bool center_ok = model.Residuals(theta, center);
  result.objective_after = SumOfSquares(center);
  Eigen::MatrixXd jacobian;
  std::vector<std::string> names;
  for (const auto& p : parameters.parameters()) names.push_back(p.spec.path);
  if (!center_ok) {
    result.uncertainty.message = "the simulation failed at the optimum: no Jacobian";
  } else if (!Jacobian(problem, parameters, model, x, solver.jacobian_relative_step, solver.threads, center, jacobian)) {
    result.uncertainty.message = "a finite-difference point of the Jacobian failed on both sides";
  } else {
    result.uncertainty = AnalyseUncertainty(jacobian, center, names);
  }

  const auto& u = result.uncertainty;
  const std::size_t n = parameters.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = parameters.parameters()[i];
    ParameterEstimate e;
    e.path = p.spec.path;
    e.is_factor = p.is_factor;
    e.nominal = nominal[i];
    e.value = theta[i];
    const double box_position = (x[i] - problem.lower[i]) / problem.scale[i];
    e.at_bound = box_position < 1e-6 || box_position > 1.0 - 1e-6;
    e.identifiable = u.ok && u.identifiable[i];
    e.ci95_low = p.spec.min;
    e.ci95_high = p.spec.max;
    if (e.identifiable) {
      const double se_x = problem.scale[i] * std::sqrt(u.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
      e.std_error = p.spec.log ? e.value * se_x : se_x;
      e.ci95_low = FromFit(p, x[i] - kZ95 * se_x);
      e.ci95_high = FromFit(p, x[i] + kZ95 * se_x);
    }
    result.estimates.push_back(e);
  }
  result.correlation.assign(n, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (result.estimates[i].identifiable && result.estimates[j].identifiable) {
        const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
        result.correlation[i][j] = u.covariance(a, b) / std::sqrt(u.covariance(a, a) * u.covariance(b, b));
      }

  const config::Config calibrated = parameters.Apply(base, theta);
  result.calibrated_leaves = parameters.LeavesJson(calibrated);
  const auto runs = ParallelMap(
      experiments.size(),
      [&](std::size_t i) {
        ExperimentFit f{experiments[i], {}, SimulateExperiment(base, experiments[i]),
                        SimulateExperiment(calibrated, experiments[i])};
        f.signals = FitSignals(f.experiment, f.before, f.after);
        return f;
      },
      base.calibrate.solver.threads);
  result.experiments = runs;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace dctsync::optimize::calibration
