#pragma once
// A set of grid cells as one bit per cell of a GroundTruth grid.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace omnitopo::sim {

/// One bit per cell, with a running count of the set bits.
class CellSet {
 public:
  CellSet() = default;
  /// An empty set over n cells.
  explicit CellSet(std::size_t n) : bits_((n + 63) / 64, 0), size_(n) {}
  /// Number of cells the set ranges over; valid indices are below it.
  std::size_t universe() const noexcept { return size_; }
  /// Cell i is in the set; precondition: i < universe() (not checked).
  bool test(std::size_t i) const noexcept { return (bits_[i >> 6] >> (i & 63)) & 1u; }
  /// Inserts cell i; true when it was not in the set before.
  bool insert(std::size_t i) noexcept {
    std::uint64_t& word = bits_[i >> 6];
    const std::uint64_t mask = std::uint64_t{1} << (i & 63);
    if (word & mask) return false;
    word |= mask;
    ++count_;
    return true;
  }
  /// Number of cells in the set.
  std::size_t count() const noexcept { return count_; }
  /// Bytes held (capacity).
  std::size_t memoryBytes() const noexcept { return bits_.capacity() * sizeof(std::uint64_t); }
  /// The 64-bit words, cell i in bit i % 64 of word i / 64.
  const std::vector<std::uint64_t>& words() const noexcept { return bits_; }
  /// The set over n cells with these words ((n + 63) / 64 of them, no bit at or above n set); false otherwise.
  bool assignWords(std::size_t n, std::vector<std::uint64_t> words) {
    if (words.size() != (n + 63) / 64 || (n % 64 != 0 && !words.empty() && (words.back() >> (n % 64)) != 0))
      return false;
    std::size_t count = 0;
    for (const std::uint64_t w : words) count += static_cast<std::size_t>(__builtin_popcountll(w));
    bits_ = std::move(words);
    size_ = n;
    count_ = count;
    return true;
  }

 private:
  std::vector<std::uint64_t> bits_;
  std::size_t size_ = 0;
  std::size_t count_ = 0;
};

}  // namespace omnitopo::sim
