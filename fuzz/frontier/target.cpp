// Fuzz target: bytes → frontier config + descriptor entries (any floats) + node position + heading.
// Descriptors that fromRanges rejects are the "wrong data" path; valid ones go through candidate generation
// with every FRONT-* post-condition checked by the contracts of the checked build.

#include <cstdint>
#include <vector>

#include "fuzz/byte_reader.h"
#include "omnitopo/core/frontier.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnitopo;
  fuzz::ByteReader in(data, size);
  FrontierConfig cfg = in.take<std::uint8_t>() % 2 ? FrontierConfig{} : FrontierConfig::paperLiteral();
  cfg.phi_d_deg = in.take<std::uint8_t>() * 1.5;
  cfg.tau_d = 0.05 + in.take<std::uint8_t>() / 32.0;
  cfg.max_interval_deg = 1.0 + in.take<std::uint8_t>() * 1.4;
  cfg.merge_distance = in.take<std::uint8_t>() / 64.0;
  VisibilityConfig vis;
  vis.corridor_half_width = in.take<std::uint8_t>() / 200.0;
  static constexpr int kSectors[] = {1, 2, 3, 4, 8, 36, 90, 180, 360};
  const int n = kSectors[in.below(9)];
  const float d_max = 5.0f;
  std::vector<float> ranges;
  for (int j = 0; j < n; ++j) {
    const std::uint8_t mode = in.take<std::uint8_t>();
    ranges.push_back(mode < 200   ? d_max * static_cast<float>(mode + 1) / 200.0f
                     : mode < 250 ? d_max
                                  : in.take<float>());
  }
  auto D = Descriptor::fromRanges(ranges, d_max);
  if (!D.ok() || !cfg.validate().ok()) return 0;
  const Vec3 node(in.take<std::int16_t>() / 100.0, in.take<std::int16_t>() / 100.0, 1.0);
  const double heading = in.take<std::int16_t>() / 1000.0;
  const auto out = frontierCandidates(D.value(), SectorGeometry(n), node, heading, 0.6, cfg, vis);
  if (out.candidates.size() + out.dropped_heading + out.dropped_placement + out.merged != out.intervals.size())
    __builtin_trap();
  return 0;
}
