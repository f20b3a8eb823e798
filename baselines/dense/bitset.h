#pragma once
// One bit per grid cell, for the dense baseline's per-cell flags (frontier, dormant, per-frame scratch).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace omnitopo::dense {

/// A fixed-size set of bits, all clear at first.
class Bitset {
 public:
  Bitset() = default;
  explicit Bitset(std::size_t n) : words_((n + 63) / 64, 0), size_(n) {}
  std::size_t size() const noexcept { return size_; }
  bool test(std::size_t i) const noexcept { return (words_[i >> 6] >> (i & 63)) & 1u; }
  void set(std::size_t i) noexcept { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
  void reset(std::size_t i) noexcept { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
  void clear() noexcept { std::fill(words_.begin(), words_.end(), 0); }
  /// The word holding bits 64 w .. 64 w + 63 (for scanning).
  std::uint64_t word(std::size_t w) const noexcept { return words_[w]; }
  std::size_t wordCount() const noexcept { return words_.size(); }
  /// Bytes held (capacity).
  std::size_t bytes() const noexcept { return words_.capacity() * sizeof(std::uint64_t); }

 private:
  std::vector<std::uint64_t> words_;
  std::size_t size_ = 0;
};

}  // namespace omnitopo::dense
