#include "omnitopo/sim/ground_truth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace omnitopo::sim {

namespace {

constexpr std::uint8_t kOccupied = 0;
constexpr std::uint8_t kFree = 255;

/// Cells [lo, hi] (inclusive, clamped to the grid) whose extent overlaps the open interval (a, b) on axis k.
struct Range {
  Cell lo;
  Cell hi;
  bool empty() const { return (lo.array() > hi.array()).any(); }
};

Range overlapRange(const Vec3& a, const Vec3& b, const Vec3& origin, double res, const Cell& dims) {
  Range r;
  for (int k = 0; k < 3; ++k) {
    // The 1e-9 keeps a face that lies on a cell boundary from claiming the neighbouring cell through rounding.
    const double lo = std::floor((a[k] - origin[k]) / res + 1e-9);
    const double hi = std::ceil((b[k] - origin[k]) / res - 1e-9) - 1.0;
    r.lo[k] = static_cast<int>(std::clamp(lo, 0.0, static_cast<double>(dims[k])));
    r.hi[k] = static_cast<int>(std::clamp(hi, -1.0, static_cast<double>(dims[k] - 1)));
  }
  return r;
}

/// Separating-axis test of a triangle against an axis-aligned cube (centre c, half edge h): Akenine-Moeller.
bool triangleOverlapsCube(const std::array<Vec3, 3>& tri, const Vec3& c, double h) {
  const std::array<Vec3, 3> v = {tri[0] - c, tri[1] - c, tri[2] - c};
  const std::array<Vec3, 3> e = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  auto separated = [&](const Vec3& axis) {
    if (axis.squaredNorm() < 1e-24) return false;
    const double p0 = v[0].dot(axis), p1 = v[1].dot(axis), p2 = v[2].dot(axis);
    const double rad = h * axis.cwiseAbs().sum();
    return std::min({p0, p1, p2}) > rad || std::max({p0, p1, p2}) < -rad;
  };
  for (int k = 0; k < 3; ++k)
    for (const Vec3& edge : e)
      if (separated(Vec3::Unit(k).cross(edge))) return false;
  for (int k = 0; k < 3; ++k)
    if (separated(Vec3::Unit(k))) return false;
  return !separated(e[0].cross(e[1]));
}

/// Felzenszwalb-Huttenlocher 1D squared distance transform of f (length n) into out, capped at 255.
/// Capping the inputs and the output at C gives exactly min(true transform, C).
void distanceTransform1d(const std::uint8_t* f_in, std::size_t n, std::ptrdiff_t stride, std::vector<double>& f,
                         std::vector<int>& v, std::vector<double>& z, std::uint8_t* out) {
  for (std::size_t q = 0; q < n; ++q) f[q] = f_in[static_cast<std::ptrdiff_t>(q) * stride];
  auto at = [](auto& vec, int i) -> auto& { return vec[static_cast<std::size_t>(i)]; };
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < static_cast<int>(n); ++q) {
    auto intersect = [&](int p) { return ((at(f, q) + q * q) - (at(f, p) + p * p)) / (2.0 * (q - p)); };
    double s = intersect(at(v, k));
    while (s <= at(z, k)) {  // terminates: z[0] is -inf
      --k;
      s = intersect(at(v, k));
    }
    ++k;
    at(v, k) = q;
    at(z, k) = s;
    at(z, k + 1) = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < static_cast<int>(n); ++q) {
    while (z[static_cast<std::size_t>(k) + 1] < q) ++k;
    const int p = v[static_cast<std::size_t>(k)];
    const double d = (q - p) * (q - p) + f[static_cast<std::size_t>(p)];
    out[static_cast<std::ptrdiff_t>(q) * stride] = static_cast<std::uint8_t>(std::min(d, 255.0));
  }
}

}  // namespace

Status GroundTruthConfig::validate() const {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    return Error{"must be a positive number of metres", "resolution"};
  if (!(margin >= 0.0) || !std::isfinite(margin)) return Error{"must be a finite number of metres >= 0", "margin"};
  if (max_cells == 0) return Error{"must be positive", "max_cells"};
  if (!(point_radius >= 0.0 && point_radius <= 1.0)) return Error{"must be in [0, 1] metres", "point_radius"};
  return Ok{};
}

