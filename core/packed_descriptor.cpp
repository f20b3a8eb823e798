#include "core/packed_descriptor.h"

#include <cmath>
#include <limits>

#include "core/contract.h"

namespace omnitopo {

float PackedDescriptor::decode(std::uint8_t q) const {
  if (q == kLevels) return d_max_;
  // Code 0 covers (0, step): its value must stay inside (0, d_max] (DESC-3) and below every range it stands for.
  if (q == 0) return std::numeric_limits<float>::min();
  return static_cast<float>(static_cast<double>(q) * static_cast<double>(d_max_) / kLevels);
}

PackedDescriptor PackedDescriptor::pack(const Descriptor& D) {
  OMNITOPO_EXPECTS("GRAPH-13", D.entriesInRange());
  PackedDescriptor out;
  out.d_max_ = D.dMax();
  out.codes_.resize(static_cast<std::size_t>(D.size()));
  const double per_metre = kLevels / static_cast<double>(D.dMax());
  for (int j = 0; j < D.size(); ++j) {
    const float r = D[j];
    auto q = static_cast<std::uint8_t>(r >= D.dMax() ? kLevels
                                                     : std::min<int>(kLevels - 1, static_cast<int>(r * per_metre)));
    // The product's rounding may land one code off either way: q is the largest code whose value is ≤ r.
    if (q > 0 && out.decode(q) > r)
      --q;
    else if (q + 1 < kLevels && out.decode(static_cast<std::uint8_t>(q + 1)) <= r)
      ++q;
    out.codes_[static_cast<std::size_t>(j)] = q;
    OMNITOPO_ENSURES("GRAPH-13", out.range(j) <= r && r - out.range(j) < out.step() * (1.0f + 1e-5f) &&
                                     (r >= D.dMax()) == (out.range(j) >= D.dMax()));
  }
  return out;
}

float PackedDescriptor::range(int j) const {
  OMNITOPO_EXPECTS("DESC-1", j >= 0 && j < size());
  return decode(codes_[static_cast<std::size_t>(j)]);
}

Descriptor PackedDescriptor::unpack() const {
  std::vector<float> ranges(codes_.size());
  for (std::size_t j = 0; j < codes_.size(); ++j) ranges[j] = decode(codes_[j]);
  return Descriptor::fromRanges(std::move(ranges), d_max_).value();
}

}  // namespace omnitopo
