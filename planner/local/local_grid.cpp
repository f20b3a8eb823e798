#include "planner/local/local_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnitopo::planner {

namespace {
constexpr double kInf = 1e12;  // squared cells: "no occupied cell on this line"; exact in double arithmetic

// Felzenszwalb-Huttenlocher lower envelope of parabolas: out[q] = min_p (q - p)² + f[p] over one line.
void transform1d(const double* f, int n, double* z, int* v, double* out) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  auto meet = [&](int q, int p) { return ((f[q] + q * q) - (f[p] + p * p)) / (2.0 * (q - p)); };
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double d = q - v[k];
    out[q] = d * d + f[v[k]];
  }
}
}  // namespace

Status LocalGridConfig::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(resolution)) return Error{"must be finite and positive", "local_grid.resolution"};
  if (!(positive(size_xy) && size_xy >= 4.0 * resolution))
    return Error{"must be finite and at least 4 cells", "local_grid.size_xy"};
  if (!(positive(size_z) && size_z >= 4.0 * resolution))
    return Error{"must be finite and at least 4 cells", "local_grid.size_z"};
  if (!(std::isfinite(vehicle_radius) && vehicle_radius >= 0.0))
    return Error{"must be finite and ≥ 0", "local_grid.vehicle_radius"};
  if (size_xy / resolution > 2000.0 || size_z / resolution > 2000.0)
    return Error{"more than 2000 cells on a side", "local_grid.resolution"};
  return Ok{};
}

LocalGrid::LocalGrid(const LocalGridConfig& cfg)
    : cfg_(cfg),
      cap_xy_(static_cast<int>(std::ceil(cfg.size_xy / cfg.resolution - 1e-9))),
      cap_z_(static_cast<int>(std::ceil(cfg.size_z / cfg.resolution - 1e-9))) {
  const std::size_t cells = static_cast<std::size_t>(cap_xy_) * cap_xy_ * cap_z_;
  occupied_.assign(cells, 0);
  dist2_.assign(cells, static_cast<float>(kInf));
  const std::size_t line = static_cast<std::size_t>(std::max(cap_xy_, cap_z_)) + 1;
  line_f_.assign(2 * line, 0.0);
  line_z_.assign(line + 1, 0.0);
  line_v_.assign(line, 0);
}

Result<LocalGrid> LocalGrid::create(const LocalGridConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  return LocalGrid(cfg);
}

std::size_t LocalGrid::bytes() const {
  return occupied_.capacity() + dist2_.capacity() * sizeof(float) +
         (line_f_.capacity() + line_z_.capacity()) * sizeof(double) + line_v_.capacity() * sizeof(int);
}

Vec3 LocalGrid::centre(int i, int j, int k) const {
  return origin_ + cfg_.resolution * Vec3(i + 0.5, j + 0.5, k + 0.5);
}

