#include "omnitopo/planner/local/local_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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

Status LocalGridConfig::validate(double vehicle_radius) const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(resolution)) return Error{"must be finite and positive", "local_grid.resolution"};
  if (!(positive(size_xy) && size_xy >= 4.0 * resolution))
    return Error{"must be finite and at least 4 cells", "local_grid.size_xy"};
  if (!(positive(size_z) && size_z >= 4.0 * resolution))
    return Error{"must be finite and at least 4 cells", "local_grid.size_z"};
  if (!(std::isfinite(vehicle_radius) && vehicle_radius >= 0.0))
    return Error{"must be finite and ≥ 0", "vehicle.radius"};
  if (!(std::isfinite(bound_range_m) && bound_range_m >= vehicle_radius + resolution))
    return Error{"must be finite and ≥ vehicle_radius + resolution", "local_grid.bound_range_m"};
  if (min_support < 1) return Error{"must be at least 1", "local_grid.min_support"};
  if (!(std::isfinite(near_support_m2) && near_support_m2 >= 0.0))
    return Error{"must be finite and ≥ 0", "local_grid.near_support_m2"};
  if (size_xy / resolution > 2000.0 || size_z / resolution > 2000.0)
    return Error{"more than 2000 cells on a side", "local_grid.resolution"};
  return Ok{};
}

LocalGrid::LocalGrid(const LocalGridConfig& cfg, double vehicle_radius)
    : cfg_(cfg),
      vehicle_radius_(vehicle_radius),
      cap_xy_(static_cast<int>(std::ceil(cfg.size_xy / cfg.resolution - 1e-9))),
      cap_z_(static_cast<int>(std::ceil(cfg.size_z / cfg.resolution - 1e-9))) {
  const std::size_t cells = static_cast<std::size_t>(cap_xy_) * cap_xy_ * cap_z_;
  cells_.assign(cells, kNone);
  blocks_.assign(static_cast<std::size_t>(blocksXY()) * blocksXY() * ((cap_z_ + kBlock - 1) / kBlock), 0);
  const std::size_t line = static_cast<std::size_t>(std::max(cap_xy_, cap_z_)) + 1;
  line_f_.assign(2 * line, 0.0);
  line_z_.assign(line + 1, 0.0);
  line_v_.assign(line, 0);
}

Result<LocalGrid> LocalGrid::create(const LocalGridConfig& cfg, double vehicle_radius) {
  if (Status s = cfg.validate(vehicle_radius); !s) return s.error();
  return LocalGrid(cfg, vehicle_radius);
}

