#pragma once
// A waypoint's descriptor as the graph stores it: one byte per sector, each range rounded down to a multiple of
// d_max/255 (spec GRAPH-13). Rounding down only makes the stored view more cautious: a sight line that is clear in
// the stored descriptor is clear in the frame's own, so the redundancy filter never drops a frontier the frame did
// not see, and no edge is added that the frame would not have.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/descriptor.h"

namespace omnitopo {

class PackedDescriptor {
 public:
  /// Codes per metre range: code q stands for q·d_max/kLevels; kLevels is exactly d_max (an empty sector).
  static constexpr int kLevels = 255;

  /// An empty packed descriptor (no sectors); frontier nodes hold one.
  PackedDescriptor() = default;
  /// D rounded down to the code grid (GRAPH-13).
  static PackedDescriptor pack(const Descriptor& D);

  /// The stored ranges as a descriptor: entry j is range(j).
  Descriptor unpack() const;
  /// The stored range of sector j, metres: ≤ the packed range and within d_max/kLevels below it.
  float range(int j) const;

  int size() const { return static_cast<int>(codes_.size()); }
  bool empty() const { return codes_.empty(); }
  float dMax() const { return d_max_; }
  /// Metres per code, d_max/kLevels.
  float step() const { return d_max_ / static_cast<float>(kLevels); }
  /// Bytes held (capacity).
  std::size_t bytes() const { return codes_.capacity(); }

  bool operator==(const PackedDescriptor&) const = default;

 private:
  float decode(std::uint8_t q) const;
  std::vector<std::uint8_t> codes_;
  float d_max_ = 0.0f;
};

}  // namespace omnitopo
