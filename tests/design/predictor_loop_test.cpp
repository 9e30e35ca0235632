// PID on an observer-based prediction: with a perfect model the closed-loop poles are the
// delay-free PID loop's and the estimator's (separation principle); S + T = 1 and S matches its
// definition from the pieces.
#include <gtest/gtest.h>

#include <cmath>

#include "design/predictor_loop.hpp"
#include "design/stability.hpp"
#include "design/zoh.hpp"

namespace dctsync::design {
namespace {

constexpr double kTs = 3.125e-3;
constexpr int kDelay = 3;  // whole samples from the request to the force
// b/(s(τs + 1)): the transport loop's shape (b = 1/300 m/(N s), τ = 1.5 ms).
const TransferFunction kModel{{1.0 / 300.0}, {1.5e-3, 1.0, 0.0}, 0.0};

// A current-estimator predictor on the sampled model x+ = Φx + Γu(k − d), y = h·x, whose gain
// places the estimator poles (eigenvalues of Φ(I − L h)) at `poles` by Ackermann's formula;
// state [x̂_k|k−1; u(k−1) … u(k−d)], prediction p = h·x̂ d samples ahead.
struct Predictor {
  LinearPredictor linear;
  SampledStateSpace model;
};

Predictor PlacedPredictor(double pole_a, double pole_b) {
  const SampledStateSpace s = Sample(kModel, kTs);
  const Eigen::MatrixXd& phi = s.Phi;
  const Eigen::VectorXd& gamma = s.Gamma0;
  const Eigen::RowVectorXd& h = s.C;
  const int n = 2, size = n + kDelay;
  EXPECT_EQ(phi.rows(), n);
  Eigen::MatrixXd observability(n, n);
  observability.row(0) = h;
  observability.row(1) = h * phi;
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd q = (phi - pole_a * identity) * (phi - pole_b * identity);
  const Eigen::VectorXd phi_gain = q * observability.inverse() * Eigen::VectorXd::Unit(n, 1);  // Φ·L
  const Eigen::VectorXd gain = phi.inverse() * phi_gain;
  const Eigen::MatrixXd correct = identity - gain * h;
  LinearPredictor p;
  p.sample_time_s = kTs;
  p.A = Eigen::MatrixXd::Zero(size, size);
  p.A.topLeftCorner(n, n) = phi * correct;
  p.A.block(0, n + kDelay - 1, n, 1) = gamma;  // x̂+ = Φ x̂_k|k + Γ u(k − d)
  for (int i = 1; i < kDelay; ++i) p.A(n + i, n + i - 1) = 1.0;
  p.B_output = Eigen::VectorXd::Zero(size);
  p.B_output.head(n) = phi * gain;
  p.B_input = Eigen::VectorXd::Zero(size);
  p.B_input(n) = 1.0;
  // p = h·(Φ^d x̂_k|k + Σ_i Φ^i Γ u(k − 1 − i)).
  Eigen::MatrixXd ahead = Eigen::MatrixXd::Zero(n, size + 1);
  ahead.leftCols(n) = correct;
  ahead.col(size) = gain;
  for (int j = 0; j < kDelay; ++j) {
    ahead = phi * ahead;
    ahead.col(n + kDelay - 1 - j) += gamma;
  }
  p.C = h * ahead.leftCols(size);
  p.D_output = (h * ahead.col(size)).value();
  return {p, s};
}

DiscreteTransferFunction DelayedPlant() {
  TransferFunction g = kModel;
  g.input_delay_s = kDelay * kTs;
  return Discretize(g, kTs);
}

double Nearest(const std::vector<std::complex<double>>& set, std::complex<double> z) {
  double best = INFINITY;
  for (const auto& q : set) best = std::min(best, std::abs(q - z));
  return best;
}

TEST(PredictorLoop, PerfectModelPolesAreTheDelayFreeLoopsAndTheEstimators) {
  const Predictor pr = PlacedPredictor(0.3, 0.55);
  const PidController pid{5.0e4, 50.0, 4.8e-3};
  const PredictorLoopAnalysis loop = AnalyzePredictorLoop(DelayedPlant(), pr.linear, pid);
  const auto delay_free = ClosedLoopPoles(Series(DiscretePid(pid, kTs), Discretize(kModel, kTs)));
  std::vector<std::complex<double>> expected = delay_free;
  expected.push_back(0.3);
  expected.push_back(0.55);
  // Every expected pole is a closed-loop pole; every other closed-loop pole is at z = 0 (the
  // delay line and the estimator's dead modes).
  for (const auto& z : expected) EXPECT_LT(Nearest(loop.closed_loop_poles, z), 1e-5) << z;
  int at_origin = 0;
  for (const auto& z : loop.closed_loop_poles) {
    if (Nearest(expected, z) < 1e-5) continue;
    EXPECT_LT(std::abs(z), 2e-3) << z;  // a multiple root at 0 splits by rounding^(1/multiplicity)
    ++at_origin;
  }
  EXPECT_EQ(static_cast<int>(loop.closed_loop_poles.size()) - at_origin, static_cast<int>(expected.size()));
  EXPECT_GT(at_origin, 0);
  EXPECT_TRUE(loop.closed_loop_stable);
  // K = 5e4 lies beyond the delayed loop's k_max: only the prediction keeps it stable.
  const GainLimit delayed = LargestStableGain(Series(DiscretePid(WithGain(pid, 1.0), kTs), DelayedPlant()));
  ASSERT_TRUE(delayed.k_max);
  EXPECT_GT(pid.K, *delayed.k_max);
  EXPECT_FALSE(IsClosedLoopStable(Series(DiscretePid(pid, kTs), DelayedPlant())));
}

TEST(PredictorLoop, PerfectModelKmaxIsTheDelayFreeLoopsWhileTheEstimatorIsStable) {
  const Predictor pr = PlacedPredictor(0.2, 0.4);
  const PidController pid{1.0e4, 50.0, 4.8e-3};
  const PredictorLoopAnalysis loop = AnalyzePredictorLoop(DelayedPlant(), pr.linear, pid);
  const GainLimit delay_free = LargestStableGain(Series(DiscretePid(WithGain(pid, 1.0), kTs), Discretize(kModel, kTs)));
  ASSERT_TRUE(loop.gain_limit.k_max && delay_free.k_max);
  EXPECT_NEAR(*loop.gain_limit.k_max, *delay_free.k_max, 1e-6 * *delay_free.k_max);
}

TEST(PredictorLoop, SensitivitiesFollowTheirDefinitionFromThePieces) {
  const Predictor pr = PlacedPredictor(0.5, 0.6);
  const PidController pid{1.2e4, 50.0, 4.8e-3};
  const DiscreteTransferFunction plant = DelayedPlant();
  const PredictorLoopAnalysis loop = AnalyzePredictorLoop(plant, pr.linear, pid);
  const PredictorTransferFunctions h = ToTransferFunctions(pr.linear);
  const DiscreteTransferFunction c = DiscretePid(pid, kTs);
  const auto& s = loop.sensitivities.sensitivity;
  const auto& t = loop.sensitivities.complementary;
  ASSERT_EQ(s.frequency_rad_per_s.size(), t.frequency_rad_per_s.size());
  ASSERT_GT(s.frequency_rad_per_s.size(), 100u);
  for (std::size_t i = 0; i < s.frequency_rad_per_s.size(); ++i) {
    const double w = s.frequency_rad_per_s[i];
    EXPECT_LT(std::abs(s.value[i] + t.value[i] - 1.0), 1e-9);
    // S at the plant input = (1 + C·H_u)/(1 + C·H_u + C·H_y·P), each piece evaluated alone.
    const auto cw = EvaluateAtFrequency(c, w), hu = EvaluateAtFrequency(h.from_input, w);
    const auto hy = EvaluateAtFrequency(h.from_output, w), pw = EvaluateAtFrequency(plant, w);
    const auto expected = (1.0 + cw * hu) / (1.0 + cw * hu + cw * hy * pw);
    EXPECT_LT(std::abs(s.value[i] - expected), 1e-6 * std::max(1.0, std::abs(expected))) << w;
  }
  EXPECT_NEAR(loop.margins.ms, *std::max_element(s.magnitude.begin(), s.magnitude.end()), 1e-6 * loop.margins.ms);
}

TEST(PredictorLoop, RejectsAMalformedPredictor) {
  Predictor pr = PlacedPredictor(0.5, 0.6);
  pr.linear.B_input.resize(2);
  EXPECT_THROW(ToTransferFunctions(pr.linear), std::invalid_argument);
  pr = PlacedPredictor(0.5, 0.6);
  pr.linear.sample_time_s = 2.0 * kTs;
  EXPECT_THROW(AnalyzePredictorLoop(DelayedPlant(), pr.linear, {1.0, 0.0, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::design
