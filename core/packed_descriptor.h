#pragma once
// The stored form of a waypoint's descriptor: each entry quantized down to one of 255 levels of d_max and
// delta-coded in 4-bit steps. A waypoint keeps it for the rest of the run, a frame's descriptor is dropped with
// the frame. Spec: spec/core.md, DESC-8.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "omnitopo/core/descriptor.h"

namespace omnitopo {

/// Levels of a packed entry: code c in [1, kPackLevels] stands for c·d_max/kPackLevels metres.
inline constexpr int kPackLevels = 255;

/// A descriptor packed for storage; unpack() gives the quantized descriptor every later reader sees.
class PackedDescriptor {
 public:
  /// An empty packed descriptor (no sectors), as a frontier holds.
  PackedDescriptor() = default;
  /// D packed (DESC-8): each entry becomes the largest level ≤ it (the lowest level for entries below it).
  static PackedDescriptor pack(const Descriptor& D);

  /// The quantized descriptor; empty for an empty packed descriptor.
  Descriptor unpack() const;
  /// Number of sectors n (0 when empty).
  int size() const { return static_cast<int>(size_); }
  /// True when it holds no sectors.
  bool empty() const { return size_ == 0; }
  /// d_max in metres.
  float dMax() const { return d_max_; }
  /// Bytes held (capacity of the code stream).
  std::size_t bytes() const { return nibbles_.capacity(); }

  /// Same size, d_max and code stream; the coding is canonical, so packs of descriptors with the same size,
  /// d_max and codes compare equal.
  bool operator==(const PackedDescriptor& other) const = default;

 private:
  static std::vector<std::uint8_t> encode(const Descriptor& D);
  std::vector<std::uint8_t> nibbles_;  // two 4-bit symbols per byte, low half first
  std::uint32_t size_ = 0;
  float d_max_ = 0.0f;
};

/// DESC-8: the level of code c (1 ≤ c ≤ kPackLevels) for d_max; the top level is d_max exactly.
float packLevel(int code, float d_max);
/// DESC-8: the code of entry e in (0, d_max]: the largest c with packLevel(c) ≤ e, at least 1.
int packCode(float e, float d_max);

}  // namespace omnitopo
