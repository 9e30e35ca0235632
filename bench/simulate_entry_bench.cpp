// The work of one `dctsync.simulate(scenario="normal", trace=False)` call in C++ alone: the
// configuration resolved from the request, the closed loop built and run, metrics.json's document
// built (not rendered). bench/python_simulate.sh sets the Python call beside it and beside
// BM_ClosedLoopNormalBuildAndRun (the closed loop on a resolved configuration).

#include <benchmark/benchmark.h>

#include "apps/entry/entry_points.hpp"

namespace {

using namespace dctsync;

void BM_SimulateEntryNormal(benchmark::State& state) {
  config::ConfigRequest request;
  request.scenario_name = "normal";
  for (auto _ : state) {
    auto output = apps::RunSimulateCommand(request, {.open_loop = false, .record_trace = false});
    benchmark::DoNotOptimize(output.documents);
  }
}
BENCHMARK(BM_SimulateEntryNormal)->Unit(benchmark::kMillisecond);

}  // namespace
