// Observer (section 4.2): prediction (eqs. 4.2–4.5), detent/friction estimation, drag fit (4.6).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/control/drag_estimation.hpp"
#include "sim/control/observer.hpp"

namespace dctsync::sim {
namespace {

ForkModel HandModel() {
  ForkModel m;
  m.mass_kg = 0.5;
  m.viscous_N_s_per_m = 100.0;
  m.static_friction_N = 3.0;
  m.coulomb_friction_N = 2.0;
  m.area_1_m2 = 1.0e-4;
  m.area_2_m2 = 1.0e-4;
  m.standstill_speed_m_per_s = 1.0e-3;
  m.sample_time_s = 0.01;
  DetentTable linear;  // F_det = −1000 N/m · l
  linear.positions_m = {-0.01, 0.01};
  linear.forces_N = {10.0, -10.0};
  m.detent = linear;
  return m;
}

// Hand iteration of eqs. 4.2–4.4, T_s = 0.01 s, m = 0.5 kg, μ = 100 N s/m, f_c = 2 N,
// F_det = −1000 l, requests (p1, p2) = (1e5, 0) then (0, 1e5) Pa on 1e-4 m² (+10 N, −10 N),
// start l = 0, v = 0.1 m/s:
//   1: F = 10 − 100·0.1 + 0 − 2 = −2;  F_Σ = −4;   l = 0 + 0.001 + 0.5e-4·(−4) = 0.0008; v = 0.06
//   2: F = −10 − 6 − 0.8 − 2 = −18.8; F_Σ = −37.6; l = 0.0008 + 0.0006 − 0.00188 = −0.00048;
//      v = 0.06 − 0.376 = −0.316
TEST(Observer, PredictionMatchesHandIteration) {
  const ForkModel m = HandModel();
  RingBuffer<PressureRequest> requests(2);
  requests.Push({1.0e5, 0.0});
  requests.Push({0.0, 1.0e5});
  const ForkMotion x = PredictForkMotion(m, {0.0, 0.1}, requests);
  EXPECT_NEAR(x.position_m, -0.00048, 1e-15);
  EXPECT_NEAR(x.velocity_m_per_s, -0.316, 1e-14);
}

// Eq. 2.3 at standstill: the static friction holds the fork while the other forces are smaller.
TEST(Observer, PredictionStaysAtRestBelowStaticFriction) {
  ForkModel m = HandModel();
  m.detent.reset();
  RingBuffer<PressureRequest> requests(3);
  for (int i = 0; i < 3; ++i) requests.Push({2.5e4, 0.0});  // 2.5 N < f_static = 3 N
  ForkMotion x = PredictForkMotion(m, {0.002, 0.0}, requests);
  EXPECT_EQ(x.position_m, 0.002);
  EXPECT_EQ(x.velocity_m_per_s, 0.0);
  EXPECT_NEAR(m.Friction(0.0, 2.5), -2.5, 1e-15);
  EXPECT_NEAR(m.Friction(0.0, -7.0), 3.0, 1e-15);
  EXPECT_NEAR(m.Friction(0.05, 0.0), -2.0, 1e-15);
  EXPECT_NEAR(m.Friction(-0.05, 0.0), 2.0, 1e-15);
  for (int i = 0; i < 3; ++i) requests.Push({4.0e4, 0.0});  // 4 N > f_static: moves
  x = PredictForkMotion(m, {0.002, 0.0}, requests);
  EXPECT_GT(x.position_m, 0.002);
}

// The observer stores T_cd/T_s + round(T_ad/T_s) requests (1 + round(6.5/3.125) = 3), estimates
// the speed by eq. 4.5 and predicts over them; the detent estimate uses the measured or the
// predicted position as switched.
TEST(Observer, UsesStoredRequestsAndSwitches) {
  PlantParams plant;
  ControllerParams params;
  Observer obs(plant, params);
  EXPECT_EQ(obs.horizon_samples(), 3);
  ObserverOutputs o = obs.Estimate(1.0e-3, 200.0, 60.0);
  EXPECT_EQ(o.velocity_estimate_m_per_s, 0.0);
  EXPECT_EQ(o.measured_feedback_m, 1.0e-3);
  EXPECT_NEAR(o.detent_estimate_N, plant.sleeve.detent.ForceAt(1.0e-3), 1e-12);
  for (int i = 0; i < 3; ++i) obs.Record(10.0e5, 0.0, 0.0, ControllerSwitch::kNone);
  o = obs.Estimate(1.5e-3, 200.0, 60.0);
  EXPECT_NEAR(o.velocity_estimate_m_per_s, 0.5e-3 / 3.125e-3, 1e-12);
  RingBuffer<PressureRequest> same(3);
  for (int i = 0; i < 3; ++i) same.Push({10.0e5, 0.0});
  const ForkMotion expected = PredictForkMotion(obs.fork_model(), {1.5e-3, 0.16}, same);
  EXPECT_NEAR(o.prediction.position_m, expected.position_m, 1e-15);
  EXPECT_GT(o.prediction.position_m, 1.5e-3 + 3 * 3.125e-3 * 0.16);  // 314 N accelerates it

  params.observer.prediction_for_detent = true;
  params.observer.prediction_for_feedback = true;
  Observer pred(plant, params);
  for (int i = 0; i < 3; ++i) pred.Record(10.0e5, 0.0, 0.0, ControllerSwitch::kNone);
  pred.Estimate(1.0e-3, 200.0, 60.0);
  o = pred.Estimate(1.5e-3, 200.0, 60.0);
  EXPECT_EQ(o.measured_feedback_m, o.prediction.position_m);
  EXPECT_NEAR(o.detent_estimate_N, plant.sleeve.detent.ForceAt(o.prediction.position_m), 1e-12);

  params.observer.prediction_for_detent = false;
  params.observer.prediction_for_feedback = false;
  params.observer.detent_compensation = DetentCompensation::kNone;
  Observer none(plant, params);
  EXPECT_EQ(none.Estimate(1.0e-3, 200.0, 60.0).detent_estimate_N, 0.0);
  params.observer.detent_compensation = DetentCompensation::kTable;
  params.observer.detent_table.positions_m = {-1.0, 1.0};
  params.observer.detent_table.forces_N = {7.0, -7.0};
  Observer table(plant, params);
  EXPECT_NEAR(table.Estimate(0.0, 200.0, 60.0).detent_estimate_N, 0.0, 1e-12);
  EXPECT_NEAR(table.Estimate(0.5, 200.0, 60.0).detent_estimate_N, -3.5, 1e-12);
}

// Not reported and unused, the prediction is not computed (NaN); whatever is reported, an
// estimate that reads the prediction gets the same one, and the other estimates do not change.
TEST(Observer, AnUnreportedPredictionIsComputedOnlyWhereAnEstimateUsesIt) {
  PlantParams plant;
  for (const bool used : {false, true}) {
    ControllerParams params;
    params.observer.prediction_for_detent = params.observer.prediction_for_feedback = used;
    Observer reported(plant, params), quiet(plant, params);
    quiet.ReportPrediction(false);
    for (Observer* o : {&reported, &quiet})
      for (int i = 0; i < 3; ++i) o->Record(10.0e5, 0.0, 5.0, ControllerSwitch::kNone);
    reported.Estimate(1.0e-3, 200.0, 60.0);
    quiet.Estimate(1.0e-3, 200.0, 60.0);
    const ObserverOutputs a = reported.Estimate(1.5e-3, 200.0, 60.0), b = quiet.Estimate(1.5e-3, 200.0, 60.0);
    EXPECT_GT(a.prediction.position_m, 1.5e-3) << used;
    if (used) {
      EXPECT_EQ(b.prediction.position_m, a.prediction.position_m);
      EXPECT_EQ(b.prediction.velocity_m_per_s, a.prediction.velocity_m_per_s);
    } else {
      EXPECT_TRUE(std::isnan(b.prediction.position_m));
      EXPECT_TRUE(std::isnan(b.prediction.velocity_m_per_s));
    }
    EXPECT_EQ(b.measured_feedback_m, a.measured_feedback_m) << used;
    EXPECT_EQ(b.detent_estimate_N, a.detent_estimate_N) << used;
    EXPECT_EQ(b.friction_estimate_N, a.friction_estimate_N) << used;
  }
}

// At standstill the static-friction estimate opposes the controller's force u (eq. 2.3 with the
// detent compensated): u = +3 N against a detent pulling back −30 N at 2 mm still gives −3 N, so the
// compensation adds to the push; Reset forgets the history but keeps the drag model.
TEST(Observer, StaticFrictionOpposesTheControllerForceAndResetForgets) {
  PlantParams plant;
  ControllerParams params;
  Observer obs(plant, params);
  obs.Estimate(2.0e-3, 200.0, 60.0);
  obs.Record(0.0, 0.0, 3.0, ControllerSwitch::kNone);
  ObserverOutputs o = obs.Estimate(2.0e-3, 200.0, 60.0);
  ASSERT_LT(o.detent_estimate_N, -3.0);
  EXPECT_NEAR(o.friction_estimate_N, -3.0, 1e-12);
  obs.Record(0.0, 0.0, -20.0, ControllerSwitch::kNone);
  EXPECT_NEAR(obs.Estimate(2.0e-3, 200.0, 60.0).friction_estimate_N, plant.fork.static_friction_N, 1e-12);

  const double drag = o.drag_estimate_N_m;
  obs.Record(10.0e5, 0.0, 50.0, ControllerSwitch::kNone);
  obs.Reset();
  o = obs.Estimate(2.0e-3, 200.0, 60.0);
  EXPECT_EQ(o.velocity_estimate_m_per_s, 0.0);
  EXPECT_EQ(o.friction_estimate_N, 0.0);  // u = 0 after Reset
  EXPECT_EQ(o.drag_estimate_N_m, drag);
  EXPECT_NEAR(o.drag_estimate_N_m, obs.drag_model().TorqueAt(200.0, 60.0), 1e-15);
}

// A truth exactly affine in ω with quartic coefficients in τ must be recovered exactly.
TEST(DragEstimation, RecoversKnownQuarticAffineModel) {
  const std::array<double, 5> ck = {-1.0e-3, 2.0e-5, -3.0e-7, 4.0e-9, -1.0e-11};
  const std::array<double, 5> cm = {-0.5, 0.01, -2.0e-4, 1.0e-6, -3.0e-9};
  auto poly = [](const std::array<double, 5>& c, double t) {
    return c[0] + c[1] * t + c[2] * t * t + c[3] * t * t * t + c[4] * t * t * t * t;
  };
  auto truth = [&](double w, double t) { return poly(ck, t) * w + poly(cm, t); };
  DragFitParams grid;
  const DragModel model = FitDragModel(truth, grid);
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(model.c_k[j], ck[j], 1e-9 * std::abs(ck[j])) << "c_k" << j;
    EXPECT_NEAR(model.c_m[j], cm[j], 1e-9 * std::abs(cm[j])) << "c_m" << j;
  }
  EXPECT_NEAR(model.TorqueAt(250.0, 37.0), truth(250.0, 37.0), 1e-12);
  EXPECT_NEAR(model.TorqueAt(-250.0, 37.0), -truth(250.0, 37.0), 1e-12);  // antisymmetric extension
}

TEST(DragEstimation, AffineFitByHand) {
  // Points (0, 1), (1, 3), (2, 2): least squares k = 0.5, m = 1.5.
  const auto km = FitAffine({0.0, 1.0, 2.0}, {1.0, 3.0, 2.0});
  EXPECT_NEAR(km[0], 0.5, 1e-14);
  EXPECT_NEAR(km[1], 1.5, 1e-14);
}

// Fitted to the plant's drag truth (nonlinear in ω and τ), the model stays close over the
// operating range of chapter 5 and keeps the sign of fig. 4.3 (drag opposes rotation).
TEST(DragEstimation, FitsPlantDragTruth) {
  const DragParams drag;
  const DragModel model = FitDragModel(drag, DragFitParams{});
  for (double t : {10.0, 60.0, 100.0}) {
    EXPECT_LT(model.K(t), 0.0) << t;
    EXPECT_LT(model.M(t), 0.0) << t;
    for (double w : {75.0, 150.0, 250.0, 350.0}) {
      const double truth = drag.TorqueAt(w, t);
      EXPECT_NEAR(model.TorqueAt(w, t), truth, 0.08 * std::abs(truth)) << "t=" << t << " w=" << w;
    }
  }
  // Colder oil, more drag.
  EXPECT_LT(model.TorqueAt(200.0, 10.0), model.TorqueAt(200.0, 60.0));
}

}  // namespace
}  // namespace dctsync::sim
