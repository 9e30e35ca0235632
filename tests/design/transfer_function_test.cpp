#include "design/transfer_function.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

void ExpectRejected(const TransferFunction& g, const std::string& fragment) {
  try {
    ValidatePlant(g);
    FAIL() << "expected rejection containing '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(TransferFunction, ValidPlantAccepted) {
  EXPECT_NO_THROW(ValidatePlant({{24.0}, {1.0, 6.0, 11.0, 6.0}, 0.1}));
}

TEST(TransferFunction, EachInvalidRuleRejectedWithItsMessage) {
  ExpectRejected({{1.0}, {}, 0.0}, "den = []");
  ExpectRejected({{}, {1.0, 1.0}, 0.0}, "num = []");
  ExpectRejected({{1.0}, {0.0, 1.0}, 0.0}, "denominator leading coefficient is 0; must be nonzero");
  ExpectRejected({{1.0}, {2.0}, 0.0}, "degree 0; a plant denominator must have degree >= 1");
  ExpectRejected({{1.0, 0.0, 0.0}, {1.0, 1.0}, 0.0}, "must be proper");
  ExpectRejected({{std::nan("")}, {1.0, 1.0}, 0.0}, "num = [nan]; every coefficient must be finite");
  ExpectRejected({{1.0}, {1.0, std::numeric_limits<double>::infinity()}, 0.0}, "den = [1, inf]");
  ExpectRejected({{1.0}, {1.0, 1.0}, -0.5}, "input_delay_s = -0.5 s; must be finite and >= 0");
}

TEST(TransferFunction, EvaluatesWithDelay) {
  const TransferFunction g{{2.0}, {1.0, 1.0}, 0.3};
  const auto v = EvaluateAtFrequency(g, 1.0);  // 2/(1+j)·e^{−0.3j}
  EXPECT_NEAR(std::abs(v), std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(std::arg(v), -std::numbers::pi / 4 - 0.3, 1e-14);
  EXPECT_DOUBLE_EQ(DcGain(g), 2.0);
}

TEST(TransferFunction, SeriesAndFeedbackMatchPointwiseAlgebra) {
  const TransferFunction a{{1.0, 3.0}, {1.0, 2.0, 5.0}, 0.0};
  const TransferFunction b{{4.0}, {1.0, 0.5}, 0.0};
  const std::complex<double> s(0.3, 1.7);
  EXPECT_NEAR(std::abs(Evaluate(Series(a, b), s) - Evaluate(a, s) * Evaluate(b, s)), 0.0, 1e-14);
  const auto ga = Evaluate(a, s), gb = Evaluate(b, s);
  EXPECT_NEAR(std::abs(Evaluate(Feedback(a, b), s) - ga / (1.0 + ga * gb)), 0.0, 1e-14);
  EXPECT_DOUBLE_EQ(Series(TransferFunction{{1.0}, {1.0, 1.0}, 0.1}, TransferFunction{{1.0}, {1.0, 1.0}, 0.2}).input_delay_s,
                   0.1 + 0.2);
  EXPECT_THROW(Feedback(TransferFunction{{1.0}, {1.0, 1.0}, 0.1}, b), std::invalid_argument);
}

}  // namespace
}  // namespace dctsync::design
