#pragma once
// The `calibrate` section: measured logs (experiments), the plant leaves to fit, the solver.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/config/fields.hpp"

namespace dctsync::sim {

using config::Rule;

/// The signals a log can carry, named as the trace.csv columns (CONTRACTS.md "calibrate").
inline constexpr std::array<const char*, 10> kLogSignals = {
    "t_s",   "p1_req_Pa",       "p2_req_Pa",         "p1_Pa",
    "p2_Pa", "measured_position_m", "fork_position_m", "sleeve_position_m",
    "input_speed_rad_per_s", "oil_temperature_C"};

/// Returns the index of `signal` in kLogSignals, or -1.
int LogSignalIndex(const std::string& signal);

/// One text per log signal (column names, units); empty = not given.
struct SignalTexts {
  std::array<std::string, kLogSignals.size()> value{};

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    for (std::size_t i = 0; i < kLogSignals.size(); ++i) v.Text(kLogSignals[i], s.value[i]);
  }
};

/// One non-negative number per log signal in the signal's SI unit (noise σ, resolution); 0 = not given.
struct SignalNumbers {
  std::array<double, kLogSignals.size()> value{};

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    for (std::size_t i = 0; i < kLogSignals.size(); ++i) v.Number(kLogSignals[i], s.value[i], Rule::NonNegative());
  }
};

/// What produced a log: the whole plant driven by the logged pressure requests, or the input
/// shaft alone coasting down (no pressure, the sleeve in neutral) for the drag law.
enum class ExperimentKind { kOpenLoop, kCoastDown };

/// How a log's request columns are timed: the value on a row is the request in force over the
/// interval that ends at the row (as trace.csv records it: issued at the previous row's time), or
/// over the interval that starts at it (issued at the row's own time).
enum class RequestTiming { kUntilRow, kFromRow };

/// One measured log (a CSV file with a header row).
struct ExperimentParams {
  std::string file;  // relative paths are read from the working directory
  ExperimentKind kind = ExperimentKind::kOpenLoop;
  SignalTexts columns;  // signal -> CSV column; empty: the signal's own name
  SignalTexts units;    // signal -> the column's unit (e.g. "mm", "bar", "rpm", "ms"); empty: SI
  // The oil temperature of the run; unset: the log's oil_temperature_C column (its mean), else
  // scenario.oil_temperature_C.
  std::optional<double> oil_temperature_C;
  std::vector<std::string> fit = {"measured_position_m"};  // the signals whose error is fitted
  SignalNumbers noise;       // σ of each fitted signal's sensor noise, SI; required for every fitted signal
  SignalNumbers resolution;  // quantisation step of a signal, SI; adds step²/12 to its noise variance
  bool holdout = false;      // not fitted; its error before and after is reported
  RequestTiming request_timing = RequestTiming::kUntilRow;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("file", s.file);
    v.Choice("kind", s.kind,
             config::Choices<ExperimentKind>{{"open_loop", ExperimentKind::kOpenLoop},
                                             {"coast_down", ExperimentKind::kCoastDown}});
    v.Group("columns", s.columns);
    v.Group("units", s.units);
    v.Number("oil_temperature_C", s.oil_temperature_C, Rule::Between(-40.0, 150.0), "degC");
    v.Strings("fit", s.fit);
    v.Group("noise", s.noise);
    v.Group("resolution", s.resolution);
    v.Flag("holdout", s.holdout);
    v.Choice("request_timing", s.request_timing,
             config::Choices<RequestTiming>{{"until_row", RequestTiming::kUntilRow}, {"from_row", RequestTiming::kFromRow}});
  }
  void Check(const config::Checker& c) const;
};

/// One fitted plant leaf: a numeric leaf (the value is the leaf) or a numeric list such as the
/// detent table's forces (the value is a factor on every element, nominal 1).
struct CalibrateParameterParams {
  std::string path;
  double min = 0.0;
  double max = 0.0;
  bool log = false;                  // fit log(value): min must be > 0
  std::optional<double> prior_mean;  // a Gaussian prior adds ((value − mean)/std)² to the objective
  std::optional<double> prior_std;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("path", s.path);
    v.Number("min", s.min);
    v.Number("max", s.max);
    v.Flag("log", s.log);
    v.Number("prior_mean", s.prior_mean);
    v.Number("prior_std", s.prior_std, Rule::Positive());
  }
  void Check(const config::Checker& c) const;
};

/// How the weighted least-squares problem is solved (optimize/solver).
struct CalibrateSolverParams {
  // BOBYQA's quadratic models suit a smooth sum of squares; G_MLSL_LDS+LN_BOBYQA and ipopt also work.
  std::string algorithm = "nlopt:LN_BOBYQA";
  int max_evaluations = 4000;
  double max_time_s = 300.0;
  int multi_start = 3;   // the nominal plant, then Latin-hypercube starts in the bounds (seeded)
  int restarts = 2;
  int threads = 0;       // 0: all cores; results do not depend on it
  double xtol_rel = 1.0e-7;
  double ftol_rel = 1.0e-10;
  // Finite-difference step of the Jacobian on each parameter, relative to its box (or log box):
  // far above the event-location tolerance, small against the curvature of the residuals.
  double jacobian_relative_step = 1.0e-4;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Text("algorithm", s.algorithm);
    v.Integer("max_evaluations", s.max_evaluations, Rule::AtLeast(1));
    v.Number("max_time_s", s.max_time_s, Rule::Positive(), "s");
    v.Integer("multi_start", s.multi_start, Rule::Between(1, 1000));
    v.Integer("restarts", s.restarts, Rule::Between(0, 1000));
    v.Integer("threads", s.threads, Rule::NonNegative());
    v.Number("xtol_rel", s.xtol_rel, Rule::NonNegative());
    v.Number("ftol_rel", s.ftol_rel, Rule::NonNegative());
    v.Number("jacobian_relative_step", s.jacobian_relative_step, Rule::Between(1.0e-8, 0.1));
  }
};

/// The `calibrate` section (CONTRACTS.md "calibrate").
struct CalibrateParams {
  std::vector<ExperimentParams> experiments;
  // Empty: the default set of the experiments' kinds (optimize/calibration/default_parameters.hpp).
  std::vector<CalibrateParameterParams> parameters;
  CalibrateSolverParams solver;
  std::uint64_t seed = 0;  // 0: the top-level seed

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.List("experiments", s.experiments);
    v.List("parameters", s.parameters);
    v.Group("solver", s.solver);
    v.Integer("seed", s.seed);
  }
};

}  // namespace dctsync::sim
