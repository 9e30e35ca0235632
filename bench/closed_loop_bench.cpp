// Closed-loop benchmark: the `normal` scenario (1.2 s simulated, both gears engaged), no trace.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace {

using namespace dctsync;

config::Config NormalConfig(const std::vector<std::string>& sets = {}) {
  config::ConfigRequest request;
  request.scenario_name = "normal";
  request.sets = sets;
  return config::ResolveConfig(request, sim::BuiltinScenarioPatch).config;
}

// Adds the CPU time per simulated second ("s_per_simulated_s") and the integration steps of one run.
void CountSimulatedTime(benchmark::State& state, double duration_s, std::uint64_t steps) {
  state.counters["s_per_simulated_s"] = benchmark::Counter(
      duration_s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["steps"] = static_cast<double>(steps);
}

// Runs a loop built once from `config` (what a tuner's repeated evaluations cost).
void RunBuiltLoop(benchmark::State& state, const config::Config& config) {
  sim::closed_loop::ClosedLoop loop(config);
  std::uint64_t steps = 0;
  for (auto _ : state) {
    auto result = loop.Run();
    steps = result.integration_steps;
    benchmark::DoNotOptimize(result.engagements);
  }
  CountSimulatedTime(state, config.scenario.duration_s, steps);
}

void BM_ClosedLoopNormalRun(benchmark::State& state) { RunBuiltLoop(state, NormalConfig()); }
BENCHMARK(BM_ClosedLoopNormalRun)->Unit(benchmark::kMillisecond);

// The same with the free sleeve integrated by RK4 at max_step_s (simulation.free_motion = "rk4": the
// integrator before the exact free motion, with today's event handling), for a comparison inside one binary.
void BM_ClosedLoopNormalRunRk4FreeMotion(benchmark::State& state) {
  RunBuiltLoop(state, NormalConfig({"simulation.free_motion=rk4"}));
}
BENCHMARK(BM_ClosedLoopNormalRunRk4FreeMotion)->Unit(benchmark::kMillisecond);

// Construction alone (plant and control software; what depends only on the configuration, such
// as the drag fit, comes from sim::Memo after the first iteration, as in a tuner's evaluations).
void BM_ClosedLoopNormalBuild(benchmark::State& state) {
  const config::Config config = NormalConfig();
  for (auto _ : state) {
    sim::closed_loop::ClosedLoop loop(config);
    benchmark::DoNotOptimize(loop.sample());
  }
}
BENCHMARK(BM_ClosedLoopNormalBuild)->Unit(benchmark::kMillisecond);

// Construction (drag fit, gain derivation) plus one run.
void BM_ClosedLoopNormalBuildAndRun(benchmark::State& state) {
  const config::Config config = NormalConfig();
  std::uint64_t steps = 0;
  for (auto _ : state) {
    auto result = sim::closed_loop::RunClosedLoop(config);
    steps = result.integration_steps;
    benchmark::DoNotOptimize(result.engagements);
  }
  CountSimulatedTime(state, config.scenario.duration_s, steps);
}
BENCHMARK(BM_ClosedLoopNormalBuildAndRun)->Unit(benchmark::kMillisecond);

}  // namespace
