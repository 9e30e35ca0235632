// Benchmarks of the design/ toolkit on a representative stiff 5th-order integrating plant with
// delay (m_f = 0.35, m_s = 0.25, k = 1e5, c = 100, μa = 200, μs = 100, a = 1e-3, τ = 6.5 ms),
// T = 3.125 ms, one sample of control delay, PID K = 0.3·3.74e4, Ki = 52 1/s, Kd = 4.81 ms.

#include <benchmark/benchmark.h>

#include "design/frequency_response.hpp"
#include "design/loop_analysis.hpp"
#include "design/margins.hpp"
#include "design/pid.hpp"
#include "design/root_locus.hpp"
#include "design/stability_region.hpp"
#include "design/step_response.hpp"
#include "design/zoh.hpp"
#include "sim/analysis/design_study.hpp"
#include "sim/config/config_loader.hpp"
#include "sim/scenarios/builtin_scenarios.hpp"

namespace {

using namespace dctsync::design;

constexpr double kT = 3.125e-3;
const PidController kPid{0.3 * 3.74e4, 52.0, 4.81e-3};
const PidController kPd{0.3 * 3.74e4, 0.0, 4.81e-3};

TransferFunction Plant() {
  const double mf = 0.35, ms = 0.25, k = 1e5, c = 100, mua = 200, mus = 100, a = 1e-3;
  const Polynomial cubic{mf * ms, c * (mf + ms) + mf * mus + ms * mua,
                         k * (ms + mf) + c * (mua + mus) + mus * mua, k * (mua + mus)};
  return {{ms, c + mus, k}, Polynomial{a, 1.0} * Polynomial{1.0, 0.0} * cubic, 6.5e-3};
}

const DiscreteTransferFunction& DiscretePlant() {
  static const DiscreteTransferFunction p = Discretize(Plant(), kT);
  return p;
}

DiscreteTransferFunction Loop(const PidController& c) {
  return Series(Series(DiscretePid(c, kT), DiscretePlant()), PureDelay(1, kT));
}

void BM_Discretize(benchmark::State& state) {
  const TransferFunction g = Plant();
  for (auto _ : state) benchmark::DoNotOptimize(Discretize(g, kT));
}
BENCHMARK(BM_Discretize)->Unit(benchmark::kMicrosecond);

void BM_KmaxPid(benchmark::State& state) {
  const DiscreteTransferFunction shape = Loop(WithGain(kPid, 1.0));
  for (auto _ : state) benchmark::DoNotOptimize(LargestStableGain(shape));
}
BENCHMARK(BM_KmaxPid)->Unit(benchmark::kMicrosecond);

void BM_KmaxPd(benchmark::State& state) {
  const DiscreteTransferFunction shape = Loop(WithGain(kPd, 1.0));
  for (auto _ : state) benchmark::DoNotOptimize(LargestStableGain(shape));
}
BENCHMARK(BM_KmaxPd)->Unit(benchmark::kMicrosecond);

void BM_KmaxContinuousWithDelay(benchmark::State& state) {
  const TransferFunction shape = Series(ContinuousPid(WithGain(kPid, 1.0)), Plant());
  for (auto _ : state) benchmark::DoNotOptimize(LargestStableGain(shape));
}
BENCHMARK(BM_KmaxContinuousWithDelay)->Unit(benchmark::kMicrosecond);

void BM_MarginsDiscrete(benchmark::State& state) {
  const DiscreteTransferFunction loop = Loop(kPid);
  for (auto _ : state) benchmark::DoNotOptimize(ComputeMargins(loop));
}
BENCHMARK(BM_MarginsDiscrete)->Unit(benchmark::kMicrosecond);

void BM_FrequencyResponse2000(benchmark::State& state) {
  const DiscreteTransferFunction loop = Loop(kPid);
  const FrequencyFunction f = ToFrequencyFunction(loop);
  const std::vector<double> grid = DefaultGrid(f, 2000);
  for (auto _ : state) benchmark::DoNotOptimize(ComputeFrequencyResponse(f, grid));
}
BENCHMARK(BM_FrequencyResponse2000)->Unit(benchmark::kMicrosecond);

void BM_StepDiscretePid(benchmark::State& state) {
  const DiscreteTransferFunction loop = Loop(kPid);
  for (auto _ : state) benchmark::DoNotOptimize(ClosedLoopStep(loop));
}
BENCHMARK(BM_StepDiscretePid)->Unit(benchmark::kMicrosecond);

void BM_StepDiscretePd(benchmark::State& state) {
  const DiscreteTransferFunction loop = Loop(kPd);
  for (auto _ : state) benchmark::DoNotOptimize(ClosedLoopStep(loop));
}
BENCHMARK(BM_StepDiscretePd)->Unit(benchmark::kMicrosecond);

void BM_StepContinuousWithDelay(benchmark::State& state) {
  const TransferFunction loop = Series(ContinuousPid(kPd), Plant());
  for (auto _ : state) benchmark::DoNotOptimize(ClosedLoopStep(loop));
}
BENCHMARK(BM_StepContinuousWithDelay)->Unit(benchmark::kMillisecond);

void BM_AnalyzeLoopDiscretePid(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzeLoop(DiscretePlant(), kPid, 1));
}
BENCHMARK(BM_AnalyzeLoopDiscretePid)->Unit(benchmark::kMillisecond);

void BM_StabilityRegionDiscretePid(benchmark::State& state) {
  const DiscreteTransferFunction path = Series(DiscretePlant(), PureDelay(1, kT));
  for (auto _ : state) benchmark::DoNotOptimize(ComputeStabilityRegion(path, kPid));
}
BENCHMARK(BM_StabilityRegionDiscretePid)->Unit(benchmark::kMillisecond);

// The default analysis of `dctsync design` (thesis baseline, no --config), in process and without
// writing files: the transport model G_t(s) of the plant section with its input delay, its exact ZOH
// discretisation at T_s (fractional delay), the integrating fit and the ultimate cycle of P control,
// the tuning rules (Ziegler–Nichols step and ultimate cycle, AMIGO, SIMC), and for each of the two
// loops, PID and PD at K = 0.3·K̃ with one sample of control delay: k_max, gain/phase/delay margins,
// Ms, Mt and the disk margin, the 2000-point open-loop and S/T responses, the closed-loop step, and
// the stabilizing (K, K_i) region at its K_d (D-decomposition, with the part meeting the margins).
void BM_DesignDefaultBothLoops(benchmark::State& state) {
  const dctsync::config::Config config =
      dctsync::config::ResolveConfig(dctsync::config::ConfigRequest{}, dctsync::sim::BuiltinScenarioPatch).config;
  for (auto _ : state) benchmark::DoNotOptimize(dctsync::sim::RunDesignStudy(config).loops.size());
}
BENCHMARK(BM_DesignDefaultBothLoops)->Unit(benchmark::kMillisecond);

}  // namespace
