#pragma once
// Portable seeded random numbers (the same draws on every standard library).

#include <cstdint>
#include <random>

namespace dctsync::optimize {

/// Returns an independent seed for stream `stream` derived from `seed` (SplitMix64 mixing).
std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream);

/// Returns a uniform draw in [0, 1) from 53 random bits (std distributions are not portable).
double Uniform01(std::mt19937_64& rng);

/// Returns a uniform integer in [0, n) for n >= 1.
std::uint64_t UniformIndex(std::mt19937_64& rng, std::uint64_t n);

}  // namespace dctsync::optimize
