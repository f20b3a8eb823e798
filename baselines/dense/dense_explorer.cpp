#include "omnitopo/baselines/dense/dense_explorer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "omnitopo/solvers/atsp/solve.h"

namespace omnitopo::dense {

using planner::Step;
using planner::Trajectory;

Status DenseConfig::validate() const {
  if (Status s = grid.validate(); !s) return s;
  if (Status s = cluster.validate(); !s) return s;
  if (Status s = viewpoint.validate(); !s) return s;
  if (!(std::isfinite(safety_margin) && safety_margin >= 0.0)) return Error{"must be >= 0", "dense.safety_margin"};
  if (!(covered_fraction > 0.0 && covered_fraction <= 1.0)) return Error{"must be in (0, 1]", "dense.covered_fraction"};
  if (blocked_confirmations < 1) return Error{"must be at least 1", "dense.blocked_confirmations"};
  if (!(std::isfinite(blocked_lookahead_s) && blocked_lookahead_s >= 0.0))
    return Error{"must be >= 0", "dense.blocked_lookahead_s"};
  if (atsp_node_limit < 1) return Error{"must be at least 1", "dense.atsp_node_limit"};
  if (atsp_max_viewpoints < 1) return Error{"must be at least 1", "dense.atsp_max_viewpoints"};
  if (stranded_plans < 1) return Error{"must be at least 1", "dense.stranded_plans"};
  if (!(std::isfinite(retreat_radius_m) && retreat_radius_m >= 0.5))
    return Error{"must be >= 0.5", "dense.retreat_radius_m"};
  if (!(std::isfinite(wake_min_new_m3) && wake_min_new_m3 >= 0.0))
    return Error{"must be >= 0", "dense.wake_min_new_m3"};
  return Ok{};
}

DenseExplorer::DenseExplorer(const DenseConfig& cfg, OccupancyGrid grid, const SensorLayout& sensor,
                             const planner::VehicleLimits& vehicle, std::function<double()> clock)
    : cfg_(cfg),
      sensor_(sensor),
      vehicle_(vehicle),
      clock_(std::move(clock)),
      grid_(std::move(grid)),
      frontiers_(grid_),
      fusion_(sensor) {}

Result<DenseExplorer> DenseExplorer::create(const DenseConfig& cfg, const Box& bounds, const SensorLayout& sensor,
                                            const planner::VehicleLimits& vehicle, std::function<double()> clock) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (Status s = sensor.validate(); !s) return Error{s.error().message, "sensor." + s.error().where};
  if (Status s = vehicle.validate(); !s) return s.error();
  if (!clock) return Error{"a clock is needed to time the modules", "dense.clock"};
  auto grid = OccupancyGrid::create(bounds, cfg.grid);
  if (!grid.ok()) return grid.error();
  return DenseExplorer(cfg, std::move(grid).value(), sensor, vehicle, std::move(clock));
}

bool DenseExplorer::targetCovered() const {
  std::size_t left = 0;
  for (const std::uint32_t i : target_cells_) left += frontiers_.isFrontier(i) ? 1 : 0;
  return static_cast<double>(left) < cfg_.covered_fraction * static_cast<double>(target_cells_.size());
}

bool DenseExplorer::wakeDormant() {
  if (frontiers_.dormantCount() == 0) return false;
  const double cell_m3 = std::pow(grid_.resolution(), 3);
  const std::size_t observed = grid_.observedCount();
  if (observed_at_wake_ && static_cast<double>(observed - *observed_at_wake_) * cell_m3 < cfg_.wake_min_new_m3)
    return false;
  observed_at_wake_ = observed;
  ++stats_.wakes;
  stats_.woken_cells += frontiers_.wakeAll();
  return true;
}

bool DenseExplorer::blockedAhead(const Vec3& position, double t) const {
  const double end = std::min(trajectory_.endTime(), t + cfg_.blocked_lookahead_s);
  for (double tau = t; tau <= end; tau += 0.05) {
    const Vec3 p = trajectory_.position(tau);
    if ((p - position).head<2>().norm() < 0.2) continue;  // the vehicle's own column may flicker with noise
    if (!slice_->traversable(slice_->columnOf(p))) return true;
  }
  return false;
}

