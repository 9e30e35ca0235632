// Sweep throughput: cases per second of a 64-case Monte Carlo of the table 5.1 truth factors, on
// 1 and 2 threads (the target: >= 1.8x on 2 cores), for the closed-loop and the margins analysis.

#include <benchmark/benchmark.h>

#include "optimize/parallel/parallel_map.hpp"
#include "optimize/sweep/sweep_case.hpp"

namespace {

using namespace dctsync;

optimize::sweep::SweepSetup Setup(const char* analysis) {
  std::string axes;
  for (const char* f : {"actuator_delay", "valve_time_constant", "fork_viscous_friction", "coupling_stiffness", "cone_friction"})
    axes += std::string(axes.empty() ? "" : ",") + R"({"path": "scenario.truth.factors.)" + f +
            R"(", "factor_min": 0.5, "factor_max": 1.5})";
  return optimize::sweep::PrepareSweep({std::nullopt, std::nullopt,
                                        {std::string(R"(sweep={"mode": "monte_carlo", "cases": 64, "analysis": ")") +
                                         analysis + R"(", "axes": [)" + axes + "]}"}});
}

void Run(benchmark::State& state, const char* analysis) {
  const auto setup = Setup(analysis);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::size_t bytes = 0;
    const auto out = optimize::ParallelMap(setup.plan.cases, [&](std::size_t i) { return optimize::sweep::RunSweepCase(setup, i); },
                                           threads);
    for (const auto& o : out) bytes += o.rows.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * setup.plan.cases));  // items/s = cases/s
}

void BM_SweepClosedLoop(benchmark::State& state) { Run(state, "closed_loop"); }
void BM_SweepMargins(benchmark::State& state) { Run(state, "margins"); }
BENCHMARK(BM_SweepClosedLoop)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SweepMargins)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
