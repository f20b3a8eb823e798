#pragma once
// Synthetic frames for the local planner tests: sampled surfaces of spheres, vertical walls with a gap, and
// floors, seen from a body pose; and rapidcheck generators for them.

#include <cmath>
#include <vector>

#include <rapidcheck.h>

#include "omnitopo/core/frame.h"

namespace omnitopo::scene {

/// A sphere of radius r around c, sampled every `step` metres (world frame), appended to points_W.
inline void addSphere(std::vector<Vec3>& points_W, const Vec3& c, double r, double step = 0.05) {
  const int rings = std::max(2, static_cast<int>(M_PI * r / step));
  for (int i = 0; i <= rings; ++i) {
    const double th = M_PI * i / rings;
    const int around = std::max(1, static_cast<int>(2 * M_PI * r * std::sin(th) / step));
    for (int j = 0; j < around; ++j) {
      const double ph = 2 * M_PI * j / around;
      points_W.push_back(c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
}

/// A wall in the plane x = x0 from y0 to y1 and z0 to z1, sampled every `step` metres.
inline void addWallX(std::vector<Vec3>& points_W, double x0, double y0, double y1, double z0, double z1,
                     double step = 0.05) {
  for (double y = y0; y <= y1 + 1e-9; y += step)
    for (double z = z0; z <= z1 + 1e-9; z += step) points_W.push_back(Vec3(x0, y, z));
}

/// Five points within 1 cm of c: an obstacle the grid keeps (a lone point is taken for an outlier).
inline void addCluster(std::vector<Vec3>& points_W, const Vec3& c) {
  for (int k = 0; k < 5; ++k) points_W.push_back(c + 0.002 * Vec3(k, -k, k % 2));
}

/// A dense 0.3 x 0.3 m patch of surface in the plane x = c.x (1 cm spacing): depth right at the vehicle.
inline void addPatch(std::vector<Vec3>& points_W, const Vec3& c) {
  for (int j = -15; j <= 15; ++j)
    for (int k = -15; k <= 15; ++k) points_W.push_back(c + Vec3(0.0, 0.01 * j, 0.01 * k));
}

/// The frame seen from position p (identity attitude unless yaw given) with the given world points.
inline Frame frameAt(const Vec3& p, const std::vector<Vec3>& points_W, double yaw = 0.0, double stamp = 0.0) {
  Frame f;
  f.stamp_s = stamp;
  f.T_W_B = Eigen::Translation3d(p) * Eigen::AngleAxisd(yaw, Vec3::UnitZ());
  for (const Vec3& q : points_W) f.points_B.push_back((f.T_W_B.inverse() * q).cast<float>());
  return f;
}

/// A scene around the origin: a few spheres (radius 0.2-0.6 m) within 3 m, none closer than 0.8 m to the origin.
inline rc::Gen<std::vector<Vec3>> genSpheres() {
  return rc::gen::exec([] {
    std::vector<Vec3> pts;
    const int n = *rc::gen::inRange(0, 5);
    for (int i = 0; i < n; ++i) {
      const double r = *rc::gen::inRange(20, 60) / 100.0;
      Vec3 c(*rc::gen::inRange(-300, 300) / 100.0, *rc::gen::inRange(-300, 300) / 100.0,
             *rc::gen::inRange(-80, 80) / 100.0);
      if (c.norm() < r + 0.8) c = (r + 0.8) * (c.norm() > 1e-6 ? Vec3(c.normalized()) : Vec3::UnitX());
      addSphere(pts, c, r);
    }
    return pts;
  });
}

}  // namespace omnitopo::scene
