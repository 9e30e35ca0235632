#pragma once
// The whole resolved configuration of a dctsync run (docs/formats.md, the configuration).

#include <algorithm>
#include <cstdint>

#include "sim/config/fields.hpp"
#include "sim/params/calibrate_params.hpp"
#include "sim/params/controller_params.hpp"
#include "sim/params/design_params.hpp"
#include "sim/params/plant_params.hpp"
#include "sim/params/scenario_params.hpp"
#include "sim/params/simulation_params.hpp"
#include "sim/params/sweep_params.hpp"
#include "sim/params/tune_params.hpp"

namespace dctsync::config {

/// Every section, defaulting to the thesis baseline (chapter 5 setup).
struct Config {
  sim::PlantParams plant;
  sim::ControllerParams controller;
  sim::ScenarioParams scenario;
  sim::SimulationParams simulation;
  std::uint64_t seed = 20090101;  // the one seed every random draw derives from
  sim::DesignParams design;
  sim::TuneParams tune;
  sim::SweepParams sweep;
  sim::CalibrateParams calibrate;

  template <class Self, class V>
  static void Fields(Self& s, V& v) {
    v.Group("plant", s.plant);
    v.Group("controller", s.controller);
    v.Group("scenario", s.scenario);
    v.Group("simulation", s.simulation);
    v.Integer("seed", s.seed);
    v.Group("design", s.design);
    v.Group("tune", s.tune);
    v.Group("sweep", s.sweep);
    v.Group("calibrate", s.calibrate);
  }
  /// Checks the rules across sections, with the user's sources: the controller against the
  /// nominal plant it believes, and the true plant of the scenario like the nominal one.
  void Check(const Checker& c) const {
    sim::CheckAgainstPlant(controller, plant, "controller", c.sources());
    sim::CheckTruePlant(plant, scenario.truth, c.sources());
    CheckWorkBudget(c);
  }

 private:
  // The simulation's size, which no single field's rule bounds: steps and trace rows.
  void CheckWorkBudget(const Checker& c) const {
    const double duration_s = scenario.duration_s;
    const double step_s = std::min(simulation.max_step_s, controller.sample_time_s);
    const double steps = duration_s / step_s;
    if (steps > sim::kMaxSimulationSteps)
      throw InputError(SourceOf(c.sources(), "scenario.duration_s") + ": scenario.duration_s = " + FormatNumber(duration_s) +
                       " s over a step of " + FormatNumber(step_s) + " s (the smaller of simulation.max_step_s and " +
                       "controller.sample_time_s) asks for " + FormatNumber(steps) + " integration steps; must be <= " +
                       FormatNumber(sim::kMaxSimulationSteps) + " (the limit on simulation steps)");
    const double row_s = simulation.trace_interval_s > 0.0 ? simulation.trace_interval_s : controller.sample_time_s;
    const double rows = duration_s / row_s;
    if (rows > sim::kMaxTraceRows)
      throw InputError(SourceOf(c.sources(), "simulation.trace_interval_s") + ": simulation.trace_interval_s = " +
                       FormatNumber(simulation.trace_interval_s) + " s over scenario.duration_s = " +
                       FormatNumber(duration_s) + " s asks for " + FormatNumber(rows) + " trace rows; must be <= " +
                       FormatNumber(sim::kMaxTraceRows) + " (the limit on trace rows)");
  }
};

}  // namespace dctsync::config
