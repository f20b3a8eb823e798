#include "omnitopo/harness/cloud_decoding.h"

#include <array>
#include <cmath>
#include <cstring>
#include <optional>

namespace omnitopo::harness {

namespace {

bool hostIsBigEndian() {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

struct Axis {
  std::uint32_t offset = 0;
  bool is_double = false;
};

Result<Axis> axisOf(const CloudView& c, const char* name) {
  const CloudField* f = nullptr;
  for (const CloudField& field : c.fields)
    if (field.name == name) {
      f = &field;
      break;
    }
  const std::string where = std::string("fields.") + name;
  if (!f) return Error{"the cloud has no field '" + std::string(name) + "'", where};
  if (f->datatype != static_cast<std::uint8_t>(FieldType::Float32) &&
      f->datatype != static_cast<std::uint8_t>(FieldType::Float64))
    return Error{"datatype " + std::to_string(f->datatype) + " is not FLOAT32 (7) or FLOAT64 (8)", where};
  if (f->count < 1) return Error{"count is 0", where};
  const bool is_double = f->datatype == static_cast<std::uint8_t>(FieldType::Float64);
  const std::uint64_t end = std::uint64_t{f->offset} + (is_double ? 8u : 4u);
  if (end > c.point_step)
    return Error{
        "offset " + std::to_string(f->offset) + " + size does not fit in point_step " + std::to_string(c.point_step),
        where};
  return Axis{f->offset, is_double};
}

double readAxis(const std::uint8_t* p, const Axis& a, bool swap) {
  std::array<std::uint8_t, 8> b{};
  const std::size_t n = a.is_double ? 8 : 4;
  std::memcpy(b.data(), p + a.offset, n);
  if (swap)
    for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
  if (a.is_double) {
    double d = 0.0;
    std::memcpy(&d, b.data(), 8);
    return d;
  }
  float f = 0.0F;
  std::memcpy(&f, b.data(), 4);
  return f;
}

}  // namespace

Result<DecodedCloud> decodeCloud(const CloudView& c) {
  auto x = axisOf(c, "x");
  if (!x.ok()) return x.error();
  auto y = axisOf(c, "y");
  if (!y.ok()) return y.error();
  auto z = axisOf(c, "z");
  if (!z.ok()) return z.error();
  const std::uint64_t row_bytes = std::uint64_t{c.width} * c.point_step;
  if (c.row_step < row_bytes)
    return Error{"row_step " + std::to_string(c.row_step) + " < width x point_step = " + std::to_string(row_bytes),
                 "row_step"};
  const std::uint64_t need = std::uint64_t{c.height} * c.row_step;
  if ((need > 0 && c.data == nullptr) || c.size < need)
    return Error{"data holds " + std::to_string(c.size) + " bytes, height x row_step needs " + std::to_string(need),
                 "data"};
  const bool swap = c.is_bigendian != hostIsBigEndian();
  DecodedCloud out;
  out.points.reserve(static_cast<std::size_t>(std::uint64_t{c.height} * c.width));
  for (std::uint32_t r = 0; r < c.height; ++r) {
    const std::uint8_t* row = c.data + std::uint64_t{r} * c.row_step;
    for (std::uint32_t i = 0; i < c.width; ++i) {
      const std::uint8_t* p = row + std::uint64_t{i} * c.point_step;
      const double px = readAxis(p, x.value(), swap), py = readAxis(p, y.value(), swap),
                   pz = readAxis(p, z.value(), swap);
      const Point3f q(static_cast<float>(px), static_cast<float>(py), static_cast<float>(pz));
      if (!q.allFinite()) {
        ++out.non_finite;
        continue;
      }
      out.points.push_back(q);
    }
  }
  OMNITOPO_ENSURES("HARN-2", out.points.size() + out.non_finite == std::size_t{c.height} * c.width);
  return out;
}

}  // namespace omnitopo::harness
