// The whole control software: parameter checks, no allocation per step, signal flow.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "sim/config/config.hpp"
#include "sim/control/control_software.hpp"

// Counting global allocator: the test below asserts ControlSoftware::Step never allocates.
// (GCC warns about malloc/free behind a replaced operator new once inlined; that pairing is right.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace dctsync::sim {
namespace {

std::string Message(const ControllerParams& c, const PlantParams& p) {
  try {
    CheckAgainstPlant(c, p);
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ControlSoftwareParams, DefaultsPassThePlantCheck) {
  EXPECT_EQ(Message(ControllerParams{}, PlantParams{}), "");
  config::Config cfg;
  EXPECT_NO_THROW(config::Validate(cfg, "", {}));
}

// f_max <= A_1 p_max − A_2 back_pressure = 3.1416e-4·15e5 − 2.3562e-4·2e5 = 424.116 N.
TEST(ControlSoftwareParams, FmaxAbovePressureLimitIsRejected) {
  ControllerParams c;
  c.sync.f_max_N = 430.0;
  const std::string m = Message(c, PlantParams{});
  EXPECT_NE(m.find("controller.sync.f_max_N = 430 N"), std::string::npos) << m;
  EXPECT_NE(m.find("424.1"), std::string::npos) << m;
  c.sync.f_max_N = 420.0;  // positive side fine; negative side 420·0.75 = 315 > 353.4 − 62.8 = 290.6
  EXPECT_NE(Message(c, PlantParams{}).find("negative side"), std::string::npos);
  c.sync.f_max_N = 380.0;  // 285 <= 290.6
  EXPECT_EQ(Message(c, PlantParams{}), "");
  EXPECT_THROW(ControlSoftware(PlantParams{}, [] { ControllerParams x; x.sync.f_max_N = 500; return x; }(), 60.0),
               config::InputError);
}

TEST(ControlSoftwareParams, SyncRulesRejectMeaninglessValues) {
  auto reject = [](auto mutate, const std::string& field) {
    config::Config cfg;
    mutate(cfg.controller.sync);
    try {
      config::Validate(cfg, "", {});
    } catch (const config::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "not rejected: " << field;
  };
  reject([](SyncControllerParams& s) { s.f_end_N = 350.0; }, "controller.sync.f_end_N");
  reject([](SyncControllerParams& s) { s.f_end_N = 100.0; }, "controller.sync.f_end_N");  // > f_ss
  reject([](SyncControllerParams& s) { s.k_s_lo_N_per_s = 0.0; }, "controller.sync.k_s_lo_N_per_s");
  reject([](SyncControllerParams& s) { s.omega_end_rad_per_s = -1.0; }, "controller.sync.omega_end_rad_per_s");
}

ControlInputs Inputs(double y1, Gear g) {
  ControlInputs in;
  in.y1_m = y1;
  in.y2_rad_per_s = 500.0;
  in.y3_rad_per_s = 100.0;
  in.gear_request = g;
  in.oil_temperature_C = 60.0;
  return in;
}

TEST(ControlSoftware, StepDoesNotAllocate) {
  ControlSoftware cs(PlantParams{}, ControllerParams{}, 60.0);
  cs.Step(Inputs(0.0, Gear::kNeutral));
  const long before = g_allocations.load();
  for (int k = 0; k < 200; ++k) {
    const double y1 = k < 100 ? 3.1e-5 * k : 3.2e-3;
    cs.Step(Inputs(y1, k < 10 ? Gear::kNeutral : Gear::kPositive));
  }
  EXPECT_EQ(g_allocations.load(), before);
}

TEST(ControlSoftware, SignalFlowOfFigure41) {
  ControlSoftware cs(PlantParams{}, ControllerParams{}, 60.0);
  ControlOutputs o = cs.Step(Inputs(0.0, Gear::kNeutral));
  EXPECT_EQ(o.state, ControlState::kNeutral);
  EXPECT_EQ(o.p1_req_Pa, 0.0);
  EXPECT_EQ(o.p2_req_Pa, 0.0);
  o = cs.Step(Inputs(0.0, Gear::kPositive));
  EXPECT_EQ(o.state, ControlState::kBeforeSyncPositive);
  // u = 0.3 K̃ · 3.5 mm (no derivative kick on the first sample); line 1 active.
  const double k = 0.3 * 1.2 * 300.0 / 9.625e-3;
  EXPECT_NEAR(o.controller_force_N, k * 3.5e-3, 1e-9);
  EXPECT_EQ(o.active_line, 1);
  EXPECT_NEAR(o.p2_req_Pa, 2.0e5, 1e-9);
  const PlantParams plant;
  EXPECT_NEAR(plant.hydraulics.area_1_m2 * o.p1_req_Pa - plant.hydraulics.area_2_m2 * o.p2_req_Pa,
              o.force_request_N, 1e-9);
  EXPECT_NEAR(o.force_request_N, o.controller_force_N - o.detent_estimate_N - o.friction_estimate_N, 1e-9);
  EXPECT_NEAR(o.slip_rad_per_s, 300.0, 1e-12);
  EXPECT_LT(o.drag_estimate_N_m, 0.0);
  // Reaching the synchronization position hands over to the manual controller, starting smoothly.
  for (int i = 0; i < 5; ++i) o = cs.Step(Inputs(1.0e-3 + 0.4e-3 * i, Gear::kPositive));
  const double last_transport = o.controller_force_N;
  o = cs.Step(Inputs(3.0e-3, Gear::kPositive));
  ASSERT_EQ(o.state, ControlState::kSyncPositive);
  EXPECT_NEAR(o.controller_force_N, std::max(15.0, last_transport) + (std::max(15.0, last_transport) < 75 ? 12.5 : 62.5),
              1e-9);
  EXPECT_GT(o.drag_compensation_N, 0.0);  // positive slip: the drag helps, less force
}

}  // namespace
}  // namespace dctsync::sim
