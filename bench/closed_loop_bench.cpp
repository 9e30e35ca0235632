// Closed-loop benchmark: the `normal` scenario (1.2 s simulated, both gears engaged), no trace.

#include <benchmark/benchmark.h>

#include <cstdint>

#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace {

using namespace dctsync;

config::Config NormalConfig() {
  config::ConfigRequest request;
  request.scenario_name = "normal";
  return config::ResolveConfig(request, sim::BuiltinScenarioPatch).config;
}

// Adds the CPU time per simulated second ("s_per_simulated_s") and the integration steps of one run.
void CountSimulatedTime(benchmark::State& state, double duration_s, std::uint64_t steps) {
  state.counters["s_per_simulated_s"] = benchmark::Counter(
      duration_s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["steps"] = static_cast<double>(steps);
}

// One run of a loop built once (what a tuner's repeated evaluations cost).
void BM_ClosedLoopNormalRun(benchmark::State& state) {
  const config::Config config = NormalConfig();
  sim::closed_loop::ClosedLoop loop(config);
  std::uint64_t steps = 0;
  for (auto _ : state) {
    auto result = loop.Run();
    steps = result.integration_steps;
    benchmark::DoNotOptimize(result.engagements);
  }
  CountSimulatedTime(state, config.scenario.duration_s, steps);
}
BENCHMARK(BM_ClosedLoopNormalRun)->Unit(benchmark::kMillisecond);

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
