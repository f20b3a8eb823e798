// Fuzz target: bytes → a sequence of graph operations (start, visit with a generated descriptor, add frontier,
// connect, remove, check target, reopen) with arbitrary ids and positions. Checked builds run checkInvariants after
// every mutation; a failed operation must leave the graph unchanged (GRAPH-10).

#include <cstdint>
#include <vector>

#include "fuzz/byte_reader.h"
#include "omnitopo/core/topo_graph.h"

namespace {
using namespace omnitopo;

Descriptor descriptorFrom(fuzz::ByteReader& in, int n, float d_max) {
  std::vector<float> r(static_cast<std::size_t>(n), d_max);
  const std::uint8_t pattern = in.take<std::uint8_t>();
  for (int j = 0; j < n; ++j) {
    const std::uint8_t b = (j % 8 == 0) ? in.take<std::uint8_t>() : pattern;
    r[static_cast<std::size_t>(j)] = b >= 128 ? d_max : d_max * static_cast<float>(b + 1) / 128.0f;
  }
  return Descriptor::fromRanges(r, d_max).value();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  GraphConfig cfg = in.take<std::uint8_t>() % 2 ? GraphConfig{} : GraphConfig::paperLiteral();
  cfg.descriptor.sector_deg = 10.0;  // 36 sectors keep each operation cheap
  auto created = TopoGraph::create(cfg);
  if (!created.ok()) __builtin_trap();
  TopoGraph g = std::move(created).value();
  const int n = cfg.descriptor.sectorCount();
  const float d_max = static_cast<float>(cfg.descriptor.d_max);
  for (int step = 0; step < 64 && !in.empty(); ++step) {
    const std::uint8_t op = in.take<std::uint8_t>() % 7;
    const NodeId a{in.below(static_cast<std::uint32_t>(g.idCount() + 2))};
    const NodeId b{in.below(static_cast<std::uint32_t>(g.idCount() + 2))};
    const Vec3 p(in.take<std::int8_t>() / 8.0, in.take<std::int8_t>() / 8.0, 1.0);
    const TopoGraph before = g;
    bool ok = true;
    switch (op) {
      case 0: ok = g.addStart(p, descriptorFrom(in, n, d_max)).ok(); break;
      case 1: ok = g.visit(a, p, descriptorFrom(in, n, d_max)).ok(); break;
      case 2: ok = g.addFrontier(p, a).ok(); break;
      case 3: ok = g.connect(a, b).ok(); break;
      case 4: ok = g.removeFrontier(a).ok(); break;
      case 5: ok = g.checkTarget(a, p, descriptorFrom(in, n, d_max)).ok(); break;
      case 6: ok = g.reopen().ok(); break;
    }
    if (!ok && !(g == before)) __builtin_trap();
  }
  g.checkInvariants();
  return 0;
}