Status LocalGrid::build(const Frame& frame, const std::optional<Eigen::AlignedBox3d>& bounds_W) {
  if (!frame.T_W_B.matrix().allFinite()) return Error{"pose is not finite", "frame.T_W_B"};
  const Vec3 c = frame.T_W_B.translation();
  if (bounds_W && !bounds_W->contains(c)) return Error{"the vehicle is outside the flight bounds", "local_grid.bounds"};
  const double r = cfg_.resolution;
  const Vec3 half(0.5 * cap_xy_ * r, 0.5 * cap_xy_ * r, 0.5 * cap_z_ * r);
  // Aligned to the resolution so that the cells do not shift with sub-cell motion of the vehicle.
  Vec3 lo = ((c - half) / r).array().floor().matrix() * r;
  Vec3 hi = lo + 2.0 * half;
  if (bounds_W) {
    lo = lo.cwiseMax(bounds_W->min());
    hi = hi.cwiseMin(bounds_W->max());
  }
  origin_ = lo;
  nx_ = std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / r - 1e-9)), 1, cap_xy_);
  ny_ = std::clamp(static_cast<int>(std::ceil((hi.y() - lo.y()) / r - 1e-9)), 1, cap_xy_);
  nz_ = std::clamp(static_cast<int>(std::ceil((hi.z() - lo.z()) / r - 1e-9)), 1, cap_z_);
  // The usable window keeps one radius plus a cell from the grid's faces: an obstacle just outside the grid is
  // then never nearer than the certificate can see.
  const double margin = cfg_.vehicle_radius + r;
  window_ = Eigen::AlignedBox3d(lo + Vec3::Constant(margin), hi - Vec3::Constant(margin));
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::fill(occupied_.begin(), occupied_.begin() + cells, 0);
  stats_ = LocalGridStats{};
  const Eigen::Matrix3d R = frame.T_W_B.linear();
  for (const Point3f& p_B : frame.points_B) {
    if (!p_B.allFinite()) {
      ++stats_.points_non_finite;
      continue;
    }
    const Vec3 g = (R * p_B.cast<double>() + c - origin_) / r;
    const Eigen::Vector3d f = g.array().floor();
    if (f.x() < 0 || f.y() < 0 || f.z() < 0 || f.x() >= nx_ || f.y() >= ny_ || f.z() >= nz_) {
      ++stats_.points_outside;
      continue;
    }
    ++stats_.points_used;
    unsigned char& cell = occupied_[index(static_cast<int>(f.x()), static_cast<int>(f.y()), static_cast<int>(f.z()))];
    stats_.occupied_cells += cell == 0 ? 1 : 0;
    cell = 1;
  }
  computeDistanceField();
#ifdef OMNITOPO_CHECKED
  checkInvariants();
#endif
  return Ok{};
}

void LocalGrid::computeDistanceField() {
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  for (std::size_t n = 0; n < cells; ++n) dist2_[n] = occupied_[n] ? 0.0f : static_cast<float>(kInf);
  double* f = line_f_.data();
  double* out = f + line_f_.size() / 2;
  // One pass per axis; each reads the previous pass's squared distances along its lines.
  auto pass = [&](int n, int lines_a, int lines_b, auto at) {
    for (int b = 0; b < lines_b; ++b)
      for (int a = 0; a < lines_a; ++a) {
        for (int q = 0; q < n; ++q) f[q] = dist2_[at(q, a, b)];
        transform1d(f, n, line_z_.data(), line_v_.data(), out);
        for (int q = 0; q < n; ++q) dist2_[at(q, a, b)] = static_cast<float>(std::min(out[q], kInf));
      }
  };
  pass(nx_, ny_, nz_, [&](int q, int a, int b) { return index(q, a, b); });
  pass(ny_, nx_, nz_, [&](int q, int a, int b) { return index(a, q, b); });
  pass(nz_, nx_, ny_, [&](int q, int a, int b) { return index(a, b, q); });
}

double LocalGrid::dist2At(int i, int j, int k) const {
  return dist2_[index(std::clamp(i, 0, nx_ - 1), std::clamp(j, 0, ny_ - 1), std::clamp(k, 0, nz_ - 1))];
}

