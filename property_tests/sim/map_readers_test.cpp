// Tests of sim/pcd.h and stl.h: round trips, the data folder's clouds, and hostile bytes.

#include <cstring>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/sim/pcd.h"
#include "omnitopo/sim/stl.h"
#include "property_tests/sim/test_util.h"

namespace omnitopo::sim {
namespace {

std::string header(const std::string& data, std::size_t n, const std::string& fields = "x y z",
                   const std::string& size = "4 4 4", const std::string& type = "F F F") {
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type + "\nCOUNT " +
         std::string(fields == "x y z" ? "1 1 1" : "1 1 1 1") + "\nWIDTH " + std::to_string(n) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA " + data + "\n";
}

std::string binaryBody(const std::vector<Point3f>& pts) {
  std::string out(pts.size() * 12, '\0');
  for (std::size_t i = 0; i < pts.size(); ++i) std::memcpy(out.data() + 12 * i, pts[i].data(), 12);
  return out;
}

/// LZF "compression" with literal runs only (a valid LZF stream), plus one back reference when possible.
std::string lzfLiterals(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
    out.push_back(static_cast<char>(n - 1));
    out.append(raw, i, n);
  }
  return out;
}

std::string binaryStl(const std::vector<Triangle>& tris) {
  std::string out(80, 'h');
  const auto n = static_cast<std::uint32_t>(tris.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const Triangle& t : tris) {
    out.append(12, '\0');
    for (const Point3f& v : t.v) out.append(reinterpret_cast<const char*>(v.data()), 12);
    out.append(2, '\0');
  }
  return out;
}

// spec: SIM-2
TEST(SimPcd, asciiWithExtraFieldsAndNanPoints) {
  const std::string pcd =
      header("ascii", 3, "x y z rgb", "4 4 4 4", "F F F U") + "1 2 3 7\nnan nan nan 0\n-1.5 0 2e-1 9\n";
  const Result<PointCloud> c = parsePcd(pcd, "t.pcd");
  ASSERT_TRUE(c.ok()) << c.error().describe();
  ASSERT_EQ(c.value().points.size(), 2u);
  EXPECT_EQ(c.value().non_finite_skipped, 1u);
  EXPECT_EQ(c.value().points[1], Point3f(-1.5f, 0.0f, 0.2f));
}

// spec: SIM-2
TEST(SimPcd, dataCloudsParse) {
  for (const char* f : {"darpa_tunnel.pcd", "pillar.pcd"}) {
    const Result<PointCloud> c = readPcdFile(test::dataWorld(f));
    ASSERT_TRUE(c.ok()) << c.error().describe();
    EXPECT_GT(c.value().points.size(), 100000u);
    EXPECT_EQ(c.value().non_finite_skipped, 0u);
  }
}

// spec: SIM-2
RC_GTEST_PROP(SimPcd, binaryAndCompressedRoundTrip, (const std::vector<std::tuple<float, float, float>>& raw)) {
  std::vector<Point3f> pts;
  for (const auto& [x, y, z] : raw)
    if (std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) pts.emplace_back(x, y, z);
  const Result<PointCloud> bin = parsePcd(header("binary", pts.size()) + binaryBody(pts), "b.pcd");
  RC_ASSERT(bin.ok());
  RC_ASSERT(bin.value().points == pts);
  // binary_compressed stores fields one after the other (x..., y..., z...).
  std::string soa;
  for (int a = 0; a < 3; ++a)
    for (const Point3f& p : pts) soa.append(reinterpret_cast<const char*>(&p[a]), 4);
  const std::string lzf = lzfLiterals(soa);
  const auto csize = static_cast<std::uint32_t>(lzf.size());
  const auto usize = static_cast<std::uint32_t>(soa.size());
  std::string body(reinterpret_cast<const char*>(&csize), 4);
  body.append(reinterpret_cast<const char*>(&usize), 4);
  body += lzf;
  const Result<PointCloud> comp = parsePcd(header("binary_compressed", pts.size()) + body, "c.pcd");
  RC_ASSERT(comp.ok());
  RC_ASSERT(comp.value().points == pts);
}

// spec: SIM-2
TEST(SimPcd, compressedBackReference) {
  // 12 zero bytes: a literal of one zero, then a back reference copying 11 more; one point at the origin.
  const std::string lzf = std::string("\x00\x00", 2) + std::string("\x00", 1) + "";
  std::string stream;
  stream.push_back('\x00');                           // literal run of 1
  stream.push_back('\x00');                           // the byte 0
  stream.push_back(static_cast<char>((7 << 5) | 0));  // back reference, long length
  stream.push_back(static_cast<char>(11 - 2 - 7));    // extra length: total 11
  stream.push_back('\x00');                           // offset 0: copy the previous byte
  (void)lzf;
  const std::uint32_t csize = static_cast<std::uint32_t>(stream.size()), usize = 12;
  std::string body(reinterpret_cast<const char*>(&csize), 4);
  body.append(reinterpret_cast<const char*>(&usize), 4);
  const Result<PointCloud> c = parsePcd(header("binary_compressed", 1) + body + stream, "c.pcd");
  ASSERT_TRUE(c.ok()) << c.error().describe();
  EXPECT_EQ(c.value().points.at(0), Point3f::Zero());
}

// spec: SIM-2
TEST(SimPcd, corruptOrLyingFilesAreErrors) {
  const struct {
    std::string bytes;
    const char* expect;
  } cases[] = {
      {header("ascii", 3) + "1 2 3\n4 5 6\n", "truncated"},
      {header("ascii", 1) + "1 2 3\n4 5 6\n", "more data"},
      {header("ascii", 1) + "1 2\n", "expected 3 values"},
      {header("ascii", 1) + "1 2 zz\n", "not a number"},
      {header("binary", 1000000000) + binaryBody({Point3f(1, 2, 3)}), "truncated"},
      {header("binary", 2) + binaryBody({Point3f(1, 2, 3)}), "truncated"},
      {header("binary_compressed", 1000) + std::string("\x10\0\0\0\xe0\x2e\0\0", 8) + std::string(16, '\0'),
       "impossible"},
      {header("binary_compressed", 1) + std::string("\x04\0\0\0\x0c\0\0\0", 8) + std::string("\x1f\0\0\0", 4),
       "corrupt LZF"},
      {header("binary_compressed", 1) + std::string("\xff\0\0\0\x0c\0\0\0", 8), "truncated"},
      {header("ascii", 1, "x y z", "4 4 4", "F F I"), "TYPE F"},
      {"FIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n", "x, y and z"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\n", "no DATA"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n", "differs"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 99999999999999999999\nDATA ascii\n", "WIDTH"},
      {"HELLO 1\n", "unknown header"},
      {"", "no DATA"},
  };
  for (const auto& c : cases) {
    const Result<PointCloud> r = parsePcd(c.bytes, "bad.pcd");
    ASSERT_FALSE(r.ok()) << c.bytes.substr(0, 200);
    EXPECT_NE(r.error().describe().find(c.expect), std::string::npos) << r.error().describe();
    EXPECT_EQ(r.error().describe().rfind("bad.pcd", 0), 0u) << r.error().describe();
  }
}

// spec: SIM-2
RC_GTEST_PROP(SimPcd, hostileBytesNeverCrash, (const std::string& tail, std::size_t n, int kind)) {
  const char* modes[] = {"ascii", "binary", "binary_compressed"};
  const std::string bytes = header(modes[static_cast<unsigned>(kind) % 3], n % 100000) + tail;
  const Result<PointCloud> r = parsePcd(bytes, "fuzz.pcd");
  if (r.ok()) RC_ASSERT(r.value().points.size() <= n % 100000);
}

// spec: SIM-2
TEST(SimStl, asciiAndBinaryRoundTrip) {
  const std::string ascii =
      "solid cube part\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
      "  endloop\n endfacet\n facet normal 0 0 1\n outer loop\n vertex 1 1 1 vertex 2 1 1 vertex 1 2 1.5e0\n"
      " endloop\n endfacet\nendsolid cube\n";
  const Result<std::vector<Triangle>> a = parseStl(ascii, "a.stl");
  ASSERT_TRUE(a.ok()) << a.error().describe();
  ASSERT_EQ(a.value().size(), 2u);
  EXPECT_EQ(a.value()[1].v[2], Point3f(1, 2, 1.5f));
  const Result<std::vector<Triangle>> b = parseStl(binaryStl(a.value()), "b.stl");
  ASSERT_TRUE(b.ok()) << b.error().describe();
  ASSERT_EQ(b.value().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(b.value()[i].v[k], a.value()[i].v[k]);
  // A binary file whose header starts with "solid" is still binary when its length matches.
  std::string tricky = binaryStl(a.value());
  tricky.replace(0, 5, "solid");
  EXPECT_TRUE(parseStl(tricky, "t.stl").ok());
}

// spec: SIM-2
TEST(SimStl, corruptFilesAreErrors) {
  const Triangle t{{Point3f(0, 0, 0), Point3f(1, 0, 0), Point3f(0, 1, 0)}};
  std::string truncated = binaryStl({t, t, t});
  truncated.resize(truncated.size() - 7);
  std::string lying = binaryStl({t});
  lying[80] = '\xff';
  lying[83] = '\x7f';
  std::string nan = binaryStl({t});
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 84 + 12 + 4, &q, 4);
  const struct {
    std::string bytes;
    const char* expect;
  } cases[] = {
      {truncated, "declares 3 triangles"},
      {lying, "bytes"},
      {nan, "non-finite"},
      {"solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n endloop\n", "bad.stl:6"},
      {"solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n vertex 1 1 0\n endloop\n endfacet\n",
       "endsolid"},
      {"solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 nan\n", "finite"},
      {"hello", "solid"},
      {"", "solid"},
  };
  for (const auto& c : cases) {
    const Result<std::vector<Triangle>> r = parseStl(c.bytes, "bad.stl");
    ASSERT_FALSE(r.ok()) << c.bytes.substr(0, 100);
    EXPECT_NE(r.error().describe().find(c.expect), std::string::npos) << r.error().describe();
  }
}

// spec: SIM-2
RC_GTEST_PROP(SimStl, hostileBytesNeverCrash, (const std::string& bytes, std::uint32_t declared)) {
  std::string b = bytes;
  if (b.size() >= 84) std::memcpy(b.data() + 80, &declared, 4);
  const Result<std::vector<Triangle>> r = parseStl(b, "fuzz.stl");
  if (r.ok()) RC_ASSERT(r.value().size() * 50 <= b.size());
}

}  // namespace
}  // namespace omnitopo::sim
