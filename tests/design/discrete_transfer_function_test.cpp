#include "design/discrete_transfer_function.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

void ExpectRejected(const DiscreteTransferFunction& g, const std::string& fragment) {
  try {
    ValidatePlant(g);
    FAIL() << "expected rejection containing '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(DiscreteTransferFunction, EachInvalidRuleRejectedWithItsMessage) {
  EXPECT_NO_THROW(ValidatePlant({{1.0}, {1.0, -0.5}, 0.1, 2}));
  ExpectRejected({{1.0}, {1.0, -0.5}, 0.0, 0}, "sample_time_s = 0 s; must be finite and > 0");
  ExpectRejected({{1.0}, {1.0, -0.5}, -1.0, 0}, "sample_time_s = -1 s");
  ExpectRejected({{1.0}, {1.0, -0.5}, 0.1, -1}, "delay_samples = -1; must be >= 0");
  ExpectRejected({{1.0}, {0.0, 1.0}, 0.1, 0}, "denominator leading coefficient is 0");
  ExpectRejected({{1.0, 1.0}, {3.0}, 0.1, 0}, "degree 0");
  ExpectRejected({{1.0, 1.0, 1.0}, {1.0, 0.5}, 0.1, 0}, "must be proper");
  ExpectRejected({{1.0}, {1.0, std::nan("")}, 0.1, 0}, "den = [1, nan]");
}

TEST(DiscreteTransferFunction, EvaluationIncludesDelayAndFoldingPreservesIt) {
  const DiscreteTransferFunction g{{0.5}, {1.0, -0.5}, 0.1, 3};
  const double w = 4.0;
  const std::complex<double> z = std::polar(1.0, w * 0.1);
  const auto expected = 0.5 / (z - 0.5) * std::pow(z, -3);
  EXPECT_NEAR(std::abs(EvaluateAtFrequency(g, w) - expected), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(EvaluateAtFrequency(FoldDelay(g), w) - expected), 0.0, 1e-15);
  EXPECT_EQ(FoldDelay(g).den.Degree(), 4);
  EXPECT_DOUBLE_EQ(DcGain(g), 1.0);
}

TEST(DiscreteTransferFunction, FeedbackAndSeriesMatchPointwiseAlgebra) {
  const DiscreteTransferFunction a{{0.2, 0.1}, {1.0, -1.2, 0.5}, 0.01, 1};
  const DiscreteTransferFunction c{{2.0, -1.0}, {1.0, 0.0}, 0.01, 0};
  const std::complex<double> z(0.4, 0.9);
  const auto l = Evaluate(a, z) * Evaluate(c, z);
  EXPECT_NEAR(std::abs(Evaluate(Series(a, c), z) - l), 0.0, 1e-14);
  EXPECT_NEAR(std::abs(Evaluate(Feedback(Series(a, c), {{1.0}, {1.0}, 0.01, 0}), z) - l / (1.0 + l)), 0.0, 1e-14);
  EXPECT_THROW(Series(a, {{1.0}, {1.0}, 0.02, 0}), std::invalid_argument);
  EXPECT_EQ(PureDelay(2, 0.01).delay_samples, 2);
}

}  // namespace
}  // namespace dctsync::design