double LocalGrid::clearance(const Vec3& p_W, Vec3* grad_W) const {
  const double r = cfg_.resolution;
  const double big = (window_.max() - window_.min()).norm() + 1.0;
  const Eigen::AlignedBox3d grid(origin_, origin_ + r * Vec3(nx_, ny_, nz_));
  const Vec3 q = p_W.cwiseMax(grid.min()).cwiseMin(grid.max());
  const Vec3 g = (q - origin_) / r - Vec3::Constant(0.5);
  const Eigen::Vector3d g0 = g.array().floor();
  const Vec3 t = g - g0;
  const int i = static_cast<int>(g0.x()), j = static_cast<int>(g0.y()), k = static_cast<int>(g0.z());
  double v[2][2][2];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int e = 0; e < 2; ++e) {
        const double d2 = dist2At(i + a, j + b, k + e);
        v[a][b][e] = d2 >= 0.5 * kInf ? big : std::sqrt(d2) * r;
      }
  auto lerp = [](double x, double y, double w) { return x + w * (y - x); };
  const double x00 = lerp(v[0][0][0], v[1][0][0], t.x()), x10 = lerp(v[0][1][0], v[1][1][0], t.x());
  const double x01 = lerp(v[0][0][1], v[1][0][1], t.x()), x11 = lerp(v[0][1][1], v[1][1][1], t.x());
  const double y0 = lerp(x00, x10, t.y()), y1 = lerp(x01, x11, t.y());
  const double outside = (p_W - q).norm();
  const double value = lerp(y0, y1, t.z()) - 0.5 * std::sqrt(3.0) * r - outside;
  if (grad_W) {
    const double dx = lerp(lerp(v[1][0][0] - v[0][0][0], v[1][1][0] - v[0][1][0], t.y()),
                           lerp(v[1][0][1] - v[0][0][1], v[1][1][1] - v[0][1][1], t.y()), t.z());
    const double dy = lerp(x10 - x00, x11 - x01, t.z());
    const double dz = y1 - y0;
    *grad_W = Vec3(dx, dy, dz) / r;
    if (outside > 0.0) *grad_W -= (p_W - q) / outside;
  }
  return value;
}

double LocalGrid::clearanceBound(const Vec3& p_W) const {
  if (!inside(p_W)) return -window_.exteriorDistance(p_W) - 1e-9;
  const double r = cfg_.resolution;
  const double big = (window_.max() - window_.min()).norm() + 1.0;
  const Vec3 g = (p_W - origin_) / r - Vec3::Constant(0.5);
  const int i = static_cast<int>(std::floor(g.x())), j = static_cast<int>(std::floor(g.y())),
            k = static_cast<int>(std::floor(g.z()));
  double best = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int e = 0; e < 2; ++e) {
        const int ci = std::clamp(i + a, 0, nx_ - 1), cj = std::clamp(j + b, 0, ny_ - 1),
                  ck = std::clamp(k + e, 0, nz_ - 1);
        const double d2 = dist2_[index(ci, cj, ck)];
        const double d = d2 >= 0.5 * kInf ? big : std::sqrt(d2) * r;
        best = std::max(best, d - (p_W - centre(ci, cj, ck)).norm());
      }
  return best - 0.5 * std::sqrt(3.0) * r;
}

bool LocalGrid::free(const Vec3& p_W, double margin) const {
  return inside(p_W) && clearanceBound(p_W) >= cfg_.vehicle_radius + margin;
}

std::optional<Vec3> LocalGrid::nearestOccupiedBruteForce(const Vec3& p_W) const {
  std::optional<Vec3> best;
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        if (occupied_[index(i, j, k)] && (!best || (centre(i, j, k) - p_W).norm() < (*best - p_W).norm()))
          best = centre(i, j, k);
  return best;
}

void LocalGrid::checkInvariants() const {
  OMNITOPO_INVARIANT("LOCAL-1", nx_ >= 1 && ny_ >= 1 && nz_ >= 1 && nx_ <= cap_xy_ && ny_ <= cap_xy_ && nz_ <= cap_z_);
  OMNITOPO_INVARIANT("LOCAL-1", occupied_.size() == static_cast<std::size_t>(cap_xy_) * cap_xy_ * cap_z_);
  std::size_t occupied = 0;
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  for (std::size_t n = 0; n < cells; ++n) {
    occupied += occupied_[n];
    OMNITOPO_INVARIANT("LOCAL-2", (occupied_[n] != 0) == (dist2_[n] == 0.0f));
  }
  OMNITOPO_INVARIANT("LOCAL-1", occupied == stats_.occupied_cells);
}

}  // namespace omnitopo::planner
