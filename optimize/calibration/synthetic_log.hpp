#pragma once
// Synthetic logs from a hidden truth (for tests, benchmarks and studies of the calibration): the
// trace.csv of `simulate --open-loop` on the truth, read back as a log, with seeded Gaussian
// noise (Box–Muller on 53-bit uniforms, the same draws on every standard library).

#include <cstdint>
#include <initializer_list>
#include <random>
#include <utility>

#include "optimize/calibration/experiment_simulation.hpp"

namespace dctsync::optimize::calibration {

/// Returns a standard normal draw from `rng`.
double Gauss(std::mt19937_64& rng);

/// Returns `truth` set up for a short open-loop log: `duration_s` (> 0.17 s), rows every `row_s`,
/// a pulse of p1 then one of p2 that move the sleeve inside the neutral detent and back, no quantisation.
config::Config OpenLoopTruth(config::Config truth, double duration_s, double row_s = 1e-3);

/// Returns `truth` set up for a coast-down log at `temperature_C`: no pressure, the input shaft
/// spinning down from the scenario's initial speed for `duration_s`.
config::Config CoastDownTruth(config::Config truth, double temperature_C, double duration_s, double row_s = 2e-3);

/// Returns the experiment whose log is the open-loop trace of `truth` with noise σ (from
/// `experiment.noise`) added to every fitted signal from `seed`.
Experiment SyntheticExperiment(const config::Config& truth, sim::ExperimentParams experiment, std::uint64_t seed);

/// Returns an experiment of `kind` fitting each listed signal with its noise σ (SI).
sim::ExperimentParams FitOf(sim::ExperimentKind kind, std::initializer_list<std::pair<const char*, double>> fit);

}  // namespace dctsync::optimize::calibration