std::vector<Vec3> DenseExplorer::shortcut(const Vec3& from, const std::vector<Column>& path) const {
  std::vector<Vec3> corners{from};
  Vec3 anchor = from;
  for (std::size_t j = 1; j < path.size(); ++j) {
    if (slice_->lineClear(anchor, slice_->centre(path[j]))) continue;
    anchor = slice_->centre(path[j - 1]);
    corners.push_back(anchor);
  }
  const Vec3 goal = slice_->centre(path.back());
  if ((goal - corners.back()).norm() > 1e-9) corners.push_back(goal);
  return corners;
}

Result<Trajectory> DenseExplorer::localTrajectory(const std::vector<Vec3>& corners, double t0) const {
  return Trajectory::restToRest(corners, t0, vehicle_.v_max, vehicle_.a_max);
}

void DenseExplorer::plan(const Vec3& position, double t, Step& out) {
  const double t1 = clock_();
  ++stats_.plans;
  out.command.replanned = true;
  const bool moving = trajectory_.velocity(t).norm() > 0.0;
  const Trajectory prefix = moving ? trajectory_.brakeAt(t, vehicle_.a_max) : Trajectory::hold(position, t);
  trajectory_ = prefix;
  has_target_ = false;
  target_cells_.clear();
  blocked_streak_ = 0;
  const Vec3 from = prefix.endPosition();
  auto finishTiming = [&](double t2) {
    out.timing.global_path_ms = (t2 - t1) * 1e3;
    out.timing.local_traj_ms = (clock_() - t2) * 1e3;
  };

  std::vector<FrontierCluster> clusters = frontiers_.clusters(grid_, cfg_.cluster);
  std::optional<Column> start = slice_->nearestTraversable(from, 0.5);
  if (!start) {
    // The way out for a vehicle whose own column the map no longer holds traversable: a straight open line.
    start = slice_->nearestTraversable(
        from, cfg_.retreat_radius_m, [&](const Column& n) { return slice_->lineOpen(grid_, from, slice_->centre(n)); });
    stats_.retreats += start ? 1 : 0;
  }
  if (clusters.empty() && start && wakeDormant()) clusters = frontiers_.clusters(grid_, cfg_.cluster);
  stats_.last_clusters = clusters.size();
  if (clusters.empty()) {
    finished_ = start.has_value();  // before the map around the vehicle is known, nothing is "finished"
    stats_.dormant_cells_left = frontiers_.dormantCount();
    return finishTiming(clock_());
  }
  if (!start) {
    ++stats_.no_start;
    return finishTiming(clock_());
  }
  // One viewpoint per cluster; clusters without one are made dormant.
  std::vector<Viewpoint> vps;
  std::vector<std::size_t> owner;
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    if (auto vp = chooseViewpoint(grid_, *slice_, clusters[k], sensor_, cfg_.viewpoint)) {
      vps.push_back(*vp);
      owner.push_back(k);
    } else {
      frontiers_.makeDormant(clusters[k].cells);
      ++stats_.dormant_clusters;
      ++stats_.dormant_no_viewpoint;
    }
  }
  std::vector<Column> columns;
  for (const Viewpoint& v : vps) columns.push_back(v.column);
  const PathCosts from_start = slice_->search(*start, columns);
  std::vector<std::size_t> reachable;
  for (std::size_t k = 0; k < vps.size(); ++k)
    if (std::isfinite(from_start.metres[k])) reachable.push_back(k);
  if (reachable.empty() && !vps.empty()) {
    // Unreachable from here may be the vehicle's own column hemmed in for a moment: hold and try again, and give
    // these clusters up only when it lasts.
    ++stats_.stranded_plans;
    if (++stranded_streak_ >= cfg_.stranded_plans) {
      for (std::size_t k = 0; k < vps.size(); ++k) frontiers_.makeDormant(clusters[owner[k]].cells);
      stats_.dormant_clusters += vps.size();
      stats_.dormant_unreachable += vps.size();
      stranded_streak_ = 0;
    }
  }
  if (reachable.empty()) return finishTiming(clock_());
  stranded_streak_ = 0;
  std::sort(reachable.begin(), reachable.end(),
            [&](std::size_t a, std::size_t b) { return from_start.metres[a] < from_start.metres[b]; });
  if (reachable.size() > cfg_.atsp_max_viewpoints) reachable.resize(cfg_.atsp_max_viewpoints);

  // Open ATSP from the vehicle over the reachable viewpoints; costs are grid path lengths in millimetres.
  std::size_t chosen = reachable.front();
  if (reachable.size() > 1) {
    const std::size_t n = reachable.size() + 1;
    auto mm = [](double metres) {
      return std::isfinite(metres) ? static_cast<atsp::Cost>(std::llround(metres * 1000.0)) : atsp::kUnreachable;
    };
    std::vector<atsp::Cost> costs(n * n, 0);
    for (std::size_t j = 1; j < n; ++j) costs[j] = mm(from_start.metres[reachable[j - 1]]);
    for (std::size_t i = 1; i < n; ++i) {  // symmetric: search each pair once, from the lower index
      std::vector<Column> later;
      for (std::size_t j = i + 1; j < n; ++j) later.push_back(columns[reachable[j - 1]]);
      if (later.empty()) break;
      const PathCosts d = slice_->search(columns[reachable[i - 1]], later);
      for (std::size_t j = i + 1; j < n; ++j) costs[i * n + j] = costs[j * n + i] = mm(d.metres[j - i - 1]);
    }
    for (std::size_t i = 1; i < n; ++i) costs[i * n] = 0;  // open path: the return to the start is free
    atsp::Options opt;
    opt.now_s = clock_;
    opt.node_limit = cfg_.atsp_node_limit;
    opt.seed = cfg_.seed;
    const auto matrix = atsp::CostMatrix::fromRowMajor(n, std::move(costs));
    const auto sol = matrix.ok() ? atsp::solve(matrix.value(), atsp::Mode::openFrom(0), opt)
                                 : Result<atsp::Solution>(matrix.error());
    if (sol.ok()) {
      chosen = reachable[sol.value().order[1] - 1];
      ++stats_.atsp_calls;
    }
  }
  slice_->search(*start, {columns[chosen]});
  const std::vector<Column> path = slice_->pathTo(columns[chosen]);
  const double t2 = clock_();
  auto local = localTrajectory(shortcut(from, path), prefix.endTime());
  if (local.ok()) {
    trajectory_ = prefix.then(local.value());
    has_target_ = true;
    target_cells_ = std::move(clusters[owner[chosen]].cells);
    targets_.push_back(vps[chosen].position);
  }
  finishTiming(t2);
}

