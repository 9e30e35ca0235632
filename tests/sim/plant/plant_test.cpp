// Physics of sim/plant against closed forms, invariants over traces, convergence, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "sim/config/config_loader.hpp"
#include "sim/metrics/engagement_metrics.hpp"
#include "sim/plant/open_loop.hpp"
#include "sim/plant/plant.hpp"
#include "sim/plant/trace_recorder.hpp"

namespace dctsync::sim::plant {
namespace {

config::Config Baseline() { return config::Config{}; }

// A profile that synchronizes and engages the positive gear: 6 bar on line 1 from 20 ms to 0.4 s.
config::Config EngagingPositive() {
  config::Config c = Baseline();
  c.scenario.pressure_profile.t_s = {0.0, 0.02, 0.4};
  c.scenario.pressure_profile.p1_req_Pa = {0.0, 6.0e5, 0.0};
  c.scenario.pressure_profile.p2_req_Pa = {0.0, 0.0, 0.0};
  c.scenario.duration_s = 0.6;
  return c;
}

// The same for the negative gear (line 2, smaller area A_2), cold oil.
config::Config EngagingNegativeCold() {
  config::Config c = EngagingPositive();
  c.scenario.oil_temperature_C = 10.0;
  c.scenario.gear_requests = {{0.0, Gear::kNegative}};
  c.scenario.initial_slip_rad_per_s = 100.0;
  c.scenario.pressure_profile.p1_req_Pa = {0.0, 0.0, 0.0};
  c.scenario.pressure_profile.p2_req_Pa = {0.0, 9.0e5, 0.0};
  return c;
}

const PlantEvent* Find(const std::vector<PlantEvent>& events, PlantEventKind kind) {
  for (const auto& e : events)
    if (e.kind == kind) return &e;
  return nullptr;
}

// (a) Sleeve held at the blocking position by a constant force: t_sync = J_i·Δω/(M_a − M_drag).
TEST(PlantClosedForm, BlockedSynchronizationTime) {
  PlantParams p;
  p.fork.static_friction_N = 0.0;
  p.fork.coulomb_friction_N = 0.0;
  p.shafts.drag.viscous_coefficient_N_m_s = 0.0;  // drag constant in ω (static part only)
  p.shafts.drag.churning_coefficient = 0.0;
  PlantSetup setup;
  const Plant plant(p, setup);
  const double slip0 = 150.0;
  PlantState s = plant.InitialState(plant.shafts().Reference(1) + slip0);
  const double pressure = 5.0e5, force = p.hydraulics.area_1_m2 * pressure;
  s.p1_valve_request_Pa = pressure;
  s.x.p1_Pa = pressure;
  const double l = p.sleeve.sync_position_m;
  s.x.sleeve_position_m = l;
  s.x.fork_position_m = l + force / p.coupling.stiffness_N_per_m;  // fork in equilibrium on the spring
  s.mode.sleeve = SleeveMode::kBlocked;
  s.mode.side = 1;
  s.mode.slip_sign_at_block = 1;
  plant.Settle(s, nullptr);
  ASSERT_EQ(s.mode.sleeve, SleeveMode::kBlocked);
  std::vector<PlantEvent> events;
  plant.Advance(s, 1.0, &events);
  const PlantEvent* done = Find(events, PlantEventKind::kSynchronized);
  ASSERT_NE(done, nullptr);
  const double sync_force = force + p.sleeve.detent.ForceAt(l);  // F_s,r with the fork at rest
  const double m_a = plant.synchronizer().gain_m() * sync_force;
  const double m_drag = plant.shafts().Drag(1.0e3);  // the static part, < 0
  const double expected = p.shafts.input_inertia_kg_m2 * slip0 / (m_a - m_drag);
  EXPECT_NEAR(done->t_s, expected, 1e-3 * expected);
}

// (b) Fork + sleeve under a constant net force reach the terminal speed F/(μ_a,vf + μ_s,df).
TEST(PlantClosedForm, TerminalSpeed) {
  PlantParams p;
  p.fork.static_friction_N = 0.0;
  p.fork.coulomb_friction_N = 0.0;
  p.sleeve.detent.positions_m = {-0.01, 0.01};
  p.sleeve.detent.forces_N = {0.0, 0.0};
  p.sleeve.sync_position_m = 0.02;  // out of reach: the sleeve moves freely
  p.sleeve.dogging_end_m = 0.022;
  p.sleeve.end_stop_m = 0.03;
  const Plant plant(p, PlantSetup{});
  PlantState s = plant.InitialState(200.0);
  plant.CommandPressures(s, 0.0, 1.0e5, 0.0);
  plant.Advance(s, 0.04);
  const double force = p.hydraulics.area_1_m2 * 1.0e5;
  const double terminal = force / (p.fork.viscous_friction_N_s_per_m + p.sleeve.dynamic_friction_N_s_per_m);
  EXPECT_NEAR(s.x.sleeve_velocity_m_per_s, terminal, 1e-6 * terminal);
  EXPECT_NEAR(s.x.fork_velocity_m_per_s, terminal, 1e-6 * terminal);
}

// (c) A pressure step appears exactly T_ad later and follows the first-order lag.
TEST(PlantClosedForm, PressureDelayAndLag) {
  PlantParams p;
  p.hydraulics.delay_s = 4.321e-3;  // not a multiple of any step
  const Plant plant(p, PlantSetup{});
  PlantState s = plant.InitialState(200.0);
  plant.Advance(s, 0.01);
  plant.CommandPressures(s, 0.01, 7.0e5, 2.0e5);
  const double t_arrive = 0.01 + p.hydraulics.delay_s;
  plant.Advance(s, t_arrive);
  EXPECT_EQ(s.x.p1_Pa, 0.0);
  for (double t : {t_arrive + 0.2e-3, t_arrive + 1.0e-3, t_arrive + 3.7e-3}) {
    plant.Advance(s, t);
    const double f = 1.0 - std::exp(-(t - t_arrive) / p.hydraulics.valve_time_constant_s);
    EXPECT_NEAR(s.x.p1_Pa, 7.0e5 * f, 1e-6);
    EXPECT_NEAR(s.x.p2_Pa, 2.0e5 * f, 1e-6);
  }
  // Requests above p_max saturate.
  plant.CommandPressures(s, s.x.t_s, 1.0e7, 0.0);
  plant.Advance(s, s.x.t_s + 0.1);
  EXPECT_LE(s.x.p1_Pa, p.hydraulics.max_pressure_Pa);
  EXPECT_NEAR(s.x.p1_Pa, p.hydraulics.max_pressure_Pa, 1.0);
}

// A fork sliding against the sleeve resting on the end stop, 2 µm beyond its equilibrium and still
// creeping forward while the piston pressure rises slowly: the spring stops it within 15 µs, static
// friction holds it, and the rising pressure would push it forward again within the same held step,
// so its velocity in closed form has the same sign at both ends of the step. It must stick where the
// reference integrator (RK4 at 1/16 of the step in every mode) sticks it, and stay as it does.
TEST(PlantEvents, AForkReversingInsideAHeldStepSticks) {
  for (const double request_Pa : {2.1e5, 2.15e5, 2.2e5}) {
    auto run = [request_Pa](bool reference) {
      PlantParams p;
      PlantSetup setup;
      if (reference) {
        setup.simulation.max_step_s /= 16.0;
        setup.simulation.free_motion = FreeMotion::kRk4;
      }
      const Plant plant(p, setup);
      PlantState s = plant.InitialState(200.0);
      s.mode.sleeve = SleeveMode::kAtEndStop;
      s.mode.side = 1;
      s.mode.fork = ForkMode::kSliding;
      s.mode.fork_direction = 1;
      s.x.sleeve_position_m = p.sleeve.end_stop_m;
      s.x.p1_Pa = 2.0e5;
      s.p1_valve_request_Pa = request_Pa;
      s.x.fork_position_m = s.x.sleeve_position_m +
                            (p.hydraulics.area_1_m2 * s.x.p1_Pa - p.fork.coulomb_friction_N) / p.coupling.stiffness_N_per_m +
                            2e-6;
      s.x.fork_velocity_m_per_s = 1e-4;
      std::vector<PlantEvent> events;
      plant.Advance(s, 3.0e-3, &events);
      return std::make_pair(events, s);
    };
    const auto [production, end] = run(false);
    const auto [reference, reference_end] = run(true);
    const PlantEvent* expected = Find(reference, PlantEventKind::kForkStick);
    ASSERT_NE(expected, nullptr) << request_Pa;
    const PlantEvent* found = Find(production, PlantEventKind::kForkStick);
    ASSERT_NE(found, nullptr) << request_Pa;
    EXPECT_NEAR(found->t_s, expected->t_s, 1e-7) << request_Pa;
    EXPECT_EQ(end.mode.fork, reference_end.mode.fork) << request_Pa;
    EXPECT_NEAR(end.x.fork_position_m, reference_end.x.fork_position_m, 1e-9) << request_Pa;
  }
}

// A request repeated while the valve follows (or will follow) the same one changes nothing at the
// valve, and does not split a step at its arrival: the same pressures and the same steps as
// requesting once.
TEST(PlantClosedForm, RepeatedRequestChangesNothing) {
  PlantParams p;
  p.hydraulics.delay_s = 4.321e-3;
  const Plant plant(p, PlantSetup{});
  auto run = [&](bool repeat) {
    PlantState s = plant.InitialState(200.0);
    plant.Advance(s, 0.01);
    plant.CommandPressures(s, 0.01, 7.0e5, 2.0e5);
    for (const double t : {0.0125, 0.015, 0.0175, 0.02}) {
      plant.Advance(s, t);
      if (repeat || t == 0.02) plant.CommandPressures(s, t, t == 0.02 ? 3.0e5 : 7.0e5, 2.0e5);
    }
    plant.Advance(s, 0.03);
    return s;
  };
  const PlantState once = run(false), repeated = run(true);
  EXPECT_EQ(repeated.x.p1_Pa, once.x.p1_Pa);
  EXPECT_EQ(repeated.x.p2_Pa, once.x.p2_Pa);
  EXPECT_EQ(repeated.x.fork_position_m, once.x.fork_position_m);
  EXPECT_EQ(repeated.steps, once.steps);
}

// An Advance given the carry of the one before continues bitwise as one computing its start anew,
// through a synchronization and the gear's lock; a carry whose state was changed between the calls,
// or that another plant kept, is not used. (Both are tried while the ring blocks the sleeve and the
// fork is stuck, where the carried sync torque would drive ω_i.)
TEST(PlantIntegrator, ACarryChangesNothing) {
  const Plant plant(PlantParams{}, PlantSetup{});
  PlantParams stiffer;
  stiffer.coupling.stiffness_N_per_m *= 2.0;
  const Plant other(stiffer, PlantSetup{});
  constexpr double kSample_s = 3.125e-3;
  struct Run {
    PlantState s;
    std::vector<PlantEvent> events;
  };
  auto run = [&](bool with_carry) {
    Plant::Carry carry;
    Run r{plant.InitialState(plant.shafts().Reference(1) + 150.0), {}};
    for (int k = 0; k < 200; ++k) {
      const double t = k * kSample_s;
      plant.CommandPressures(r.s, t, k >= 8 && k < 150 ? 5.0e5 + 1.0e3 * k : 0.0, k >= 150 ? 3.0e5 : 0.0);
      if (k == 25) r.s.x.input_speed_rad_per_s += 1.0;  // the state changed between two Advances
      if (k == 35) {
        // The other plant, given this plant's carry, starts anew.
        PlantState carried = r.s, anew = r.s;
        other.Advance(carried, t + kSample_s, nullptr, nullptr, with_carry ? &carry : nullptr);
        other.Advance(anew, t + kSample_s);
        EXPECT_EQ(carried.x, anew.x);
        EXPECT_EQ(carried.mode, anew.mode);
      }
      plant.Advance(r.s, t + kSample_s, &r.events, nullptr, with_carry ? &carry : nullptr);
    }
    return r;
  };
  const Run carried = run(true), anew = run(false);
  ASSERT_NE(Find(anew.events, PlantEventKind::kSynchronized), nullptr);
  ASSERT_NE(Find(anew.events, PlantEventKind::kGearLocked), nullptr);
  EXPECT_EQ(carried.s.x, anew.s.x);
  EXPECT_EQ(carried.s.mode, anew.s.mode);
  EXPECT_EQ(carried.s.steps, anew.s.steps);
  ASSERT_EQ(carried.events.size(), anew.events.size());
  for (std::size_t i = 0; i < anew.events.size(); ++i) {
    EXPECT_EQ(carried.events[i].kind, anew.events[i].kind) << i;
    EXPECT_EQ(carried.events[i].t_s, anew.events[i].t_s) << i;
    EXPECT_EQ(carried.events[i].value, anew.events[i].value) << i;
  }
}

// (d) A force below f_static leaves a resting fork exactly still.
TEST(PlantClosedForm, StaticFrictionHoldsExactly) {
  PlantParams p;
  const Plant plant(p, PlantSetup{});
  PlantState s = plant.InitialState(200.0);
  const double p1 = 0.9 * p.fork.static_friction_N / p.hydraulics.area_1_m2;
  plant.CommandPressures(s, 0.0, p1, 0.0);
  std::vector<PlantEvent> events;
  plant.Advance(s, 0.2, &events);
  EXPECT_EQ(s.x.fork_position_m, 0.0);
  EXPECT_EQ(s.x.sleeve_position_m, 0.0);
  EXPECT_EQ(s.mode.fork, ForkMode::kStuck);
  EXPECT_EQ(Find(events, PlantEventKind::kForkSlip), nullptr);
  // Just above f_static it breaks away.
  plant.CommandPressures(s, 0.2, 1.2 * p.fork.static_friction_N / p.hydraulics.area_1_m2, 0.0);
  plant.Advance(s, 0.3, &events);
  EXPECT_NE(Find(events, PlantEventKind::kForkSlip), nullptr);
}

// Table 5.1's truth factors can make f_coulomb > f_static (simulation one: 7 N > 6.96 N). A force
// between the two cannot make the fork slide (Coulomb friction would stop it at once): it stays
// exactly still, and the integrator does not chatter; above f_coulomb it breaks away.
TEST(PlantClosedForm, InvertedFrictionHoldsBelowCoulomb) {
  PlantParams p;
  p.fork.static_friction_N = 6.96;
  p.fork.coulomb_friction_N = 7.0;
  const Plant plant(p, PlantSetup{});
  PlantState s = plant.InitialState(200.0);
  plant.CommandPressures(s, 0.0, 6.98 / p.hydraulics.area_1_m2, 0.0);
  std::vector<PlantEvent> events;
  EXPECT_EQ(plant.Advance(s, 0.2, &events).status, AdvanceStatus::kOk);
  EXPECT_EQ(s.x.fork_position_m, 0.0);
  EXPECT_EQ(s.mode.fork, ForkMode::kStuck);
  EXPECT_TRUE(events.empty());
  plant.CommandPressures(s, 0.2, 7.1 / p.hydraulics.area_1_m2, 0.0);
  EXPECT_EQ(plant.Advance(s, 0.3, &events).status, AdvanceStatus::kOk);
  EXPECT_NE(Find(events, PlantEventKind::kForkSlip), nullptr);
}

// A sleeve leaving the tooth tips' plane exactly there, over the tip land, pushed back in, touches the
// land when it really returns (≈ 2·v/a later), not at once: a guard starting at zero fires only once crossed.
TEST(PlantEvents, GuardStartingAtZeroFiresWhenCrossed) {
  PlantParams p;
  const Plant plant(p, PlantSetup{});
  for (double speed = 0.002; speed < 0.02; speed += 0.0005) {
    PlantState s = plant.InitialState(plant.shafts().Reference(1));  // no slip
    const double push = 100.0, start = plant.teeth().tip_m();
    s.tooth_anchor_m[0] = 0.49 * plant.teeth().pitch_m();  // y at t = 0 (θ_i = 0): on the land
    s.x.sleeve_position_m = start;
    s.x.sleeve_velocity_m_per_s = -speed;  // withdrawing
    s.x.fork_position_m = start + push / p.coupling.stiffness_N_per_m;
    s.p1_valve_request_Pa = s.x.p1_Pa = push / p.hydraulics.area_1_m2;  // holds the fork still
    s.mode.passed_sync_side = 1;
    plant.Settle(s, nullptr);
    std::vector<PlantEvent> events;
    ASSERT_EQ(plant.Advance(s, 1.0e-3, &events).status, AdvanceStatus::kOk);
    const PlantEvent* entry = Find(events, PlantEventKind::kToothTouch);
    ASSERT_NE(entry, nullptr) << speed;
    EXPECT_GT(entry->t_s, 1.0e-6) << speed;
    EXPECT_GT(entry->sleeve_velocity_m_per_s, 0.0) << speed;
    EXPECT_EQ(entry->flank, 0) << speed;
  }
}

// While the fork is stuck and the sleeve blocked the plant takes long (held) steps; trace rows
// between them still follow the valve lag of eq. 2.1 exactly, and ω_i the closed form of (a).
TEST(PlantTrace, RowsWithinHeldStepsFollowTheClosedForms) {
  PlantParams p;
  p.shafts.drag.viscous_coefficient_N_m_s = 0.0;  // drag constant in ω, as in (a)
  p.shafts.drag.churning_coefficient = 0.0;
  const Plant plant(p, PlantSetup{});
  PlantState s = plant.InitialState(plant.shafts().Reference(1) + 150.0);
  const double pressure = 5.0e5, force = p.hydraulics.area_1_m2 * pressure, l = p.sleeve.sync_position_m;
  s.p1_valve_request_Pa = s.x.p1_Pa = pressure;
  s.x.sleeve_position_m = l;
  s.x.fork_position_m = l + force / p.coupling.stiffness_N_per_m;
  s.mode.sleeve = SleeveMode::kBlocked;
  s.mode.side = 1;
  s.mode.slip_sign_at_block = 1;
  plant.Settle(s, nullptr);
  const double step = 0.02e5;  // 0.6 N more: static friction keeps holding the fork
  plant.CommandPressures(s, 0.0, pressure + step, 0.0);
  TraceRecorder trace(1.0e-4);
  ASSERT_EQ(plant.Advance(s, 0.05, nullptr, &trace).status, AdvanceStatus::kOk);
  ASSERT_EQ(s.mode.fork, ForkMode::kStuck);
  EXPECT_LT(s.steps, 0.05 / PlantSetup{}.simulation.max_step_s / 4.0);  // held steps exceed max_step_s
  const double m_total = plant.synchronizer().gain_m() * (force + p.sleeve.detent.ForceAt(l)) - plant.shafts().Drag(1.0e3);
  for (std::size_t i = 0; i < trace.rows(); ++i) {
    const double t = trace.Value(i, "t_s"), since = t - p.hydraulics.delay_s;
    const double lag = since > 0.0 ? 1.0 - std::exp(-since / p.hydraulics.valve_time_constant_s) : 0.0;
    EXPECT_NEAR(trace.Value(i, "p1_Pa"), pressure + step * lag, 1e-6) << t;
    EXPECT_NEAR(trace.Value(i, "input_speed_rad_per_s"), s.x.input_speed_rad_per_s + m_total * (s.x.t_s - t) /
                p.shafts.input_inertia_kg_m2, 1e-3) << t;
  }
}

// Runs the open loop of `c` with a fine trace and checks the invariants on every row.
OpenLoopResult RunChecked(config::Config c) {
  c.simulation.trace_interval_s = 1.0e-4;
  OpenLoopResult r = RunOpenLoop(c, true);
  EXPECT_EQ(r.summary.status, AdvanceStatus::kOk);
  const PlantParams p = TruePlantParams(c);
  const TraceRecorder& t = *r.trace;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    for (const auto& column : t.columns()) EXPECT_TRUE(std::isfinite(t.Value(i, column))) << column;
    const double x = t.Value(i, "sleeve_position_m");
    if (t.Value(i, "sleeve_mode") == static_cast<double>(SleeveMode::kBlocked)) {
      EXPECT_LE(std::abs(x), p.sleeve.sync_position_m + 1e-12);
    }
    EXPECT_LE(std::abs(x), p.sleeve.end_stop_m + 1e-12);
    for (const char* line : {"p1_Pa", "p2_Pa"}) {
      EXPECT_GE(t.Value(i, line), 0.0);
      EXPECT_LE(t.Value(i, line), p.hydraulics.max_pressure_Pa);
    }
  }
  EXPECT_LT(r.max_end_stop_penetration_m, 0.05e-3);
  return r;
}

std::vector<metrics::EngagementMetrics> Engagements(const std::vector<PlantEvent>& events) {
  return metrics::Summarize(events, metrics::ArrivalWindows(events), CleanEngagementParams{});
}

TEST(PlantInvariants, PositiveGearEngages) {
  const OpenLoopResult r = RunChecked(EngagingPositive());
  const auto engagements = Engagements(r.events);
  ASSERT_EQ(engagements.size(), 1u);
  EXPECT_TRUE(engagements[0].blocked);
  EXPECT_TRUE(std::isfinite(engagements[0].engaged_at_s));
  EXPECT_TRUE(std::isfinite(engagements[0].sleeve_speed_at_end_stop_m_per_s));
  EXPECT_EQ(r.final_state.mode.locked_gear, Gear::kPositive);
}

TEST(PlantInvariants, NegativeGearEngagesCold) {
  const OpenLoopResult r = RunChecked(EngagingNegativeCold());
  EXPECT_NE(Find(r.events, PlantEventKind::kSynchronized), nullptr);
  EXPECT_EQ(r.final_state.mode.locked_gear, Gear::kNegative);
}

TEST(PlantInvariants, BaselineProfile) { RunChecked(Baseline()); }

// (e) Along a trace, J_i·Δω equals the integral of sync, dog-teeth and drag torque plus the impacts'
// angular impulse, over the whole run until the lock.
TEST(PlantConservation, ShaftMomentum) {
  config::Config c = EngagingPositive();
  c.simulation.trace_interval_s = 2.0e-5;
  const OpenLoopResult r = RunOpenLoop(c, true);
  const PlantEvent* locked = Find(r.events, PlantEventKind::kGearLocked);
  ASSERT_NE(locked, nullptr);
  const TraceRecorder& t = *r.trace;
  const double j = c.plant.shafts.input_inertia_kg_m2;
  double integral = 0.0;
  std::size_t last = 0;
  for (std::size_t i = 1; i < t.rows() && t.Value(i, "t_s") < locked->t_s; ++i) {
    const double dt = t.Value(i, "t_s") - t.Value(i - 1, "t_s");
    auto torque = [&](std::size_t k) {
      return t.Value(k, "sync_torque_Nm") + t.Value(k, "drag_torque_Nm") + t.Value(k, "dogging_torque_Nm");
    };
    integral += 0.5 * dt * (torque(i) + torque(i - 1));
    last = i;
  }
  const double momentum = j * (t.Value(last, "input_speed_rad_per_s") - t.Value(0, "input_speed_rad_per_s"));
  const double impulses = t.Value(last, "impact_impulse_N_m_s") - t.Value(0, "impact_impulse_N_m_s");
  EXPECT_NEAR(integral + impulses, momentum, 1e-3 * std::abs(momentum));
}

// Halving max_step_s changes the sync time, both impact speeds and the peak sync force by less than 0.2 %.
TEST(PlantConvergence, HalvingTheStep) {
  for (const config::Config& base : {EngagingPositive(), EngagingNegativeCold()}) {
    std::optional<metrics::EngagementMetrics> previous;
    for (double factor : {1.0, 0.5}) {
      config::Config c = base;
      c.simulation.max_step_s *= factor;
      const auto engagements = Engagements(RunOpenLoop(c, false).events);
      ASSERT_EQ(engagements.size(), 1u);
      const metrics::EngagementMetrics& e = engagements[0];
      if (previous) {
        const double sync_time = e.sync_end_s - e.sync_start_s, sync_time0 = previous->sync_end_s - previous->sync_start_s;
        EXPECT_NEAR(sync_time, sync_time0, 2e-3 * sync_time0);
        EXPECT_NEAR(e.sleeve_speed_at_sync_m_per_s, previous->sleeve_speed_at_sync_m_per_s,
                    2e-3 * previous->sleeve_speed_at_sync_m_per_s);
        EXPECT_NEAR(e.sleeve_speed_at_end_stop_m_per_s, previous->sleeve_speed_at_end_stop_m_per_s,
                    2e-3 * previous->sleeve_speed_at_end_stop_m_per_s);
        // The peak includes the damper's jump at arrival and maxima inside long blocked steps.
        EXPECT_NEAR(e.peak_sync_force_N, previous->peak_sync_force_N, 2e-3 * previous->peak_sync_force_N);
      }
      previous = e;
    }
  }
}

TEST(PlantMeasurement, BacklashAndResolution) {
  PlantParams p;
  p.sensor.backlash_m = 0.2e-3;
  const Plant plant(p, PlantSetup{});
  Kinematics x;
  x.fork_position_m = 1.234567e-3;
  x.fork_velocity_m_per_s = 0.1;
  EXPECT_NEAR(plant.Measure(x, nullptr).y1_fork_position_m, 1.33e-3, 1e-12);  // +L_b/2, to 0.01 mm
  x.fork_velocity_m_per_s = -0.1;
  EXPECT_NEAR(plant.Measure(x, nullptr).y1_fork_position_m, 1.13e-3, 1e-12);
  x.input_speed_rad_per_s = 321.0;
  EXPECT_EQ(plant.Measure(x, nullptr).y2_input_speed_rad_per_s, 321.0);
}

TEST(PlantEndStop, RestitutionOfKelvinVoigtContact) {
  PlantParams p;
  const Plant plant(p, PlantSetup{});
  const double m = p.sleeve.mass_kg, k = p.sleeve.end_stop_stiffness_N_per_m, c = p.sleeve.end_stop_damping_N_s_per_m;
  const double zeta = c / (2.0 * std::sqrt(k * m)), wn = std::sqrt(k / m);
  // Peak penetration of the linear contact: (v/ω_n)·exp(−ζ·acos ζ/√(1−ζ²)).
  EXPECT_NEAR(plant.sleeve().penetration_per_speed_s(),
              std::exp(-zeta * std::acos(zeta) / std::sqrt(1.0 - zeta * zeta)) / wn, 1e-6 / wn);
  // The one-sided contact lets go when k·x + c·ẋ = 0, before the two-sided one would have pulled
  // the sleeve back: its restitution exceeds exp(−ζπ/√(1−ζ²)) but stays below 1.
  EXPECT_GT(plant.sleeve().restitution(), std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta)));
  EXPECT_LT(plant.sleeve().restitution(), 1.0);
}

