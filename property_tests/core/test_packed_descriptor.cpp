// The graph's stored descriptors (spec/core.md GRAPH-13): rounded down to a byte per sector, never more free space
// than the frame showed, and what the graph reads.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "core/packed_descriptor.h"
#include "core/topo_graph.h"
#include "core/visibility.h"

using namespace omnitopo;

namespace {

// Ranges with the hard cases: d_max itself, just below it, the code grid's own points, below one step, uniform.
rc::Gen<Descriptor> genDescriptor() {
  return rc::gen::mapcat(rc::gen::element(1.0f, 4.9f, 5.0f, 7.5f, 1000.0f), [](float d_max) {
    return rc::gen::map(rc::gen::container<std::vector<int>>(180, rc::gen::inRange(0, 1 << 20)),
                        [d_max](const std::vector<int>& raw) {
                          std::vector<float> r(raw.size());
                          const float step = d_max / PackedDescriptor::kLevels;
                          for (std::size_t j = 0; j < raw.size(); ++j) {
                            const int kind = raw[j] % 5, v = raw[j] / 5;
                            switch (kind) {
                              case 0: r[j] = d_max; break;
                              case 1: r[j] = std::nextafter(d_max, 0.0f); break;
                              case 2: r[j] = static_cast<float>(1 + v % PackedDescriptor::kLevels) * step; break;
                              case 3: r[j] = std::max(1e-6f, step * static_cast<float>(v % 1000) / 1000.0f); break;
                              default: r[j] = std::max(1e-6f, d_max * static_cast<float>(v) / (1 << 18)); break;
                            }
                            r[j] = std::min(r[j], d_max);
                          }
                          return Descriptor::fromRanges(std::move(r), d_max).value();
                        });
  });
}

}  // namespace

// spec: GRAPH-13
RC_GTEST_PROP(PackedDescriptor, roundsEveryRangeDownByLessThanOneStep, ()) {
  const Descriptor D = *genDescriptor();
  const PackedDescriptor P = PackedDescriptor::pack(D);
  RC_ASSERT(P.size() == D.size());
  RC_ASSERT(P.dMax() == D.dMax());
  RC_ASSERT(P.bytes() == static_cast<std::size_t>(D.size()));
  const Descriptor U = P.unpack();
  for (int j = 0; j < D.size(); ++j) {
    RC_ASSERT(U[j] == P.range(j));
    RC_ASSERT(U[j] > 0.0f);
    RC_ASSERT(U[j] <= D[j]);
    RC_ASSERT(D[j] - U[j] < P.step() * (1.0f + 1e-5f));
    RC_ASSERT(U.isEmptySector(j) == D.isEmptySector(j));
  }
  RC_ASSERT(PackedDescriptor::pack(U) == P);  // the code grid's points are kept exactly
}

// spec: GRAPH-13
RC_GTEST_PROP(PackedDescriptor, aSightLineClearInTheStoredViewIsClearInTheFrames, ()) {
  const Descriptor D = *genDescriptor();
  const Descriptor U = PackedDescriptor::pack(D).unpack();
  const SectorGeometry geometry(D.size());
  VisibilityConfig cfg;
  cfg.rule = *rc::gen::element(SightRule::Corridor, SightRule::Window);
  cfg.corridor_half_width = *rc::gen::element(0.0, 0.05, 0.25);
  const Eigen::Vector3d origin(1.0, -2.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const double bearing = *rc::gen::inRange(0, 3600) * 0.1 * M_PI / 180.0;
    const double r = *rc::gen::inRange(1, 1000) * 0.001 * D.dMax();
    const Eigen::Vector3d target = origin + Eigen::Vector3d(r * std::cos(bearing), r * std::sin(bearing), 0.0);
    if (sightLine(U, geometry, origin, target, 0.6, cfg) == Sight::Clear)
      RC_ASSERT(sightLine(D, geometry, origin, target, 0.6, cfg) == Sight::Clear);
  }
}

// spec: GRAPH-13
TEST(PackedDescriptor, theGraphStoresAndReadsTheRoundedDescriptor) {
  GraphConfig cfg;
  TopoGraph g = TopoGraph::create(cfg).value();
  const int n = cfg.descriptor.sectorCount();
  const float d_max = static_cast<float>(cfg.descriptor.d_max);
  // A wall 1.23456 m away to the east, open elsewhere: the stored wall is nearer by less than one step.
  std::vector<float> r(static_cast<std::size_t>(n), d_max);
  for (int j = 0; j < n / 8; ++j) r[static_cast<std::size_t>(j)] = r[static_cast<std::size_t>(n - 1 - j)] = 1.23456f;
  const Descriptor D = Descriptor::fromRanges(r, d_max).value();
  ASSERT_TRUE(g.addStart(Vec3(0, 0, 1), D).ok());
  const PackedDescriptor& stored = g.find(g.start())->descriptor;
  EXPECT_EQ(stored, PackedDescriptor::pack(D));
  EXPECT_LT(stored.range(0), 1.23456f);
  EXPECT_GT(stored.range(0), 1.23456f - d_max / 255.0f);
  EXPECT_EQ(stored.range(n / 2), d_max);
  EXPECT_EQ(stored.bytes(), static_cast<std::size_t>(n));
}
