// Packed descriptor properties (spec/core.md DESC-8): a waypoint's stored descriptor is its visit's descriptor
// quantized down to 255 levels of d_max, empty sectors kept exact, and packing what it unpacks changes nothing.

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/core/packed_descriptor.h"
#include "omnitopo/core/topo_graph.h"
#include "property_tests/core/generators.h"

using namespace omnitopo;
using namespace omnitopo::testing;

namespace {

/// Entries from below the lowest level up to d_max, each repeated: mostly once, else 2-300 times, so that runs of
/// one code take both run symbols and a run longer than the long one's 273 is split.
rc::Gen<Descriptor> genStoredDescriptor() {
  return rc::gen::mapcat(rc::gen::element(0.01f, 1.0f, 5.0f, 7.5f, 1e4f), [](float d_max) {
    auto entry = rc::gen::weightedOneOf<float>({
        {3, rc::gen::just(d_max)},
        {5,
         rc::gen::map(rc::gen::inRange(1, 100001), [=](int v) { return d_max * static_cast<float>(v) / 100000.0f; })},
    });
    auto times = rc::gen::weightedOneOf<int>({{4, rc::gen::just(1)}, {1, rc::gen::inRange(2, 301)}});
    return rc::gen::map(
        rc::gen::nonEmpty(rc::gen::container<std::vector<std::pair<float, int>>>(rc::gen::pair(entry, times))),
        [=](const std::vector<std::pair<float, int>>& runs) {
          std::vector<float> r;
          for (const auto& [e, k] : runs) r.insert(r.end(), static_cast<std::size_t>(k), e);
          r.resize(std::min<std::size_t>(r.size(), 1000));
          return Descriptor::fromRanges(std::move(r), d_max).value();
        });
  });
}

}  // namespace

// spec: DESC-8
RC_GTEST_PROP(PackedDescriptor, unpacksToEachEntryQuantizedDown, ()) {
  const Descriptor D = *genStoredDescriptor();
  const PackedDescriptor P = PackedDescriptor::pack(D);
  RC_ASSERT(P.size() == D.size());
  RC_ASSERT(P.dMax() == D.dMax());
  const Descriptor Q = P.unpack();
  RC_ASSERT(Q.size() == D.size());
  RC_ASSERT(Q.dMax() == D.dMax());
  RC_ASSERT(Q.entriesInRange());
  const double step = static_cast<double>(D.dMax()) / kPackLevels;
  for (int j = 0; j < D.size(); ++j) {
    RC_ASSERT(Q[j] == packLevel(packCode(D[j], D.dMax()), D.dMax()));
    RC_ASSERT(Q.isEmptySector(j) == D.isEmptySector(j));
    if (D[j] >= packLevel(1, D.dMax())) {
      RC_ASSERT(Q[j] <= D[j]);
      RC_ASSERT(static_cast<double>(D[j]) - Q[j] < step * (1.0 + 1e-6));
    } else {
      RC_ASSERT(Q[j] == packLevel(1, D.dMax()));
    }
  }
  RC_ASSERT(PackedDescriptor::pack(Q) == P);
  RC_ASSERT(P.bytes() <= static_cast<std::size_t>(3 * D.size() + 1) / 2);
}

// spec: DESC-8
TEST(PackedDescriptor, levelsAreIncreasingWithTheTopAtDMax) {
  for (float d_max : {0.01f, 1.0f, 5.0f, 7.5f, 1e4f}) {
    EXPECT_EQ(packLevel(kPackLevels, d_max), d_max);
    EXPECT_EQ(packCode(d_max, d_max), kPackLevels);
    for (int c = 1; c < kPackLevels; ++c) {
      EXPECT_LT(packLevel(c, d_max), packLevel(c + 1, d_max));
      EXPECT_EQ(packCode(packLevel(c, d_max), d_max), c);
    }
  }
}

// spec: DESC-8
TEST(PackedDescriptor, aSmoothWallTakesHalfAByteASector) {
  // A wall 1.5 m away along y = 1.5, empty beyond d_max: the steps between neighbouring sectors stay within the
  // 4-bit symbols except where the wall leaves range and a few grazing sectors.
  const int n = 180;
  std::vector<float> r(n);
  for (int j = 0; j < n; ++j) {
    const double a = (j + 0.5) * 2.0 * std::acos(-1.0) / n;
    const double s = std::sin(a);
    r[static_cast<std::size_t>(j)] = s > 0.3 ? static_cast<float>(std::min(5.0, 1.5 / s)) : 5.0f;
  }
  const PackedDescriptor P = PackedDescriptor::pack(Descriptor::fromRanges(r, 5.0f).value());
  EXPECT_LE(P.bytes(), n / 2 + 12);
  EXPECT_LT(P.bytes(), static_cast<std::size_t>(n) * sizeof(float) / 6);
}

// spec: DESC-8
TEST(PackedDescriptor, anEmptyOneUnpacksToNoSectors) {
  EXPECT_TRUE(PackedDescriptor{}.unpack().empty());
  EXPECT_EQ(PackedDescriptor{}.bytes(), 0u);
}

// spec: DESC-8
RC_GTEST_PROP(PackedDescriptor, aWaypointHoldsItsVisitsDescriptorPacked, ()) {
  GraphConfig cfg;
  const Descriptor D = *genDescriptor(cfg.descriptor.sectorCount(), static_cast<float>(cfg.descriptor.d_max));
  TopoGraph g = TopoGraph::create(cfg).value();
  const NodeId start = g.addStart(Vec3::Zero(), D).value().waypoint;
  RC_ASSERT(g.find(start)->descriptor == PackedDescriptor::pack(D));
}