TEST(PlantDeterminism, SameSeedSameResult) {
  config::Config c = EngagingPositive();
  const auto a = RunOpenLoop(c, false), b = RunOpenLoop(c, false);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) EXPECT_EQ(a.events[i].t_s, b.events[i].t_s);
}

// Bad input exits through the config loader, naming the field.
void ExpectRejected(const std::string& assignment, const std::string& field) {
  config::ConfigRequest request{std::nullopt, std::nullopt, {assignment}};
  try {
    config::ResolveConfig(request, [](const std::string&) { return std::nullopt; });
    ADD_FAILURE() << assignment << " was accepted";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(PlantBadInput, RejectedNamingTheField) {
  ExpectRejected("plant.fork.mass_kg=-0.4", "plant.fork.mass_kg");
  ExpectRejected("plant.sleeve.mass_kg=0", "plant.sleeve.mass_kg");
  ExpectRejected("plant.hydraulics.area_1_m2=0", "plant.hydraulics.area_1_m2");
  ExpectRejected("plant.shafts.input_inertia_kg_m2=-1", "plant.shafts.input_inertia_kg_m2");
  ExpectRejected("plant.hydraulics.max_pressure_Pa=0", "plant.hydraulics.max_pressure_Pa");
  ExpectRejected("plant.sleeve.detent.positions_m=[-8e-3,-5.5e-3,-4.5e-3,-3.5e-3,-3e-3,-0.8e-3,-0.3e-3,0,"
                 "0.8e-3,0.3e-3,3e-3,3.5e-3,4.5e-3,5.5e-3,8e-3]",
                 "plant.sleeve.detent.positions_m[9]");
  ExpectRejected("plant.sleeve.detent.forces_N=[-20,-30,-50,-50,0,40,30,30,40,0,-40,-30,-30,-40,0,50,50,30,25]",
                 "plant.sleeve.detent.forces_N");
  ExpectRejected("plant.sleeve.sync_position_m=0.004", "plant.sleeve.sync_position_m");
  ExpectRejected("plant.sleeve.dogging_end_m=0.009", "plant.sleeve.dogging_end_m");
  // The dog teeth: a count that is not an integer >= 2, an angle outside (0, 90) degrees, a backlash
  // wider than a pitch, no room left for the chamfers, a roof reaching back past the synchronization
  // position, friction beyond the sliding contact's well-posedness.
  ExpectRejected("plant.sleeve.dog_teeth.tooth_count=1", "plant.sleeve.dog_teeth.tooth_count");
  ExpectRejected("plant.sleeve.dog_teeth.tooth_count=36.5", "plant.sleeve.dog_teeth.tooth_count");
  ExpectRejected("plant.sleeve.dog_teeth.chamfer_angle_from_axial_deg=90", "plant.sleeve.dog_teeth.chamfer_angle_from_axial_deg");
  ExpectRejected("plant.sleeve.dog_teeth.chamfer_angle_from_axial_deg=0", "plant.sleeve.dog_teeth.chamfer_angle_from_axial_deg");
  ExpectRejected("plant.sleeve.dog_teeth.backlash_m=0.008", "plant.sleeve.dog_teeth.backlash_m");
  ExpectRejected("plant.sleeve.dog_teeth.tip_flat_m=0.0068", "plant.sleeve.dog_teeth.tip_flat_m");
  ExpectRejected("plant.sleeve.dog_teeth.chamfer_angle_from_axial_deg=45", "plant.sleeve.sync_position_m");
  ExpectRejected("plant.sleeve.dog_teeth.restitution=1.2", "plant.sleeve.dog_teeth.restitution");
  ExpectRejected("plant.fork.coulomb_friction_N=9", "plant.fork.coulomb_friction_N");
  ExpectRejected("scenario.pressure_profile.t_s=[0, 0.2, 0.1]", "scenario.pressure_profile.t_s");
}

}  // namespace
}  // namespace dctsync::sim::plant
