#pragma once
// Internal: the local search's random generator (splitmix64), fixed and portable: std distributions differ
// between standard libraries, and every ATSP answer must be the same for the same seed everywhere.

#include <cstdint>

namespace omnitopo::atsp::detail {

/// splitmix64: next() is a pure function of the seed and the number of draws so far.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, bound), bound >= 1 (the modulo bias is irrelevant here).
  int below(int bound) { return static_cast<int>(next() % static_cast<std::uint64_t>(bound)); }

 private:
  std::uint64_t s_;
};

}  // namespace omnitopo::atsp::detail
