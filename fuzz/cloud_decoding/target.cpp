// libFuzzer target: harness::decodeCloud (the PointCloud2 → points conversion) on arbitrary layouts and bytes:
// odd field lists, offsets, datatypes, point and row steps, byte orders, NaNs, empty and truncated clouds. Checks
// that it never reads outside the data, and that every point is accounted for (HARN-2) when it succeeds.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz/byte_reader.h"
#include "omnitopo/harness/cloud_decoding.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  omnitopo::fuzz::ByteReader in(data, size);
  omnitopo::harness::CloudView c;
  c.height = in.take<std::uint8_t>() % 8;
  c.width = in.take<std::uint8_t>() % 64;
  c.point_step = in.take<std::uint8_t>();
  c.row_step = in.take<std::uint16_t>();
  c.is_bigendian = (in.take<std::uint8_t>() & 1) != 0;
  const int nfields = in.take<std::uint8_t>() % 6;
  static const char* names[] = {"x", "y", "z", "intensity", "ring", ""};
  for (int i = 0; i < nfields; ++i) {
    omnitopo::harness::CloudField f;
    f.name = names[in.take<std::uint8_t>() % 6];
    f.offset = in.take<std::uint8_t>();
    f.datatype = in.take<std::uint8_t>() % 10;
    f.count = in.take<std::uint8_t>() % 3;
    c.fields.push_back(f);
  }
  // The rest in a buffer of its own size, so that ASan sees any read past it.
  std::vector<std::uint8_t> rest;
  while (!in.empty()) rest.push_back(in.take<std::uint8_t>());
  c.data = rest.data();
  c.size = rest.size();
  const auto d = omnitopo::harness::decodeCloud(c);
  if (d.ok() && d.value().points.size() + d.value().non_finite != std::size_t{c.height} * c.width) __builtin_trap();
  return 0;
}
