// Smith predictor: with a perfect model the loop behaves as the delay-free loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "design/zoh.hpp"
#include "sim/control/smith_predictor.hpp"
#include "sim/control/transport_pid.hpp"
#include "sim/model/transport_model.hpp"

namespace dctsync::sim {
namespace {

// One sampled plant x⁺ = Φx + Γ0 u[k−d] + Γ1 u[k−d−1], y = Cx, stepped by hand.
struct SampledPlant {
  design::SampledStateSpace s;
  Eigen::VectorXd x;
  std::vector<double> u;
  explicit SampledPlant(const design::SampledStateSpace& model) : s(model), x(Eigen::VectorXd::Zero(model.Phi.rows())) {}
  double Output() const { return (s.C * x).value(); }
  void Step(double input) {
    u.push_back(input);
    const auto at = [this](int back) {
      const int i = static_cast<int>(u.size()) - 1 - back;
      return i >= 0 ? u[static_cast<std::size_t>(i)] : 0.0;
    };
    x = s.Phi * x + s.Gamma0 * at(s.delay_samples) + s.Gamma1 * at(s.delay_samples + 1);
  }
};

// The transport loop on G_t of the default plant (delay T_ad = 6.5 ms plus T_cd = 3.125 ms, 3.08
// samples) with the thesis' derived PID: with the Smith predictor the PID computes, sample by
// sample, the same forces as the PID around the delay-free G_t. The closed loop's signals are
// then those of 1 + C(z)·G_t0(z) = 0: the delay has left the characteristic equation.
TEST(SmithPredictor, PerfectModelGivesTheDelayFreeLoop) {
  const PlantParams plant;
  const double ts = 3.125e-3, delay = plant.hydraulics.delay_s + ts;
  design::TransferFunction g = TransportModel(plant);
  g.input_delay_s = delay;
  design::TransferFunction g0 = g;
  g0.input_delay_s = 0.0;
  SampledPlant delayed(design::Sample(g, ts));
  SampledPlant undelayed(design::Sample(g0, ts));
  SmithPredictor smith(g, delay, ts);
  TransportPid pid_smith(ts), pid_undelayed(ts);
  // A gain the delayed loop cannot take: its ZN gain (1.2/(bL), K̃) times 1.5; the PID's
  // K_i, K_d as derived (1/(2L), L/2).
  const double b = 1.0 / (plant.fork.viscous_friction_N_s_per_m + plant.sleeve.dynamic_friction_N_s_per_m);
  const PidGains gains{1.5 * 1.2 / (b * delay), 1.0 / (2.0 * delay), delay / 2.0};
  const double reference = 1.0e-3;
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double u_smith = pid_smith.Step(reference - (delayed.Output() + smith.Correction()), gains, k > 20);
    const double u_free = pid_undelayed.Step(reference - undelayed.Output(), gains, k > 20);
    delayed.Step(u_smith);
    smith.Record(u_smith);
    undelayed.Step(u_free);
    worst = std::max(worst, std::abs(u_smith - u_free));
    largest = std::max(largest, std::abs(u_free));
  }
  EXPECT_GT(largest, 10.0);  // the loop did work (tens of newtons)
  EXPECT_LT(worst, 1e-9 * largest);
  EXPECT_NEAR(undelayed.Output(), reference, 1e-6);  // the delay-free loop settles on the reference
}

// Without a force for longer than the delay the correction is zero again (the model's integrator
// is common to both paths and leaves nothing behind).
TEST(SmithPredictor, CorrectionVanishesAfterTheForcesStop) {
  const PlantParams plant;
  const double ts = 3.125e-3, delay = plant.hydraulics.delay_s + ts;
  SmithPredictor smith(TransportModel(plant), delay, ts);
  for (int k = 0; k < 10; ++k) smith.Record(50.0);
  EXPECT_GT(smith.Correction(), 1.0e-4);  // ≈ b·F·delay = 50/300·9.6 ms = 1.6 mm ahead
  for (int k = 0; k < 200; ++k) smith.Record(0.0);
  EXPECT_NEAR(smith.Correction(), 0.0, 1e-12);
}

}  // namespace
}  // namespace dctsync::sim
