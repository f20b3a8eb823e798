#pragma once
// rapidcheck generators for the core: configs, point clouds with the nasty cases, rotations, descriptors.

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include <rapidcheck.h>

#include "omnitopo/core/descriptor.h"

namespace omnitopo::testing {

/// Sector widths that divide 360, small and large n.
inline rc::Gen<double> genSectorDeg() {
  return rc::gen::element(1.0, 2.0, 3.0, 4.0, 5.0, 7.5, 10.0, 12.0, 15.0, 22.5, 45.0, 90.0, 120.0, 180.0);
}

inline rc::Gen<DescriptorConfig> genDescriptorConfig() {
  return rc::gen::apply(
      [](double deg, double h, double dmax, double minr, int support, std::pair<double, double> band) {
        DescriptorConfig c;
        c.min_support = support;
        c.support_abs = band.first;
        c.support_rel = band.second;
        c.sector_deg = deg;
        c.height = h;
        c.d_max = dmax;
        c.min_range = minr;
        return c;
      },
      genSectorDeg(), rc::gen::element(0.3, 0.6, 1.0, 2.0), rc::gen::element(1.0, 3.0, 4.9, 5.0, 7.5),
      rc::gen::element(0.0, 0.01, 0.2), rc::gen::element(1, 2, 3, 8),
      rc::gen::element(std::pair{0.1, 0.1}, std::pair{0.0, 0.0}, std::pair{0.5, 0.0}, std::pair{0.02, 0.3}));
}

/// A point: uniform in a box, on a sector border, on the height or range limit, non-finite, or at the origin.
inline rc::Gen<Point3f> genPoint(const DescriptorConfig& cfg) {
  const int n = cfg.sectorCount();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  auto milli = [](int v) { return static_cast<float>(v) / 1000.0f; };
  const int span = static_cast<int>(cfg.d_max * 1500);
  return rc::gen::weightedOneOf<Point3f>({
      {6, rc::gen::apply([=](int x, int y, int z) { return Point3f(milli(x), milli(y), milli(z)); },
                         rc::gen::inRange(-span, span), rc::gen::inRange(-span, span), rc::gen::inRange(-2000, 2000))},
      {3, rc::gen::apply(
              [=](int k, int r) {
                const double a = k * 2 * std::numbers::pi / n;
                return Point3f(static_cast<float>(r / 1000.0 * std::cos(a)),
                               static_cast<float>(r / 1000.0 * std::sin(a)), 0.0f);
              },
              rc::gen::inRange(0, n), rc::gen::inRange(1, span))},
      {1,
       rc::gen::apply(
           [=](int x, bool up) { return Point3f(milli(x), 0.5f, static_cast<float>((up ? 0.5 : -0.5) * cfg.height)); },
           rc::gen::inRange(-span, span), rc::gen::arbitrary<bool>())},
      {1, rc::gen::apply(
              [=](int k) {
                const double a = k * 0.01;
                return Point3f(static_cast<float>(cfg.d_max * std::cos(a)), static_cast<float>(cfg.d_max * std::sin(a)),
                               0.0f);
              },
              rc::gen::inRange(0, 629))},
      {1, rc::gen::element(Point3f(nan, 0, 0), Point3f(0, inf, 0), Point3f(0, 0, -inf), Point3f(nan, nan, nan),
                           Point3f(0, 0, 0), Point3f(0, 0, 0.1f), Point3f(-0.0f, 0.0f, 0.0f), Point3f(1e-30f, 0, 0))},
  });
}

/// A cloud of up to max_size points, with duplicates.
inline rc::Gen<std::vector<Point3f>> genCloud(const DescriptorConfig& cfg, int max_size = 300) {
  return rc::gen::withSize([=](int size) {
    const int k = std::min(max_size, size * 3);
    return rc::gen::mapcat(rc::gen::container<std::vector<Point3f>>(static_cast<std::size_t>(k / 2 + 1), genPoint(cfg)),
                           [](std::vector<Point3f> pts) {
                             return rc::gen::map(rc::gen::inRange<std::size_t>(0, pts.size()), [pts](std::size_t dup) {
                               auto out = pts;
                               out.push_back(out[dup]);
                               return out;
                             });
                           });
  });
}

/// A rotation: identity, quarter turns (exact border cases), or arbitrary yaw/pitch/roll.
inline rc::Gen<Eigen::Matrix3d> genRotation() {
  auto ypr = [](int y, int p, int r) {
    const double k = std::numbers::pi / 180.0;
    return Eigen::Matrix3d(
        (Eigen::AngleAxisd(y * k, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p * k, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(r * k, Eigen::Vector3d::UnitX()))
            .toRotationMatrix());
  };
  return rc::gen::oneOf(
      rc::gen::just(Eigen::Matrix3d(Eigen::Matrix3d::Identity())),
      rc::gen::apply([=](int q) { return ypr(90 * q, 0, 0); }, rc::gen::inRange(0, 4)),
      rc::gen::apply(ypr, rc::gen::inRange(-180, 180), rc::gen::inRange(-20, 20), rc::gen::inRange(-20, 20)));
}

/// A valid descriptor of n sectors with d_max: empty sectors, runs, near and far values.
inline rc::Gen<Descriptor> genDescriptor(int n, float d_max) {
  auto entry = rc::gen::weightedOneOf<float>({
      {3, rc::gen::just(d_max)},
      {5, rc::gen::map(rc::gen::inRange(1, 1001), [=](int v) { return d_max * static_cast<float>(v) / 1000.0f; })},
  });
  return rc::gen::map(rc::gen::container<std::vector<float>>(static_cast<std::size_t>(n), entry),
                      [=](std::vector<float> r) { return Descriptor::fromRanges(std::move(r), d_max).value(); });
}

}  // namespace omnitopo::testing