std::size_t LocalGrid::bytes() const {
  return cells_.capacity() * sizeof(std::uint16_t) + blocks_.capacity() +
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
  // Beyond a face of the bounds the grid reaches faceMargin(), so that what lies just outside the bounds is seen
  // and the usable window can come within boundsMargin() of the face.
  const double margin = faceMargin();
  if (bounds_W) {
    lo = lo.cwiseMax(bounds_W->min() - Vec3::Constant(margin));
    hi = hi.cwiseMin(bounds_W->max() + Vec3::Constant(margin));
  }
  origin_ = lo;
  nx_ = std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / r - 1e-9)), 1, cap_xy_);
  ny_ = std::clamp(static_cast<int>(std::ceil((hi.y() - lo.y()) / r - 1e-9)), 1, cap_xy_);
  nz_ = std::clamp(static_cast<int>(std::ceil((hi.z() - lo.z()) / r - 1e-9)), 1, cap_z_);
  // The usable window keeps one radius plus a cell from the grid's faces: an obstacle just outside the grid is
  // then never nearer than the certificate can see.
  window_ = Eigen::AlignedBox3d(lo + Vec3::Constant(margin), hi - Vec3::Constant(margin));
  if (bounds_W)
    window_ = window_.intersection(Eigen::AlignedBox3d(bounds_W->min() + Vec3::Constant(cfg_.boundsMargin()),
                                                       bounds_W->max() - Vec3::Constant(cfg_.boundsMargin())));
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::fill(cells_.begin(), cells_.begin() + cells, 0);
  std::fill(blocks_.begin(), blocks_.end(), 0);
  stats_ = LocalGridStats{};
  // Straight to cell coordinates: g = (R p_B + c - origin) / r.
  const Eigen::Matrix3d R = frame.T_W_B.linear() / r;
  const Vec3 offset = (c - origin_) / r;
  for (const Point3f& p_B : frame.points_B) {
    if (!p_B.allFinite()) {
      ++stats_.points_non_finite;
      continue;
    }
    const Vec3 g = R * p_B.cast<double>() + offset;
    if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.z() >= 0.0 && g.x() < nx_ && g.y() < ny_ && g.z() < nz_)) {
      ++stats_.points_outside;
      continue;
    }
    ++stats_.points_used;
    // Truncation is the floor here: every coordinate is ≥ 0.
    std::uint16_t& n = cells_[index(static_cast<int>(g.x()), static_cast<int>(g.y()), static_cast<int>(g.z()))];
    n = n == kCountMax ? n : static_cast<std::uint16_t>(n + 1);
  }
  // A cell is an obstacle when its 3 x 3 x 3 neighbourhood holds min_support points: a lone outlier is not.
  // Near the body a surface gives many points per cell but the outliers crowd too (their density grows as 1/r²):
  // the support needed grows the same way, max(min_support, ⌈near_support_m2 / r²⌉); for an integer support,
  // support ≥ ⌈x⌉ exactly when support ≥ x. The cell's own count often suffices: then no neighbour is read.
  // In cells: the body at b (cell i's centre is at i + 0.5), range² r2 cells², the support needed n ≥ min_support
  // and n·r2 ≥ near_support_m2 / resolution² (no division per cell).
  const Vec3 b = (c - origin_) / r - Vec3::Constant(0.5);
  const double near_cells = cfg_.near_support_m2 / (r * r), r2_min = 1e-6 / (r * r);
  auto enough = [&](int n, double r2) { return n >= cfg_.min_support && n * r2 >= near_cells; };
  auto supported = [&](int i, int j, int k, std::size_t at) {
    const double r2 = std::max(Vec3(i - b.x(), j - b.y(), k - b.z()).squaredNorm(), r2_min);
    if (enough(cells_[at], r2)) return true;  // not marked yet: the word is the count
    int support = 0;
    for (int dk = std::max(0, k - 1); dk <= std::min(nz_ - 1, k + 1); ++dk)
      for (int dj = std::max(0, j - 1); dj <= std::min(ny_ - 1, j + 1); ++dj) {
        const std::uint16_t* near = &cells_[index(0, dj, dk)];
        for (int di = std::max(0, i - 1); di <= std::min(nx_ - 1, i + 1); ++di) support += near[di] & ~kMarked;
      }
    return enough(support, r2);
  };
  auto markIfSupported = [&](int i, int j, int k, std::size_t at) {
    if (!supported(i, j, k, at)) {
      ++stats_.cells_unsupported;
      return;
    }
    cells_[at] |= kMarked;
    blocks_[blockIndex(i / kBlock, j / kBlock, k / kBlock)] = 1;
    ++stats_.occupied_cells;
  };
  // Most cells hold no point: rows are scanned four cells (one 64-bit word) at a time.
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j) {
      const std::size_t row = index(0, j, k);
      const std::uint16_t* line = &cells_[row];
      for (int i0 = 0; i0 < nx_; i0 += 4) {
        const int i1 = std::min(nx_, i0 + 4);
        if (i1 - i0 == 4) {
          std::uint64_t word = 0;
          std::memcpy(&word, line + i0, sizeof word);
          if (word == 0) continue;
        }
        for (int i = i0; i < i1; ++i)
          if (line[i] != 0) markIfSupported(i, j, k, row + static_cast<std::size_t>(i));
      }
    }
  // Counts are not needed any more: marked cells become 0 (occupied), all others kNone (free, no distance yet).
  // kMarked is the top bit and kNone all ones: the arithmetic shift of the word as signed spreads the mark
  // over all 16 bits, and its complement is the answer (a branch-free loop the compiler vectorises).
  static_assert(kMarked == 0x8000 && kNone == 0xFFFF);
  std::uint16_t* word = cells_.data();
  for (std::size_t n = 0; n < cells; ++n)
    word[n] = static_cast<std::uint16_t>(~(static_cast<std::int16_t>(word[n]) >> 15));
  field_ready_ = false;
