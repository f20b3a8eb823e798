// Decoding sensor_msgs/PointCloud2 layouts (spec/harness.md HARN-2), checked against the points encoded.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstring>

#include "omnitopo/harness/cloud_decoding.h"

using namespace omnitopo;
using namespace omnitopo::harness;

namespace {
template <class T>
void putValue(std::vector<std::uint8_t>& data, std::size_t at, T v, bool big) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  std::memcpy(data.data() + at, b, sizeof(T));
}
}  // namespace

// spec: HARN-2
RC_GTEST_PROP(CloudDecoding, readsAnyLayoutAndCountsEveryPoint, ()) {
  const bool dbl = *rc::gen::arbitrary<bool>();
  const bool big = *rc::gen::arbitrary<bool>();
  const std::uint32_t size = dbl ? 8 : 4;
  // x, y, z at shuffled offsets with padding and an intensity field between them.
  const std::uint32_t pad = *rc::gen::inRange<std::uint32_t>(0, 9);
  const std::uint32_t order = *rc::gen::inRange<std::uint32_t>(0, 6);
  const std::uint32_t perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  CloudView c;
  c.is_bigendian = big;
  c.point_step = 4 * size + pad;
  c.height = *rc::gen::inRange<std::uint32_t>(0, 4);
  c.width = *rc::gen::inRange<std::uint32_t>(0, 30);
  c.row_step = c.width * c.point_step + *rc::gen::inRange<std::uint32_t>(0, 5);
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    c.fields.push_back({names[a], perm[order][a] * size, static_cast<std::uint8_t>(dbl ? 8 : 7), 1});
  c.fields.push_back({"intensity", 3 * size, 7, 1});
  std::vector<std::uint8_t> data(static_cast<std::size_t>(c.height) * c.row_step, 0xAB);
  std::vector<Point3f> expected;
  std::size_t nan = 0;
  for (std::uint32_t r = 0; r < c.height; ++r)
    for (std::uint32_t i = 0; i < c.width; ++i) {
      const bool hole = *rc::gen::inRange(0, 10) == 0;
      Point3f p(static_cast<float>(*rc::gen::inRange(-500, 500)) * 0.01F,
                static_cast<float>(*rc::gen::inRange(-500, 500)) * 0.01F,
                static_cast<float>(*rc::gen::inRange(-500, 500)) * 0.01F);
      if (hole) p.y() = NAN;
      const std::size_t base = static_cast<std::size_t>(r) * c.row_step + static_cast<std::size_t>(i) * c.point_step;
      for (int a = 0; a < 3; ++a) {
        const std::size_t at = base + perm[order][a] * size;
        if (dbl)
          putValue<double>(data, at, p[a], big);
        else
          putValue<float>(data, at, p[a], big);
      }
      if (hole)
        ++nan;
      else
        expected.push_back(p);
    }
  c.data = data.data();
  c.size = data.size();
  const auto d = decodeCloud(c);
  RC_ASSERT(d.ok());
  RC_ASSERT(d.value().non_finite == nan);
  RC_ASSERT(d.value().points.size() == expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) RC_ASSERT(d.value().points[k] == expected[k]);
}

// spec: HARN-2
TEST(CloudDecoding, badLayoutsAreErrorsNamingTheField) {
  std::vector<std::uint8_t> data(24, 0);
  CloudView c;
  c.height = 1;
  c.width = 2;
  c.point_step = 12;
  c.row_step = 24;
  c.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  c.data = data.data();
  c.size = data.size();
  ASSERT_TRUE(decodeCloud(c).ok());
  auto with = [&](auto change) {
    CloudView d = c;
    change(d);
    return decodeCloud(d);
  };
  EXPECT_EQ(with([](CloudView& d) { d.fields.pop_back(); }).error().where, "fields.z");
  EXPECT_EQ(with([](CloudView& d) { d.fields[1].datatype = 2; }).error().where, "fields.y");
  EXPECT_EQ(with([](CloudView& d) { d.fields[2].offset = 10; }).error().where, "fields.z");
  EXPECT_EQ(with([](CloudView& d) { d.row_step = 20; }).error().where, "row_step");
  EXPECT_EQ(with([](CloudView& d) { d.size = 23; }).error().where, "data");
  EXPECT_EQ(with([](CloudView& d) { d.height = 0; }).value().points.size(), 0U);
}
