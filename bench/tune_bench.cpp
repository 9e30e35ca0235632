// Tuning benchmark: one evaluation of the default tuning problem (its scenarios and Monte Carlo
// draws simulated, transport-loop margins), on one thread and on all cores; the margins alone; and
// the held-out validation (every built-in scenario and the default validation draws, baseline and
// tuned) on all cores.

#include <benchmark/benchmark.h>

#include "optimize/tuning/default_design_vector.hpp"
#include "optimize/tuning/tuning_problem.hpp"
#include "optimize/tuning/validation.hpp"
#include "sim/closed_loop/closed_loop.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace {

using namespace dctsync;

config::Config Resolve(const std::optional<std::string>& scenario, const std::vector<std::string>& sets) {
  config::ConfigRequest request{scenario, std::nullopt, sets};
  config::Config c = config::ResolveConfig(request, sim::BuiltinScenarioPatch).config;
  c.controller.transport.derive_from_model = false;
  return c;
}

optimize::TuningProblem DefaultProblem(int threads) {
  const config::Config base = Resolve(std::nullopt, {});
  return optimize::TuningProblem(base, optimize::BuildTuningCases(base, Resolve, {}),
                                 optimize::DefaultDesignVariables(base), optimize::GoalOf(base.tune), threads);
}

void BM_TuningEvaluation(benchmark::State& state) {
  const auto problem = DefaultProblem(static_cast<int>(state.range(0)));
  const auto x = problem.vector().start();
  for (auto _ : state) {
    auto e = problem.Evaluate(x);
    benchmark::DoNotOptimize(e.objective);
  }
  state.counters["cases"] = static_cast<double>(problem.cases().size());
}
BENCHMARK(BM_TuningEvaluation)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// One task of the evaluation's fan-out alone: the closed-loop run of case `range(0)` at the start
// point (the per-task times show how evenly the cases can be spread over two threads).
void BM_TuningCase(benchmark::State& state) {
  const auto problem = DefaultProblem(1);
  const auto& c = problem.cases()[static_cast<std::size_t>(state.range(0))];
  const config::Config at = problem.ConfigAt(problem.vector().start());
  config::Config config = c.config;
  config.controller = at.controller;
  for (auto _ : state) benchmark::DoNotOptimize(sim::closed_loop::RunClosedLoop(config).engagements);
  state.counters["simulated_s"] = config.scenario.duration_s;
}
BENCHMARK(BM_TuningCase)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

void BM_TransportMarginConstraints(benchmark::State& state) {
  const auto problem = DefaultProblem(1);
  const auto x = problem.vector().start();
  for (auto _ : state) benchmark::DoNotOptimize(problem.MarginConstraints(x));
}
BENCHMARK(BM_TransportMarginConstraints)->Unit(benchmark::kMillisecond);

void BM_Validation(benchmark::State& state) {
  const config::Config base = Resolve(std::nullopt, {});
  const auto problem = DefaultProblem(0);
  const auto cases = optimize::BuildValidationCases(base, Resolve, {});
  for (auto _ : state) {
    auto r = optimize::RunValidation(cases, problem.vector(), problem.vector().start(), base.tune.weights, {}, {}, 0);
    benchmark::DoNotOptimize(r.tuned_mean_objective);
  }
  state.counters["cases"] = static_cast<double>(cases.size());
}
BENCHMARK(BM_Validation)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
