#include "optimize/solver/random.hpp"

namespace dctsync::optimize {

std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::uint64_t UniformIndex(std::mt19937_64& rng, std::uint64_t n) {
  const auto i = static_cast<std::uint64_t>(Uniform01(rng) * static_cast<double>(n));
  return i < n ? i : n - 1;
}

}  // namespace dctsync::optimize
