#pragma once
// Portable draws from std::mt19937_64: the standard distributions differ between libraries, these do not,
// so a seed gives the same worlds and frames everywhere.

#include <cmath>
#include <cstdint>
#include <random>

namespace omnitopo::sim {

/// Uniform in [0, 1) with 53 random bits.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
/// Uniform in [a, b).
inline double uniform(std::mt19937_64& rng, double a, double b) { return a + (b - a) * uniform01(rng); }
/// Standard normal by Box-Muller (one value per call, two uniforms).
inline double standardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}
/// A generator seeded with (seed, stream): independent streams from one user seed.
inline std::mt19937_64 seededRng(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  return std::mt19937_64(seq);
}

}  // namespace omnitopo::sim
