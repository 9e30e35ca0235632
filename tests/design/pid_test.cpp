#include "design/pid.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace dctsync::design {
namespace {

TEST(Pid, ContinuousMatchesParallelForm) {
  const PidController p{2.0, 52.0, 4.81e-3};
  const TransferFunction c = ContinuousPid(p);
  for (double w : {0.1, 10.0, 1e3}) {
    const std::complex<double> s(0.0, w);
    EXPECT_NEAR(std::abs(EvaluateAtFrequency(c, w) - p.K * (1.0 + p.Ki_per_s / s + p.Kd_s * s)), 0.0, 1e-12 * std::abs(EvaluateAtFrequency(c, w)));
  }
  EXPECT_EQ(ContinuousPid({3.0, 0.0, 0.0}).num.Descending(), (std::vector<double>{3.0}));
  EXPECT_EQ(ContinuousPid({3.0, 0.0, 0.5}).den.Degree(), 0);  // PD has no integrator
}

TEST(Pid, DiscreteMatchesEquation410WithBackwardEulerIntegrator) {
  const double T = 3.125e-3;
  for (const PidController p : {PidController{1.1e4, 52.0, 4.81e-3}, PidController{1.1e4, 0.0, 4.81e-3},
                                PidController{5.0, 10.0, 0.0}}) {
    const DiscreteTransferFunction c = DiscretePid(p, T);
    for (double w : {1.0, 100.0, 900.0}) {
      const std::complex<double> z = std::polar(1.0, w * T);
      const auto want = p.K * (1.0 + p.Ki_per_s * T * z / (z - 1.0) + p.Kd_s * (z - 1.0) / (T * z));
      EXPECT_NEAR(std::abs(EvaluateAtFrequency(c, w) - want), 0.0, 1e-12 * std::abs(want));
    }
  }
}

TEST(Pid, GainIsSeparableAndKindsAreNamed) {
  const PidController p{7.0, 2.0, 0.1};
  const auto c = DiscretePid(p, 0.01), c0 = DiscretePid(WithGain(p, 1.0), 0.01);
  EXPECT_NEAR(std::abs(EvaluateAtFrequency(c, 3.0) - 7.0 * EvaluateAtFrequency(c0, 3.0)), 0.0, 1e-12);
  EXPECT_EQ(Kind({1, 0, 0}), "gain");
  EXPECT_EQ(Kind({1, 1, 0}), "PI");
  EXPECT_EQ(Kind({1, 0, 1}), "PD");
  EXPECT_EQ(Kind({1, 1, 1}), "PID");
}

TEST(Pid, InvalidFieldsRejectedWithMessage) {
  auto message = [](auto f) {
    try { f(); } catch (const std::invalid_argument& e) { return std::string(e.what()); }
    return std::string("no throw");
  };
  EXPECT_EQ(message([] { ContinuousPid({1.0, -1.0, 0.0}); }), "Ki_per_s = -1; must be finite and >= 0");
  EXPECT_EQ(message([] { ContinuousPid({1.0, 0.0, -0.5}); }), "Kd_s = -0.5; must be finite and >= 0");
  EXPECT_EQ(message([] { ContinuousPid({NAN, 0.0, 0.0}); }), "K = nan; must be finite");
  EXPECT_EQ(message([] { DiscretePid({1.0, 0.0, 0.0}, 0.0); }), "sample_time_s = 0 s; must be finite and > 0");
}

}  // namespace
}  // namespace dctsync::design
