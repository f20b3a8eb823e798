// Fuzz target: bytes → descriptor config + attitude + points (any floats, NaN and Inf included).
// Checks: no crash, every point counted (DESC-5), entries in (0, d_max] (DESC-3), fast equals exact (checked
// build contracts, DESC-2).

#include <cstdint>
#include <vector>

#include "fuzz/byte_reader.h"
#include "omnitopo/core/descriptor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace omnitopo;
  fuzz::ByteReader in(data, size);
  DescriptorConfig cfg;
  cfg.sector_deg = in.take<double>();
  cfg.height = in.take<double>();
  cfg.d_max = in.take<double>();
  cfg.min_range = in.take<double>();
  if (in.take<std::uint8_t>() % 2 == 0) cfg = DescriptorConfig{};  // half the inputs reach the binning
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(in.take<float>(), Eigen::Vector3d(in.take<float>(), in.take<float>(), 1.0).normalized())
          .toRotationMatrix();
  std::vector<Point3f> pts;
  while (!in.empty()) pts.emplace_back(in.take<float>(), in.take<float>(), in.take<float>());
  const auto r = makeDescriptor(pts, R.allFinite() ? R : Eigen::Matrix3d::Identity(), cfg);
  if (!r.ok()) return 0;
  if (r.value().stats.total() != pts.size() || !r.value().descriptor.entriesInRange()) __builtin_trap();
  return 0;
}
