#include "bench/perception/plane_fit.h"

#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "omnitopo/sim/random.h"

namespace omnitopo::bench_perception {

namespace {
bool allowed(const Vec3& n, const NormalRule& rule) {
  const double c = std::abs(n.dot(rule.axis.normalized()));
  const double tilt = std::cos((90.0 - rule.max_tilt_deg) * std::numbers::pi / 180.0);
  return rule.across ? c <= tilt : c >= std::cos(rule.max_tilt_deg * std::numbers::pi / 180.0);
}
}  // namespace

Plane fitPlane(const std::vector<Vec3>& pts) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Plane out;
  out.n = es.eigenvectors().col(0).normalized();
  out.d = out.n.dot(mean);
  return out;
}

double rmsResidual(const std::vector<Vec3>& pts, const Plane& plane) {
  double s = 0.0;
  for (const Vec3& p : pts) s += plane.distance(p) * plane.distance(p);
  return pts.empty() ? 0.0 : std::sqrt(s / static_cast<double>(pts.size()));
}

std::optional<Plane> ransacPlane(const std::vector<Vec3>& pts, const NormalRule& rule, double threshold,
                                 std::size_t min_inliers, int iterations, std::uint64_t seed) {
  if (pts.size() < 3 || pts.size() < min_inliers) return std::nullopt;
  std::mt19937_64 rng = sim::seededRng(seed, 0x91a2eULL);
  auto pick = [&] { return pts[static_cast<std::size_t>(sim::uniform01(rng) * static_cast<double>(pts.size()))]; };
  // Inliers are counted on a subsample: the choice of plane needs no more.
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 20000);
  std::optional<Plane> best;
  std::size_t best_count = 0;
  for (int it = 0; it < iterations; ++it) {
    const Vec3 a = pick(), b = pick(), c = pick();
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    if (!allowed(n, rule)) continue;
    const Plane pl{n, n.dot(a)};
    std::size_t count = 0;
    for (std::size_t i = 0; i < pts.size(); i += stride) count += std::abs(pl.distance(pts[i])) < threshold;
    if (count > best_count) {
      best_count = count;
      best = pl;
    }
  }
  if (!best) return std::nullopt;
  std::vector<Vec3> in;
  for (const Vec3& p : pts)
    if (std::abs(best->distance(p)) < threshold) in.push_back(p);
  if (in.size() < min_inliers) return std::nullopt;
  Plane refit = fitPlane(in);
  if (!allowed(refit.n, rule)) return best;
  return refit;
}

}  // namespace omnitopo::bench_perception
