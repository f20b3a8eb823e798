#include "omnitopo/baselines/dense/occupancy_grid.h"

#include <cmath>
#include <limits>

namespace omnitopo::dense {

namespace {
bool probability(double p) { return std::isfinite(p) && p > 0.0 && p < 1.0; }
double logit(double p) { return std::log(p / (1.0 - p)); }
std::int8_t quantise(double logodds) {
  return static_cast<std::int8_t>(std::lround(logodds / OccupancyGrid::kLogOddsUnit));
}
}  // namespace

Status GridConfig::validate() const {
  if (!(std::isfinite(resolution) && resolution >= 0.02 && resolution <= 1.0))
    return Error{"must be in [0.02, 1] metres", "dense.resolution"};
  for (const auto& [p, name] :
       {std::pair{p_hit, "dense.p_hit"}, std::pair{p_miss, "dense.p_miss"}, std::pair{p_min, "dense.p_min"},
        std::pair{p_max, "dense.p_max"}, std::pair{p_occupied, "dense.p_occupied"}, std::pair{p_free, "dense.p_free"}})
    if (!probability(p)) return Error{"must be a probability in (0, 1)", name};
  if (!(p_miss < 0.5 && p_hit > 0.5)) return Error{"need p_miss < 0.5 < p_hit", "dense.p_hit"};
  if (!(p_min < p_free && p_free < 0.5 && 0.5 < p_occupied && p_occupied < p_max))
    return Error{"need p_min < p_free < 0.5 < p_occupied < p_max", "dense.p_free"};
  // Quantised log-odds must stay inside a signed byte, away from the unobserved marker.
  if (std::abs(logit(p_min)) / OccupancyGrid::kLogOddsUnit > 126 || logit(p_max) / OccupancyGrid::kLogOddsUnit > 126)
    return Error{"log-odds of p_min and p_max must lie within ±2.52", "dense.p_max"};
  if (max_cells < 1) return Error{"must be at least 1", "dense.max_cells"};
  return Ok{};
}

Result<OccupancyGrid> OccupancyGrid::create(const Box& bounds, const GridConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (!bounds.min.allFinite() || !bounds.max.allFinite() || !(bounds.min.array() < bounds.max.array()).all())
    return Error{"bounds must be finite with min < max", "bounds"};
  OccupancyGrid g;
  g.cfg_ = cfg;
  g.origin_ = bounds.min;
  const Vec3 extent = (bounds.max - bounds.min) / cfg.resolution;
  double n = 1.0;
  for (int k = 0; k < 3; ++k) {
    g.dims_[k] = std::max(1, static_cast<int>(std::ceil(extent[k] - 1e-9)));
    n *= g.dims_[k];
  }
  if (n > static_cast<double>(cfg.max_cells) || n > static_cast<double>(std::numeric_limits<std::uint32_t>::max()))
    return Error{"grid of " + std::to_string(static_cast<long long>(n)) + " cells exceeds max_cells",
                 "dense.max_cells"};
  const auto cells = static_cast<std::size_t>(n);
  g.logodds_.assign(cells, kUnobserved);
  g.touched_ = Bitset(cells);
  g.hit_ = Bitset(cells);
  g.hit_q_ = quantise(logit(cfg.p_hit));
  g.miss_q_ = quantise(logit(cfg.p_miss));
  g.min_q_ = quantise(logit(cfg.p_min));
  g.max_q_ = quantise(logit(cfg.p_max));
  g.occ_q_ = quantise(logit(cfg.p_occupied));
  g.free_q_ = quantise(logit(cfg.p_free));
  return g;
}

Cell OccupancyGrid::cellOf(const Vec3& p) const noexcept {
  const Vec3 g = (p - origin_) / cfg_.resolution;
  return Cell(static_cast<int>(std::floor(g.x())), static_cast<int>(std::floor(g.y())),
              static_cast<int>(std::floor(g.z())));
}

Vec3 OccupancyGrid::cellCenter(const Cell& c) const noexcept {
  return origin_ + (c.cast<double>().array() + 0.5).matrix() * cfg_.resolution;
}

Cell OccupancyGrid::cellAt(std::size_t i) const noexcept {
  const auto nx = static_cast<std::size_t>(dims_.x());
  const auto ny = static_cast<std::size_t>(dims_.y());
  return Cell(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny)));
}

CellState OccupancyGrid::state(std::size_t i) const noexcept {
  const std::int8_t l = logodds_[i];
  if (l == kUnobserved) return CellState::Unknown;
  if (l >= occ_q_) return CellState::Occupied;
  if (l <= free_q_) return CellState::Free;
  return CellState::Unknown;
}

void OccupancyGrid::beginFrame() {
  touched_list_.clear();
  frame_box_ = CellBox{};
}

void OccupancyGrid::touch(std::size_t i, bool hit) {
  if (!touched_.test(i)) {
    touched_.set(i);
    touched_list_.push_back(static_cast<std::uint32_t>(i));
  }
  if (hit) hit_.set(i);
}

void OccupancyGrid::addFree(const Vec3& from, const Vec3& to) {
  traverseSegment(origin_, cfg_.resolution, dims_, from, to, [&](const Cell& c) {
    touch(index(c), false);
    frame_box_.extend(c);
  });
}

void OccupancyGrid::addSeen(const Vec3& from, const Vec3& to) {
  traverseSegment(origin_, cfg_.resolution, dims_, from, to, [&](const Cell& c) {
    std::int8_t& l = logodds_[index(c)];
    if (l != kUnobserved) return;
    l = 0;
    ++observed_count_;
    frame_box_.extend(c);
  });
}

void OccupancyGrid::addHit(const Vec3& p) {
  const Cell c = cellOf(p);
  if (!inGrid(c)) return;
  touch(index(c), true);
  frame_box_.extend(c);
}

CellBox OccupancyGrid::endFrame() {
  for (const std::uint32_t i : touched_list_) {
    const bool hit = hit_.test(i);
    const bool first = logodds_[i] == kUnobserved;
    observed_count_ += first ? 1 : 0;
    const int before = first ? 0 : logodds_[i];
    logodds_[i] = static_cast<std::int8_t>(std::clamp(before + (hit ? hit_q_ : miss_q_), int{min_q_}, int{max_q_}));
    touched_.reset(i);
    hit_.reset(i);
  }
  touched_list_.clear();
  return frame_box_;
}

std::size_t OccupancyGrid::bytes() const noexcept {
  return logodds_.capacity() * sizeof(std::int8_t) + touched_.bytes() + hit_.bytes() +
         touched_list_.capacity() * sizeof(std::uint32_t);
}

}  // namespace omnitopo::dense