Result<GroundTruth> GroundTruth::build(const World& world, const GroundTruthConfig& cfg) {
  OMNITOPO_EXPECTS("SIM-1", world.validate().ok());
  if (Status s = cfg.validate(); !s) return s.error();
  GroundTruth gt;
  gt.res_ = cfg.resolution;
  gt.bounds_ = world.bounds;
  gt.origin_ = world.bounds.min - Vec3::Constant(cfg.margin);
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double n = std::ceil((world.bounds.max[k] - world.bounds.min[k] + 2.0 * cfg.margin) / cfg.resolution);
    cells *= n;
    if (!(n >= 1.0) || n > 1.0e9 || cells > static_cast<double>(cfg.max_cells))
      return Error{"the grid would have more than max_cells = " + std::to_string(cfg.max_cells) +
                       " cells; use a coarser resolution or smaller bounds",
                   "resolution"};
    gt.dims_[k] = static_cast<int>(n);
  }
  const double res = gt.res_;
  const Vec3& o = gt.origin_;
  const Cell& dims = gt.dims_;
  gt.dist_.assign(static_cast<std::size_t>(cells), world.solid ? kOccupied : kFree);

  auto forCells = [&](const Range& r, auto&& f) {
    if (r.empty()) return;
    for (int z = r.lo.z(); z <= r.hi.z(); ++z)
      for (int y = r.lo.y(); y <= r.hi.y(); ++y)
        for (int x = r.lo.x(); x <= r.hi.x(); ++x) f(Cell(x, y, z));
  };
  if (world.solid) {
    for (const Passage& p : world.passages) {
      const Vec3 lo(std::min(p.a.x(), p.b.x()) - p.half_width, std::min(p.a.y(), p.b.y()) - p.half_width, p.z_min);
      const Vec3 hi(std::max(p.a.x(), p.b.x()) + p.half_width, std::max(p.a.y(), p.b.y()) + p.half_width, p.z_max);
      forCells(overlapRange(lo, hi, o, res, dims), [&](const Cell& c) {
        if (clearanceInPassage(gt.cellCenter(c), p) >= 0.0) gt.dist_[gt.index(c)] = kFree;
      });
    }
    for (const Box& b : world.free_boxes)
      forCells(overlapRange(b.min, b.max, o, res, dims), [&](const Cell& c) {
        const Vec3 m = gt.cellCenter(c);
        if ((m.array() >= b.min.array()).all() && (m.array() <= b.max.array()).all()) gt.dist_[gt.index(c)] = kFree;
      });
  }
  for (const Box& b : world.boxes)
    forCells(overlapRange(b.min, b.max, o, res, dims), [&](const Cell& c) { gt.dist_[gt.index(c)] = kOccupied; });
  for (const Cylinder& cyl : world.cylinders) {
    const Vec3 lo(cyl.center.x() - cyl.radius, cyl.center.y() - cyl.radius, cyl.z_min);
    const Vec3 hi(cyl.center.x() + cyl.radius, cyl.center.y() + cyl.radius, cyl.z_max);
    forCells(overlapRange(lo, hi, o, res, dims), [&](const Cell& c) {
      // The disc overlaps the cell's x-y square when the square's nearest point is inside the disc.
      const Eigen::Vector2d cmin = (o.head<2>().array() + c.head<2>().cast<double>().array() * res).matrix();
      const Eigen::Vector2d nearest = cyl.center.cwiseMax(cmin).cwiseMin(cmin + Eigen::Vector2d::Constant(res));
      if ((nearest - cyl.center).norm() < cyl.radius) gt.dist_[gt.index(c)] = kOccupied;
    });
  }
  std::vector<Cell> point_stencil{Cell::Zero()};
  if (cfg.point_radius > 0.0) {
    point_stencil.clear();
    const int m = static_cast<int>(std::ceil(cfg.point_radius / res));
    for (int dz = -m; dz <= m; ++dz)
      for (int dy = -m; dy <= m; ++dy)
        for (int dx = -m; dx <= m; ++dx)
          if (std::sqrt(dx * dx + dy * dy + dz * dz) * res <= cfg.point_radius + 1e-9)
            point_stencil.emplace_back(dx, dy, dz);
  }
  for (const Point3f& p : world.points_W) {
    if (!p.allFinite()) continue;
    const Cell c = gt.cellOf(p.cast<double>());
    for (const Cell& d : point_stencil)
      if (gt.inGrid(c + d)) gt.dist_[gt.index(c + d)] = kOccupied;
  }
  for (const Triangle& t : world.triangles_W) {
    const std::array<Vec3, 3> v = {t.v[0].cast<double>(), t.v[1].cast<double>(), t.v[2].cast<double>()};
    if (!v[0].allFinite() || !v[1].allFinite() || !v[2].allFinite()) continue;
    const Vec3 lo = v[0].cwiseMin(v[1]).cwiseMin(v[2]) - Vec3::Constant(1e-9);
    const Vec3 hi = v[0].cwiseMax(v[1]).cwiseMax(v[2]) + Vec3::Constant(1e-9);
    forCells(overlapRange(lo, hi, o, res, dims), [&](const Cell& c) {
      if (triangleOverlapsCube(v, gt.cellCenter(c), 0.5 * res)) gt.dist_[gt.index(c)] = kOccupied;
    });
  }
  gt.computeDistances();
  return gt;
}

