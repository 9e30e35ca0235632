// Closed-loop benchmark: the `normal` scenario (1.2 s simulated, both gears engaged), no trace.

#include <benchmark/benchmark.h>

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

// One run of a loop built once (what a tuner's repeated evaluations cost).
void BM_ClosedLoopNormalRun(benchmark::State& state) {
  sim::closed_loop::ClosedLoop loop(NormalConfig());
  for (auto _ : state) {
    auto result = loop.Run();
    benchmark::DoNotOptimize(result.engagements);
  }
}
BENCHMARK(BM_ClosedLoopNormalRun)->Unit(benchmark::kMillisecond);

// Construction (drag fit, gain derivation) plus one run.
void BM_ClosedLoopNormalBuildAndRun(benchmark::State& state) {
  const config::Config config = NormalConfig();
  for (auto _ : state) {
    auto result = sim::closed_loop::RunClosedLoop(config);
    benchmark::DoNotOptimize(result.engagements);
  }
}
BENCHMARK(BM_ClosedLoopNormalBuildAndRun)->Unit(benchmark::kMillisecond);

}  // namespace
