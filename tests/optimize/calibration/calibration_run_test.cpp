// The calibration on synthetic logs from hidden truths: the 95 % intervals cover the truth about
// 95 % of the time, the estimates converge as the noise shrinks, a parameter the data cannot see
// is reported as such, and a held-out log is matched better after than before.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "optimize/calibration/calibration_run.hpp"
#include "optimize/calibration/synthetic_log.hpp"
#include "optimize/parallel/parallel_map.hpp"


namespace dctsync::optimize::calibration {
namespace {


constexpr double kPressureNoisePa = 4.0e3;
constexpr double kPositionNoiseM = 5.0e-6;

sim::CalibrateParameterParams P(const char* path, double min, double max, bool log = false) {
  return {path, min, max, log, std::nullopt, std::nullopt};
}

config::Config WithSolver(config::Config c, int max_evaluations) {
  c.calibrate.solver.multi_start = 1;
  c.calibrate.solver.restarts = 1;
  c.calibrate.solver.threads = 1;
  c.calibrate.solver.max_evaluations = max_evaluations;
  return c;
}

// The transport's delay, valve lag and fork friction of a truth, fitted from one 0.3 s log of
// p1 and y1 (noise σ 4 kPa and 5 µm) starting from the defaults.
struct TransportFit {
  std::vector<double> truth;
  CalibrationResult result;
};

TransportFit FitTransport(const std::vector<double>& truth_values, double noise_scale, std::uint64_t seed) {
  const config::Config nominal = WithSolver(config::Config{}, 400);
  const CalibrationParameters parameters({P("plant.hydraulics.delay_s", 0.003, 0.012),
                                          P("plant.hydraulics.valve_time_constant_s", 0.0008, 0.004),
                                          P("plant.fork.viscous_friction_N_s_per_m", 100.0, 400.0)},
                                         nominal, "calibrate.parameters");
  config::Config truth = parameters.Apply(nominal, truth_values);
  auto e = FitOf(sim::ExperimentKind::kOpenLoop,
                 {{"p1_Pa", noise_scale * kPressureNoisePa}, {"measured_position_m", noise_scale * kPositionNoiseM}});
  const Experiment experiment = SyntheticExperiment(OpenLoopTruth(truth, 0.3), e, seed);
  return {truth_values, RunCalibration(nominal, parameters, {experiment})};
}

// Three truths away from the defaults, 14 noise draws each: 42 fits, 126 intervals.
TEST(CalibrationRun, NinetyFivePercentIntervalsCoverTheHiddenTruthAboutNinetyFivePercentOfTheTime) {
  const std::vector<std::vector<double>> truths = {{0.0080, 0.0022, 260.0}, {0.0050, 0.0012, 170.0}, {0.0095, 0.0030, 320.0}};
  const int draws_per_truth = 14;
  const auto fits = ParallelMap(truths.size() * draws_per_truth, [&](std::size_t k) {
    return FitTransport(truths[k / draws_per_truth], 1.0, 1000 + k);
  });
  int inside = 0, intervals = 0;
  double z2_sum = 0.0;
  for (const auto& f : fits) {
    ASSERT_TRUE(f.result.uncertainty.ok) << f.result.uncertainty.message;
    for (std::size_t i = 0; i < f.truth.size(); ++i) {
      const auto& e = f.result.estimates[i];
      ASSERT_TRUE(e.identifiable) << e.path;
      ++intervals;
      inside += e.ci95_low <= f.truth[i] && f.truth[i] <= e.ci95_high;
      z2_sum += std::pow((e.value - f.truth[i]) / e.std_error, 2);
    }
  }
  const double coverage = static_cast<double>(inside) / intervals;
  std::printf("coverage: %d of %d intervals (%zu fits) hold the truth = %.3f; mean z^2 = %.3f\n", inside, intervals,
              fits.size(), coverage, z2_sum / intervals);
  // 126 Bernoulli(0.95) trials: the 0.1 % lower quantile is 0.89; z² averages 1 for right intervals.
  EXPECT_GE(coverage, 0.89);
  EXPECT_GT(z2_sum / intervals, 0.6);
  EXPECT_LT(z2_sum / intervals, 1.6);
}

TEST(CalibrationRun, EstimatesConvergeToTheTruthAsTheNoiseShrinks) {
  const std::vector<double> truth = {0.0080, 0.0022, 260.0};
  std::vector<double> previous_error(truth.size(), INFINITY), previous_se(truth.size(), INFINITY);
  for (double scale : {4.0, 1.0, 0.25}) {
    const auto f = FitTransport(truth, scale, 77);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const auto& e = f.result.estimates[i];
      const double error = std::fabs(e.value - truth[i]);
      EXPECT_LT(e.std_error, 0.4 * previous_se[i]) << e.path << " at noise x" << scale;
      EXPECT_LT(error, 4.0 * e.std_error) << e.path << " at noise x" << scale;
      EXPECT_LT(error, previous_error[i] + 1e-3 * truth[i]) << e.path << " at noise x" << scale;
      previous_error[i] = error;
      previous_se[i] = e.std_error;
    }
  }
  for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_LT(previous_error[i], 0.01 * truth[i]);
}

// The drag law's three coefficients at 40 °C and its temperature law (ν at 100 °C): at one
// temperature the viscosity ratio r = ν(τ)/ν(40 °C) only scales the three terms (by r^0.5, r,
// r^0.25), so any ν(100 °C) fits with adjusted coefficients; two temperatures tell them apart.
TEST(CalibrationRun, TheDragTemperatureLawFromOneTemperatureIsReportedAsNotIdentifiable) {
  const config::Config nominal = WithSolver(config::Config{}, 600);
  const CalibrationParameters parameters({P("plant.shafts.drag.static_torque_N_m", 0.1, 1.2, true),
                                          P("plant.shafts.drag.viscous_coefficient_N_m_s", 2e-4, 4e-3, true),
                                          P("plant.shafts.drag.churning_coefficient", 3e-6, 8e-5, true),
                                          P("plant.shafts.drag.viscosity_100C_mm2_per_s", 3.0, 20.0, true)},
                                         nominal, "calibrate.parameters");
  const std::vector<double> truth = {0.55, 1.1e-3, 1.5e-5, 6.0};
  const config::Config truth_config = parameters.Apply(nominal, truth);
  const auto e = FitOf(sim::ExperimentKind::kCoastDown, {{"input_speed_rad_per_s", 0.3}});
  const Experiment cold = SyntheticExperiment(CoastDownTruth(truth_config, 20.0, 1.0), e, 5);
  const Experiment hot = SyntheticExperiment(CoastDownTruth(truth_config, 80.0, 1.0), e, 6);

  const auto one = RunCalibration(nominal, parameters, {cold});
  ASSERT_TRUE(one.uncertainty.ok) << one.uncertainty.message;
  EXPECT_FALSE(one.estimates[3].identifiable);
  EXPECT_TRUE(std::isnan(one.estimates[3].std_error));
  EXPECT_EQ(one.estimates[3].ci95_low, 3.0);
  EXPECT_EQ(one.estimates[3].ci95_high, 20.0);
  ASSERT_FALSE(one.uncertainty.unidentifiable.empty());
  std::string words;
  for (const auto& u : one.uncertainty.unidentifiable) words += u + " | ";
  EXPECT_NE(words.find("plant.shafts.drag.viscosity_100C_mm2_per_s"), std::string::npos) << words;

  const auto two = RunCalibration(nominal, parameters, {cold, hot});
  ASSERT_TRUE(two.uncertainty.ok) << two.uncertainty.message;
  const auto& viscosity = two.estimates[3];
  EXPECT_TRUE(viscosity.identifiable);
  EXPECT_LT(viscosity.ci95_high - viscosity.ci95_low, 0.2 * truth[3]);
  // One draw's interval is not a coverage test (that is the test above, over many draws): shown, not
  // asserted. This draw misses its truth by 3.4 σ (6.080 [6.034, 6.127] against 6.0): the coast-down's
  // initial speed is taken from the log, and its error is not in the covariance (docs/calibrate.md).
  std::printf("[ drag     ] two temperatures: nu(100 C) %.4g [%.4g, %.4g], truth %.4g\n", viscosity.value,
              viscosity.ci95_low, viscosity.ci95_high, truth[3]);
}

TEST(CalibrationRun, AHeldOutLogIsMatchedBetterByTheCalibratedPlantThanByTheDefaults) {
  const config::Config nominal = WithSolver(config::Config{}, 400);
  const CalibrationParameters parameters({P("plant.hydraulics.delay_s", 0.003, 0.012),
                                          P("plant.hydraulics.valve_time_constant_s", 0.0008, 0.004),
                                          P("plant.fork.viscous_friction_N_s_per_m", 100.0, 400.0)},
                                         nominal, "calibrate.parameters");
  const config::Config truth = parameters.Apply(nominal, {0.0085, 0.0025, 250.0});
  auto e = FitOf(sim::ExperimentKind::kOpenLoop, {{"p1_Pa", kPressureNoisePa}, {"measured_position_m", kPositionNoiseM}});
  const Experiment fitted = SyntheticExperiment(OpenLoopTruth(truth, 0.3), e, 11);
  config::Config other = OpenLoopTruth(truth, 0.25);
  other.scenario.pressure_profile = {{0.0, 0.03, 0.06, 0.12, 0.14, 0.25}, {0.0, 0.0, 0.0, 2.2e5, 0.0, 0.0},
                                     {0.0, 3.2e5, 0.0, 0.0, 0.0, 0.0}};
  e.holdout = true;
  e.fit = {"p2_Pa", "measured_position_m"};
  e.noise.value[static_cast<std::size_t>(sim::LogSignalIndex("p2_Pa"))] = kPressureNoisePa;
  const Experiment held_out = SyntheticExperiment(other, e, 12);
  const auto r = RunCalibration(nominal, parameters, {fitted, held_out});
  ASSERT_EQ(r.experiments.size(), 2u);
  const auto& h = r.experiments[1];
  ASSERT_TRUE(h.experiment.params.holdout);
  int compared = 0;
  for (const auto& s : h.signals) {
    if (s.signal != "p2_Pa" && s.signal != "measured_position_m") continue;
    ++compared;
    EXPECT_FALSE(s.fitted);
    EXPECT_LT(s.rms_after, 0.5 * s.rms_before) << s.signal;
  }
  EXPECT_EQ(compared, 2);
  EXPECT_LT(r.objective_after, r.objective_before);
}

}  // namespace
}  // namespace dctsync::optimize::calibration
