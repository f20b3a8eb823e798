#include "omnitopo/core/spatial_hash.h"

#include <algorithm>
#include <cmath>

#include "omnitopo/core/contract.h"

namespace omnitopo {

SpatialHash::SpatialHash(double cell_size) : cell_(cell_size) {
  OMNITOPO_EXPECTS("GRAPH-7", std::isfinite(cell_size) && cell_size > 0.0);
}

std::size_t SpatialHash::KeyHash::operator()(const Key& k) const noexcept {
  // Large odd multipliers spread neighbouring cells over the buckets.
  const auto ux = static_cast<std::uint64_t>(k.x), uy = static_cast<std::uint64_t>(k.y),
             uz = static_cast<std::uint64_t>(k.z);
  return static_cast<std::size_t>(ux * 0x9E3779B97F4A7C15ull ^ uy * 0xC2B2AE3D27D4EB4Full ^ uz * 0x165667B19E3779F9ull);
}

SpatialHash::Key SpatialHash::keyOf(const Vec3& p) const {
  return {static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)),
          static_cast<std::int64_t>(std::floor(p.z() / cell_))};
}

void SpatialHash::insert(NodeId id, const Vec3& p) {
  OMNITOPO_EXPECTS("GRAPH-7", p.allFinite() && !containsAt(id, p));
  cells_[keyOf(p)].push_back(id);
  ++size_;
}

void SpatialHash::erase(NodeId id, const Vec3& p) {
  const auto it = cells_.find(keyOf(p));
  OMNITOPO_EXPECTS("GRAPH-7", it != cells_.end());
  auto& ids = it->second;
  const auto pos = std::find(ids.begin(), ids.end(), id);
  OMNITOPO_EXPECTS("GRAPH-7", pos != ids.end());
  ids.erase(pos);
  if (ids.empty()) cells_.erase(it);
  --size_;
}

bool SpatialHash::containsAt(NodeId id, const Vec3& p) const {
  const auto it = cells_.find(keyOf(p));
  return it != cells_.end() && std::find(it->second.begin(), it->second.end(), id) != it->second.end();
}

std::size_t SpatialHash::bytes() const {
  // Each map entry is a heap node holding the key, the vector and the chain pointer.
  std::size_t b = cells_.bucket_count() * sizeof(void*);
  for (const auto& [key, ids] : cells_)
    b += sizeof(key) + sizeof(std::vector<NodeId>) + sizeof(void*) + sizeof(std::size_t) +
         ids.capacity() * sizeof(NodeId);
  return b;
}

bool SpatialHash::operator==(const SpatialHash& other) const {
  if (cell_ != other.cell_ || size_ != other.size_ || cells_.size() != other.cells_.size()) return false;
  for (const auto& [key, ids] : cells_) {
    const auto it = other.cells_.find(key);
    if (it == other.cells_.end()) return false;
    auto a = ids, b = it->second;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a != b) return false;
  }
  return true;
}

void SpatialHash::saveState(StateWriter& out) const {
  out.u64(cells_.bucket_count());
  out.u64(cells_.size());
  for (const auto& [key, ids] : cells_) {
    out.u64(static_cast<std::uint64_t>(key.x));
    out.u64(static_cast<std::uint64_t>(key.y));
    out.u64(static_cast<std::uint64_t>(key.z));
    out.vector(ids, [](StateWriter& w, NodeId id) { w.u32(id.value); });
  }
}

void SpatialHash::loadState(StateReader& in) {
  cells_.clear();
  size_ = 0;
  const std::uint64_t buckets = in.u64("index.buckets"), cells = in.u64("index.cells");
  if (!in.ok()) return;
  // The bucket count is restored because bytes() counts it; a key takes 24 bytes and its ids 16 more.
  if (cells > in.remaining() / 40) return in.truncated(cells, 40, "index.cells");
  if (!in.spend(buckets, sizeof(void*)) || cells > buckets)
    return in.failAt(
        "an index of " + std::to_string(cells) + " cells in " + std::to_string(buckets) + " buckets does not fit",
        "index");
  cells_.rehash(static_cast<std::size_t>(buckets));
  for (std::uint64_t c = 0; c < cells && in.ok(); ++c) {
    Key key{};
    key.x = static_cast<std::int64_t>(in.u64("index.key"));
    key.y = static_cast<std::int64_t>(in.u64("index.key"));
    key.z = static_cast<std::int64_t>(in.u64("index.key"));
    std::vector<NodeId> ids;
    in.vector(ids, "index.ids", 4, [](StateReader& r, NodeId& id) { id = NodeId{r.u32("index.id")}; });
    if (!in.ok()) break;
    if (ids.empty()) return in.failAt("an index cell holds no id", "index.ids");
    size_ += ids.size();
    if (!cells_.emplace(key, std::move(ids)).second) return in.failAt("an index cell appears twice", "index.key");
  }
  if (!in.ok()) {
    cells_.clear();
    size_ = 0;
  }
}

}  // namespace omnitopo