Result<GroundTruth> GroundTruth::fromOccupancy(const Vec3& origin, double resolution, const Cell& dims,
                                               const std::vector<bool>& occupied, const Box& bounds) {
  if (!(resolution > 0.0)) return Error{"must be positive", "resolution"};
  if ((dims.array() <= 0).any()) return Error{"every dimension must be positive", "dims"};
  const std::size_t n =
      static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) * static_cast<std::size_t>(dims.z());
  if (occupied.size() != n)
    return Error{"has " + std::to_string(occupied.size()) + " cells, dims need " + std::to_string(n), "occupied"};
  GroundTruth gt;
  gt.res_ = resolution;
  gt.origin_ = origin;
  gt.dims_ = dims;
  gt.bounds_ = bounds;
  gt.dist_.resize(n);
  for (std::size_t i = 0; i < n; ++i) gt.dist_[i] = occupied[i] ? kOccupied : kFree;
  gt.computeDistances();
  return gt;
}

void GroundTruth::computeDistances() {
  const auto nx = static_cast<std::size_t>(dims_.x());
  const auto ny = static_cast<std::size_t>(dims_.y());
  const auto nz = static_cast<std::size_t>(dims_.z());
  const std::size_t n_max = std::max({nx, ny, nz});
  const auto occupied_before = static_cast<std::size_t>(std::count(dist_.begin(), dist_.end(), kOccupied));
  std::vector<double> f(n_max), z(n_max + 1);
  std::vector<int> v(n_max);
  // x: 1D distance to the nearest occupied cell by two sweeps, squared and capped.
  for (std::size_t line = 0; line < ny * nz; ++line) {
    std::uint8_t* row = dist_.data() + line * nx;
    int d = 256;
    for (std::size_t x = 0; x < nx; ++x) {
      d = row[x] == kOccupied ? 0 : std::min(d + 1, 256);
      f[x] = d;
    }
    d = 256;
    for (std::size_t x = nx; x-- > 0;) {
      d = row[x] == kOccupied ? 0 : std::min(d + 1, 256);
      const double dd = std::min(f[x], static_cast<double>(d));
      row[x] = static_cast<std::uint8_t>(std::min(dd * dd, 255.0));
    }
  }
  // y and z: lower envelope of parabolas on each line.
  for (std::size_t zz = 0; zz < nz; ++zz)
    for (std::size_t x = 0; x < nx; ++x) {
      std::uint8_t* base = dist_.data() + x + zz * nx * ny;
      distanceTransform1d(base, ny, static_cast<std::ptrdiff_t>(nx), f, v, z, base);
    }
  for (std::size_t y = 0; y < ny; ++y)
    for (std::size_t x = 0; x < nx; ++x) {
      std::uint8_t* base = dist_.data() + x + y * nx;
      distanceTransform1d(base, nz, static_cast<std::ptrdiff_t>(nx * ny), f, v, z, base);
    }
  // A value is 0 exactly at the occupied cells: the transform moves no obstacle.
  OMNITOPO_ENSURES("SIM-8",
                   static_cast<std::size_t>(std::count(dist_.begin(), dist_.end(), kOccupied)) == occupied_before);
}

double GroundTruth::distance(const Vec3& p) const noexcept {
  const Cell c = cellOf(p);
  if (!inGrid(c)) return maxDistance();
  return std::sqrt(static_cast<double>(dist_[index(c)])) * res_;
}

bool GroundTruth::isSphereFree(const Vec3& p, double r) const {
  OMNITOPO_EXPECTS("SIM-4", p.allFinite() && r >= 0.0);
  const Cell c = cellOf(p);
  if (inGrid(c)) {
    const std::uint8_t sq = dist_[index(c)];
    if (sq == kOccupied) return false;
    // Nearest occupied cube is at least (centre distance - sqrt(3) cells) away from any point of this cell.
    if ((std::sqrt(static_cast<double>(sq)) - std::sqrt(3.0)) * res_ >= r) return true;
  }
  const Range range = overlapRange(p - Vec3::Constant(r), p + Vec3::Constant(r), origin_, res_, dims_);
  if (range.empty()) return true;
  const double r2 = r * r;
  for (int z = range.lo.z(); z <= range.hi.z(); ++z)
    for (int y = range.lo.y(); y <= range.hi.y(); ++y)
      for (int x = range.lo.x(); x <= range.hi.x(); ++x) {
        const Cell q(x, y, z);
        if (dist_[index(q)] != kOccupied) continue;
        const Vec3 lo = origin_ + q.cast<double>() * res_;
        const Vec3 nearest = p.cwiseMax(lo).cwiseMin(lo + Vec3::Constant(res_));
        if ((nearest - p).squaredNorm() < r2) return false;
      }
  return true;
}

bool GroundTruth::isSphereFreeAtCell(const Cell& c, double r) const {
  if (inGrid(c)) {
    const double d = std::sqrt(static_cast<double>(dist_[index(c)]));
    const double rc = r / res_;
    if (dist_[index(c)] == kOccupied) return false;
    if (d - 0.5 * std::sqrt(3.0) >= rc) return true;          // every occupied cube is farther than r
    if (dist_[index(c)] < 255 && d - 0.5 < rc) return false;  // the nearest occupied cube is closer than r
  }
  return isSphereFree(cellCenter(c), r);
}

}  // namespace omnitopo::sim
