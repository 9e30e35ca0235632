// One simulated second of the plant under a pressure profile (target: ≤ 0.5 ms on one
// core at the default step). Requests are issued every controller sample, as the closed loop does.
// Measured on the shared 2-core machine (load ≈ 6), CPU time: 10 273 steps, 2.2 ms (165 M
// instructions under callgrind) with every step ≤ max_step_s; 2 018 steps, 0.39–0.41 ms (37 M
// instructions) once held steps (fork stuck, sleeve blocked or at an end stop) integrate only ω_i
// with up to 32·max_step_s. With k_fs = 1e6 N/m: 8 475 steps, 1.1 ms; 1.5 k steps once the sliding
// fork against a blocked sleeve or an end stop follows its closed form (AnchoredFork) with the same
// long steps.

#include <benchmark/benchmark.h>

#include "sim/config/config.hpp"
#include "sim/plant/open_loop.hpp"
#include "sim/plant/plant.hpp"

namespace {

using namespace dctsync::sim::plant;

void BM_PlantOneSecond(benchmark::State& bench) {
  const dctsync::config::Config config;
  const Plant plant(TruePlantParams(config), PlantSetupOf(config));
  const double ts = config.controller.sample_time_s;
  std::vector<PlantEvent> events;
  events.reserve(256);
  for (auto _ : bench) {
    PlantState s = plant.InitialState(InitialInputSpeed(config, plant));
    events.clear();
    for (int k = 0; k * ts < 1.0; ++k) {
      const double t = k * ts;
      // Engage the positive gear, release, engage the negative one.
      const double p1 = t >= 0.02 && t < 0.45 ? 6.0e5 : 0.0;
      const double p2 = t >= 0.5 && t < 0.95 ? 9.0e5 : 1.0e5;
      plant.CommandPressures(s, t, p1, p2);
      plant.Advance(s, t + ts, &events);
    }
    benchmark::DoNotOptimize(s.x.sleeve_position_m);
    bench.counters["steps"] = static_cast<double>(s.steps);
    bench.counters["events"] = static_cast<double>(events.size());
  }
}
BENCHMARK(BM_PlantOneSecond)->Unit(benchmark::kMillisecond);

}  // namespace
