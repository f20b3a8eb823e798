#pragma once
// A uniform hash grid over node positions: radius queries cost the same whatever the graph's size, as long
// as the density of nodes is bounded (GRAPH-7).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/node_id.h"
#include "omnitopo/core/state_bytes.h"

namespace omnitopo {

/// Node ids bucketed by the cubic cell of their position.
class SpatialHash {
 public:
  /// Cells of edge cell_size metres (> 0).
  explicit SpatialHash(double cell_size);
  /// Adds id at p (finite). Precondition: id not present.
  void insert(NodeId id, const Vec3& p);
  /// Removes id that was inserted at p.
  void erase(NodeId id, const Vec3& p);
  /// Ids whose position is within radius of p (Euclidean, ≤), ascending. positionOf(id) gives a node's position.
  template <class PositionOf>
  std::vector<NodeId> within(const Vec3& p, double radius, const PositionOf& positionOf) const;
  /// True when id is stored in the cell of p.
  bool containsAt(NodeId id, const Vec3& p) const;
  /// Number of ids stored.
  std::size_t size() const { return size_; }
  /// Bytes held: buckets, cell records and id vectors (capacities).
  std::size_t bytes() const;
  /// Same cell size and the same ids in every cell, whatever their order of insertion within a cell.
  bool operator==(const SpatialHash& other) const;
  /// Its state for a checkpoint: the bucket count, then each cell's key and ids with their capacity.
  void saveState(StateWriter& out) const;
  /// Replaces the contents with saveState's bytes (the cell size stays this one's); on a fault the reader holds
  /// the error and the hash is empty.
  void loadState(StateReader& in);

 private:
  struct Key {
    std::int64_t x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept;
  };
  Key keyOf(const Vec3& p) const;
  double cell_;
  std::unordered_map<Key, std::vector<NodeId>, KeyHash> cells_;
  std::size_t size_ = 0;
};

template <class PositionOf>
std::vector<NodeId> SpatialHash::within(const Vec3& p, double radius, const PositionOf& positionOf) const {
  std::vector<NodeId> out;
  const Key lo = keyOf(p - Vec3::Constant(radius)), hi = keyOf(p + Vec3::Constant(radius));
  for (std::int64_t x = lo.x; x <= hi.x; ++x)
    for (std::int64_t y = lo.y; y <= hi.y; ++y)
      for (std::int64_t z = lo.z; z <= hi.z; ++z) {
        const auto it = cells_.find(Key{x, y, z});
        if (it == cells_.end()) continue;
        for (NodeId id : it->second)
          if ((positionOf(id) - p).norm() <= radius) out.push_back(id);
      }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace omnitopo
