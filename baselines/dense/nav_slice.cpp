#include "omnitopo/baselines/dense/nav_slice.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace omnitopo::dense {

NavSlice::NavSlice(const OccupancyGrid& grid, double z, double clearance)
    : z_(z), res_(grid.resolution()), origin_(grid.origin()) {
  nx_ = grid.dims().x();
  ny_ = grid.dims().y();
  nz_ = grid.dims().z();
  iz_ = grid.cellOf(Vec3(origin_.x(), origin_.y(), z)).z();
  reach_ = static_cast<int>(std::ceil(clearance / res_));
  for (int dz = -reach_; dz <= reach_; ++dz)
    for (int dy = -reach_; dy <= reach_; ++dy)
      for (int dx = -reach_; dx <= reach_; ++dx)
        if (Vec3(dx, dy, dz).norm() * res_ <= clearance + 1e-9) (dz == 0 ? disc_ : ball_).push_back(Cell(dx, dy, dz));
  const auto n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  free_.assign(n, 0);
  dist_.assign(n, std::numeric_limits<float>::infinity());
  parent_.assign(n, -1);
}

Column NavSlice::columnOf(const Vec3& p) const noexcept {
  return Column(static_cast<int>(std::floor((p.x() - origin_.x()) / res_)),
                static_cast<int>(std::floor((p.y() - origin_.y()) / res_)));
}

Vec3 NavSlice::centre(const Column& c) const noexcept {
  return Vec3(origin_.x() + (c.x() + 0.5) * res_, origin_.y() + (c.y() + 0.5) * res_, z_);
}

bool NavSlice::evaluate(const OccupancyGrid& grid, const Column& c) const {
  const Cell centre_cell(c.x(), c.y(), iz_);
  if (!grid.inGrid(centre_cell)) return false;
  for (const Cell& d : disc_) {
    const Cell n = centre_cell + d;
    if (!grid.inGrid(n) || grid.state(grid.index(n)) != CellState::Free) return false;
  }
  for (const Cell& d : ball_) {
    const Cell n = centre_cell + d;
    if (!grid.inGrid(n)) {
      if (n.z() < 0 || n.z() >= nz_) continue;  // above or below the box: the box's faces are not obstacles
      return false;
    }
    if (grid.mayBeOccupied(grid.index(n))) return false;
  }
  return true;
}

void NavSlice::update(const OccupancyGrid& grid, const CellBox& box) {
  if (box.empty() || box.max.z() < iz_ - reach_ || box.min.z() > iz_ + reach_) return;
  const int x0 = std::max(0, box.min.x() - reach_), x1 = std::min(nx_ - 1, box.max.x() + reach_);
  const int y0 = std::max(0, box.min.y() - reach_), y1 = std::min(ny_ - 1, box.max.y() + reach_);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) free_[flat(Column(x, y))] = evaluate(grid, Column(x, y)) ? 1 : 0;
}

std::optional<Column> NavSlice::nearestTraversable(const Vec3& p, double radius,
                                                   const std::function<bool(const Column&)>& accept) const {
  const Column c = columnOf(p);
  const int r = static_cast<int>(std::ceil(radius / res_));
  std::optional<Column> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const Column n = c + Column(dx, dy);
      if (!traversable(n)) continue;
      const double d = (centre(n) - Vec3(p.x(), p.y(), z_)).norm();
      if (d <= radius && d < best_d && (!accept || accept(n))) {
        best_d = d;
        best = n;
      }
    }
  return best;
}

bool NavSlice::lineOpen(const OccupancyGrid& grid, const Vec3& a, const Vec3& b) const {
  const Vec3 a0(a.x(), a.y(), z_), b0(b.x(), b.y(), z_);
  const int steps = std::max(1, static_cast<int>(std::ceil((b0 - a0).norm() / (0.25 * res_))));
  for (int k = 0; k <= steps; ++k) {
    const Cell cell = grid.cellOf(a0 + (b0 - a0) * (static_cast<double>(k) / steps));
    if (!grid.inGrid(cell) || grid.mayBeOccupied(grid.index(cell))) return false;
  }
  return true;
}

bool NavSlice::lineClear(const Vec3& a, const Vec3& b) const {
  const Vec3 a0(a.x(), a.y(), 0.0), b0(b.x(), b.y(), 0.0);
  const double L = (b0 - a0).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(L / (0.25 * res_))));
  for (int k = 0; k <= steps; ++k)
    if (!traversable(columnOf(a0 + (b0 - a0) * (static_cast<double>(k) / steps)))) return false;
  return true;
}

PathCosts NavSlice::search(const Column& source, const std::vector<Column>& targets) {
  for (const std::uint32_t i : touched_) {
    dist_[i] = std::numeric_limits<float>::infinity();
    parent_[i] = -1;
  }
  touched_.clear();
  PathCosts out;
  out.metres.assign(targets.size(), std::numeric_limits<double>::infinity());
  if (!traversable(source)) return out;
  std::size_t left = 0;
  std::vector<std::pair<std::uint32_t, std::size_t>> wanted;  // (column, target slot), sorted by column
  for (std::size_t t = 0; t < targets.size(); ++t)
    if (traversable(targets[t])) {
      wanted.push_back({static_cast<std::uint32_t>(flat(targets[t])), t});
      ++left;
    }
  std::sort(wanted.begin(), wanted.end());
  using Item = std::pair<float, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto s = static_cast<std::uint32_t>(flat(source));
  dist_[s] = 0.0f;
  touched_.push_back(s);
  open.push({0.0f, s});
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const float step[2] = {static_cast<float>(res_), static_cast<float>(res_ * std::sqrt(2.0))};
  while (!open.empty() && left > 0) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist_[i]) continue;
    for (auto it = std::lower_bound(wanted.begin(), wanted.end(), std::make_pair(i, std::size_t{0}));
         it != wanted.end() && it->first == i; ++it) {
      out.metres[it->second] = d;
      --left;
    }
    const Column c(static_cast<int>(i % static_cast<std::uint32_t>(nx_)),
                   static_cast<int>(i / static_cast<std::uint32_t>(nx_)));
    for (int k = 0; k < 8; ++k) {
      const Column n = c + Column(kDx[k], kDy[k]);
      if (!traversable(n)) continue;
      // No corner cutting: a diagonal step needs both side columns.
      if (k >= 4 && (!traversable(c + Column(kDx[k], 0)) || !traversable(c + Column(0, kDy[k])))) continue;
      const auto j = static_cast<std::uint32_t>(flat(n));
      const float nd = d + step[k >= 4 ? 1 : 0];
      if (nd < dist_[j]) {
        if (std::isinf(dist_[j])) touched_.push_back(j);
        dist_[j] = nd;
        parent_[j] = static_cast<std::int32_t>(i);
        open.push({nd, j});
      }
    }
  }
  return out;
}

std::vector<Column> NavSlice::pathTo(const Column& target) const {
  std::vector<Column> path;
  if (!inSlice(target) || std::isinf(dist_[flat(target)])) return path;
  for (std::int32_t i = static_cast<std::int32_t>(flat(target)); i >= 0; i = parent_[static_cast<std::size_t>(i)])
    path.push_back(Column(i % nx_, i / nx_));
  std::reverse(path.begin(), path.end());
  return path;
}

std::size_t NavSlice::bytes() const noexcept {
  return free_.capacity() + dist_.capacity() * sizeof(float) + parent_.capacity() * sizeof(std::int32_t) +
         touched_.capacity() * sizeof(std::uint32_t) + (disc_.capacity() + ball_.capacity()) * sizeof(Cell);
}

}  // namespace omnitopo::dense