#ifdef OMNITOPO_CHECKED
  checkInvariants();
#endif
  OMNITOPO_ENSURES("LOCAL-1", !bounds_W || window_.isEmpty() ||
                                  Eigen::AlignedBox3d(bounds_W->min() + Vec3::Constant(cfg_.boundsMargin() - 1e-9),
                                                      bounds_W->max() - Vec3::Constant(cfg_.boundsMargin() - 1e-9))
                                      .contains(window_));
  return Ok{};
}

void LocalGrid::computeDistanceField() {
  computeDistanceField(Eigen::AlignedBox3d(origin_, origin_ + cfg_.resolution * Vec3(nx_, ny_, nz_)));
}

void LocalGrid::computeDistanceField(const Eigen::AlignedBox3d& region_W) {
  OMNITOPO_EXPECTS("LOCAL-2", !region_W.isEmpty() && region_W.min().allFinite() && region_W.max().allFinite());
  const int n[3] = {nx_, ny_, nz_};
  for (int d = 0; d < 3; ++d) {
    lo_[d] = std::clamp(static_cast<int>(std::floor((region_W.min()[d] - origin_[d]) / cfg_.resolution)), 0, n[d] - 1);
    hi_[d] = std::clamp(static_cast<int>(std::ceil((region_W.max()[d] - origin_[d]) / cfg_.resolution)) - 1, lo_[d],
                        n[d] - 1);
  }
  field_ready_ = true;
  double* f = line_f_.data();
  double* out = f + line_f_.size() / 2;
  auto store = [](double d2) {
    return d2 >= 0.5 * kInf ? kNone : static_cast<std::uint16_t>(std::min<double>(d2, kFar));
  };
  // x: along each line the distance to the nearest occupied cell of that line, in two sweeps (the forward one
  // into scratch: the line's words still say which cells are occupied).
  for (int k = lo_[2]; k <= hi_[2]; ++k)
    for (int j = lo_[1]; j <= hi_[1]; ++j) {
      std::uint16_t* line = &cells_[index(0, j, k)];
      double d = kInf;
      for (int i = lo_[0]; i <= hi_[0]; ++i) {
        d = line[i] == 0 ? 0.0 : d + 1.0;
        f[i - lo_[0]] = d;
      }
      d = kInf;
      for (int i = hi_[0]; i >= lo_[0]; --i) {
        d = f[i - lo_[0]] == 0.0 ? 0.0 : d + 1.0;
        const double best = std::min(f[i - lo_[0]], d);
        line[i] = store(best * best);
      }
    }
  // y, then z: the lower envelope over the previous pass's squared distances; lines with nothing stay empty.
  auto pass = [&](int axis, int axis_a, int axis_b, auto at) {
    const int len = hi_[axis] - lo_[axis] + 1;
    for (int b = lo_[axis_b]; b <= hi_[axis_b]; ++b)
      for (int a = lo_[axis_a]; a <= hi_[axis_a]; ++a) {
        bool any = false;
        for (int q = 0; q < len; ++q) {
          const std::uint16_t v = cells_[at(lo_[axis] + q, a, b)];
          f[q] = v == kNone ? kInf : v;
          any |= v != kNone;
        }
        if (!any) continue;
        transform1d(f, len, line_z_.data(), line_v_.data(), out);
        for (int q = 0; q < len; ++q) cells_[at(lo_[axis] + q, a, b)] = store(out[q]);
      }
  };
  pass(1, 0, 2, [&](int q, int a, int b) { return index(a, q, b); });
  pass(2, 0, 1, [&](int q, int a, int b) { return index(a, b, q); });
#ifdef OMNITOPO_CHECKED
  checkInvariants();
#endif
}

double LocalGrid::dist2At(int i, int j, int k) const {
  const std::uint16_t v =
      cells_[index(std::clamp(i, lo_[0], hi_[0]), std::clamp(j, lo_[1], hi_[1]), std::clamp(k, lo_[2], hi_[2]))];
  return v == kNone ? kInf : v;
}

