#pragma once
// Strong node ids: stable, never reused (GRAPH-6).

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace omnitopo {

/// Identifier of a graph node; NodeId{} is invalid.
struct NodeId {
  /// The value of the invalid id (never handed out).
  static constexpr std::uint32_t kInvalid = std::numeric_limits<std::uint32_t>::max();
  /// The id's number: TopoGraph hands ids out in increasing order from 0 and never reuses one (GRAPH-6).
  std::uint32_t value = kInvalid;
  /// False for NodeId{} (kInvalid).
  constexpr bool valid() const { return value != kInvalid; }
  /// Ordered by value: ascending ids are creation order.
  constexpr auto operator<=>(const NodeId&) const = default;
};

}  // namespace omnitopo

/// \cond STD_SPECIALISATIONS
template <>
struct std::hash<omnitopo::NodeId> {
  std::size_t operator()(const omnitopo::NodeId& id) const noexcept { return std::hash<std::uint32_t>{}(id.value); }
};
/// \endcond
