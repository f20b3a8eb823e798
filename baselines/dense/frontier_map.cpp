#include "omnitopo/baselines/dense/frontier_map.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace omnitopo::dense {

Status ClusterConfig::validate() const {
  if (min_cells < 1) return Error{"must be at least 1", "dense.cluster.min_cells"};
  if (!(std::isfinite(max_radius_xy) && max_radius_xy > 0.0))
    return Error{"must be positive", "dense.cluster.max_radius_xy"};
  return Ok{};
}

FrontierMap::FrontierMap(const OccupancyGrid& grid)
    : frontier_(grid.cellCount()), dormant_(grid.cellCount()), visited_(grid.cellCount()) {}

bool FrontierMap::evaluate(const OccupancyGrid& grid, const Cell& c) const {
  const std::size_t i = grid.index(c);
  if (grid.state(i) != CellState::Free) return false;
  static const Cell kNeighbours[6] = {Cell(1, 0, 0),  Cell(-1, 0, 0), Cell(0, 1, 0),
                                      Cell(0, -1, 0), Cell(0, 0, 1),  Cell(0, 0, -1)};
  for (const Cell& d : kNeighbours) {
    const Cell n = c + d;
    if (grid.inGrid(n) && !grid.observed(grid.index(n))) return true;
  }
  return false;
}

void FrontierMap::update(const OccupancyGrid& grid, const CellBox& box) {
  if (box.empty()) return;
  const Cell lo = (box.min - Cell::Ones()).cwiseMax(Cell::Zero());
  const Cell hi = (box.max + Cell::Ones()).cwiseMin(grid.dims() - Cell::Ones());
  Cell c;
  for (c.z() = lo.z(); c.z() <= hi.z(); ++c.z())
    for (c.y() = lo.y(); c.y() <= hi.y(); ++c.y())
      for (c.x() = lo.x(); c.x() <= hi.x(); ++c.x()) {
        const std::size_t i = grid.index(c);
        const bool now = evaluate(grid, c);
        if (now == frontier_.test(i)) continue;
        if (now) {
          frontier_.set(i);
          ++count_;
        } else {
          frontier_.reset(i);
          dormant_.reset(i);
          --count_;
        }
      }
}

void FrontierMap::makeDormant(const std::vector<std::uint32_t>& cells) {
  for (const std::uint32_t i : cells)
    if (frontier_.test(i)) dormant_.set(i);
}

std::size_t FrontierMap::dormantCount() const noexcept {
  std::size_t n = 0;
  for (std::size_t w = 0; w < dormant_.wordCount(); ++w)
    n += static_cast<std::size_t>(__builtin_popcountll(dormant_.word(w) & frontier_.word(w)));
  return n;
}

std::size_t FrontierMap::wakeAll() noexcept {
  const std::size_t n = dormantCount();
  dormant_.clear();
  return n;
}

std::vector<FrontierCluster> FrontierMap::clusters(const OccupancyGrid& grid, const ClusterConfig& cfg) {
  std::vector<FrontierCluster> out;
  std::vector<std::uint32_t> seen;
  for (std::size_t w = 0; w < frontier_.wordCount(); ++w) {
    std::uint64_t bits = frontier_.word(w) & ~dormant_.word(w) & ~visited_.word(w);
    while (bits) {
      const std::size_t seed = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
      bits &= bits - 1;
      if (visited_.test(seed)) continue;
      FrontierCluster cl;
      queue_.assign(1, static_cast<std::uint32_t>(seed));
      visited_.set(seed);
      for (std::size_t q = 0; q < queue_.size(); ++q) {
        const std::uint32_t i = queue_[q];
        cl.cells.push_back(i);
        const Cell c = grid.cellAt(i);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const Cell n = c + Cell(dx, dy, dz);
              if (!grid.inGrid(n)) continue;
              const std::size_t j = grid.index(n);
              if (frontier_.test(j) && !dormant_.test(j) && !visited_.test(j)) {
                visited_.set(j);
                queue_.push_back(static_cast<std::uint32_t>(j));
              }
            }
      }
      seen.insert(seen.end(), cl.cells.begin(), cl.cells.end());
      if (cl.cells.size() < cfg.min_cells) continue;
      Vec3 sum = Vec3::Zero();
      for (const std::uint32_t i : cl.cells) sum += grid.cellCenter(grid.cellAt(i));
      cl.centroid = sum / static_cast<double>(cl.cells.size());
      split(grid, std::move(cl), cfg, out);
    }
  }
  for (const std::uint32_t i : seen) visited_.reset(i);
  return out;
}

void FrontierMap::split(const OccupancyGrid& grid, FrontierCluster cl, const ClusterConfig& cfg,
                        std::vector<FrontierCluster>& out) const {
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  double far = 0.0;
  for (const std::uint32_t i : cl.cells) {
    const Eigen::Vector2d d = (grid.cellCenter(grid.cellAt(i)) - cl.centroid).head<2>();
    cov += d * d.transpose();
    far = std::max(far, d.norm());
  }
  if (far <= cfg.max_radius_xy || cl.cells.size() < 2) {
    out.push_back(std::move(cl));
    return;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  FrontierCluster halves[2];
  for (const std::uint32_t i : cl.cells) {
    const Eigen::Vector2d d = (grid.cellCenter(grid.cellAt(i)) - cl.centroid).head<2>();
    halves[d.dot(axis) >= 0.0 ? 0 : 1].cells.push_back(i);
  }
  for (FrontierCluster& h : halves) {
    if (h.cells.empty()) continue;
    Vec3 sum = Vec3::Zero();
    for (const std::uint32_t i : h.cells) sum += grid.cellCenter(grid.cellAt(i));
    h.centroid = sum / static_cast<double>(h.cells.size());
    if (h.cells.size() == cl.cells.size()) {  // rounding put everything on one side: keep it whole
      out.push_back(std::move(h));
      continue;
    }
    split(grid, std::move(h), cfg, out);
  }
}

std::size_t FrontierMap::bytes() const noexcept {
  return frontier_.bytes() + dormant_.bytes() + visited_.bytes() + queue_.capacity() * sizeof(std::uint32_t);
}

}  // namespace omnitopo::dense