double LocalGrid::clearance(const Vec3& p_W, Vec3* grad_W) const {
  OMNITOPO_EXPECTS("LOCAL-2", field_ready_);
  const double r = cfg_.resolution;
  const double big = (window_.max() - window_.min()).norm() + 1.0;
  const Eigen::AlignedBox3d field(origin_ + r * Vec3(lo_[0], lo_[1], lo_[2]),
                                  origin_ + r * Vec3(hi_[0] + 1, hi_[1] + 1, hi_[2] + 1));
  const Vec3 q = p_W.cwiseMax(field.min()).cwiseMin(field.max());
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
  const double r = cfg_.resolution, range = cfg_.bound_range_m;
  // Occupied centres within `range`, found through the 4x4x4 blocks that hold any.
  const Vec3 g = (p_W - origin_) / r - Vec3::Constant(0.5);
  const int n[3] = {nx_, ny_, nz_};
  int lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::max(0, static_cast<int>(std::ceil(g[d] - range / r)));
    hi[d] = std::min(n[d] - 1, static_cast<int>(std::floor(g[d] + range / r)));
  }
  double best2 = range * range;
  for (int kb = lo[2] / kBlock; kb <= hi[2] / kBlock; ++kb)
    for (int jb = lo[1] / kBlock; jb <= hi[1] / kBlock; ++jb)
      for (int ib = lo[0] / kBlock; ib <= hi[0] / kBlock; ++ib) {
        if (!blocks_[blockIndex(ib, jb, kb)]) continue;
        for (int k = std::max(lo[2], kb * kBlock); k <= std::min(hi[2], kb * kBlock + kBlock - 1); ++k)
          for (int j = std::max(lo[1], jb * kBlock); j <= std::min(hi[1], jb * kBlock + kBlock - 1); ++j)
            for (int i = std::max(lo[0], ib * kBlock); i <= std::min(hi[0], ib * kBlock + kBlock - 1); ++i)
              if (occupied(index(i, j, k))) best2 = std::min(best2, (centre(i, j, k) - p_W).squaredNorm());
      }
  return std::sqrt(best2) - 0.5 * std::sqrt(3.0) * r;
}

bool LocalGrid::free(const Vec3& p_W, double margin) const {
  return inside(p_W) && clearanceBound(p_W) >= vehicle_radius_ + margin;
}

std::optional<Vec3> LocalGrid::nearestOccupiedBruteForce(const Vec3& p_W) const {
  std::optional<Vec3> best;
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        if (occupied(index(i, j, k)) && (!best || (centre(i, j, k) - p_W).norm() < (*best - p_W).norm()))
          best = centre(i, j, k);
  return best;
}

void LocalGrid::checkInvariants() const {
  OMNITOPO_INVARIANT("LOCAL-1", nx_ >= 1 && ny_ >= 1 && nz_ >= 1 && nx_ <= cap_xy_ && ny_ <= cap_xy_ && nz_ <= cap_z_);
  OMNITOPO_INVARIANT("LOCAL-1", cells_.size() == static_cast<std::size_t>(cap_xy_) * cap_xy_ * cap_z_);
  const Vec3 in(Vec3::Constant(faceMargin() - 1e-9));
  OMNITOPO_INVARIANT(
      "LOCAL-1",
      window_.isEmpty() ||
          Eigen::AlignedBox3d(origin_ + in, origin_ + cfg_.resolution * Vec3(nx_, ny_, nz_) - in).contains(window_));
  std::size_t occupied_cells = 0;
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const std::size_t n = index(i, j, k);
        occupied_cells += occupied(n) ? 1 : 0;
        const bool in_field = i >= lo_[0] && i <= hi_[0] && j >= lo_[1] && j <= hi_[1] && k >= lo_[2] && k <= hi_[2];
        if (!field_ready_ || !in_field || occupied(n)) continue;
        // In the field a free cell with an occupied face neighbour is one cell from it.
        bool touches = false;
        const int c[3] = {i, j, k};
        for (int d = 0; d < 3 && !touches; ++d)
          for (int s : {-1, 1}) {
            int q[3] = {c[0], c[1], c[2]};
            q[d] += s;
            if (q[d] >= lo_[d] && q[d] <= hi_[d] && occupied(index(q[0], q[1], q[2]))) touches = true;
          }
        OMNITOPO_INVARIANT("LOCAL-2", !touches || cells_[n] == 1);
      }
  OMNITOPO_INVARIANT("LOCAL-1", occupied_cells == stats_.occupied_cells);
}

}  // namespace omnitopo::planner