Result<Step> DenseExplorer::step(const Frame& frame) {
  const double t_begin = clock_();
  if (!frame.T_W_B.matrix().allFinite()) return Error{"pose is not finite", "frame.T_W_B"};
  if (!std::isfinite(frame.stamp_s) || frame.stamp_s <= last_stamp_)
    return Error{"stamps must be finite and increase", "frame.stamp_s"};
  last_stamp_ = frame.stamp_s;
  ++stats_.iterations;
  const double t = frame.stamp_s;
  const Vec3 position = frame.T_W_B.translation();
  const CellBox changed = fusion_.fuse(grid_, frame);
  frontiers_.update(grid_, changed);
  if (!slice_) {
    slice_.emplace(grid_, position.z(), vehicle_.radius + cfg_.safety_margin);
    trajectory_ = Trajectory::hold(position, t);
  }
  slice_->update(grid_, changed);

  Step out;
  bool need_plan = false;
  if (!has_target_) {
    need_plan = !finished_;
  } else if (t >= trajectory_.endTime()) {
    ++stats_.arrivals;
    if (!targetCovered()) {
      ++stats_.dormant_clusters;
      ++stats_.dormant_not_cleared;
    }
    frontiers_.makeDormant(target_cells_);  // what the viewpoint did not clear is not cleared from here
    need_plan = true;
  } else if (targetCovered()) {
    ++stats_.covered_replans;
    need_plan = true;
  } else {
    blocked_streak_ = blockedAhead(position, t) ? blocked_streak_ + 1 : 0;
    if (blocked_streak_ >= cfg_.blocked_confirmations) {
      ++stats_.blocked_stops;
      need_plan = true;
    }
  }
  out.timing.map_update_ms = (clock_() - t_begin) * 1e3;
  if (need_plan) plan(position, t, out);
  out.command.trajectory = trajectory_;
  out.command.finished = finished_;
  out.memory.graph = grid_.bytes() + frontiers_.bytes() + (slice_ ? slice_->bytes() : 0);
  out.memory.local_grid = fusion_.bytes() + trajectory_.bytes() + target_cells_.capacity() * sizeof(std::uint32_t) +
                          targets_.capacity() * sizeof(Vec3);
  out.timing.total_ms = (clock_() - t_begin) * 1e3;
  return out;
}

}  // namespace omnitopo::dense
