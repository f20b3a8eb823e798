// The simulator's checkpoint state (spec/checkpoint.md CKPT-3): the vehicle and the cells observed so far. The
// sensor needs none of its own: frame i's noise is drawn from (seed, i) alone (SIM-5), and the frame index is
// the simulation loop's.
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/vehicle.h"

namespace omnitopo::sim {

void Vehicle::saveState(StateWriter& out) const {
  out.vec3(position_);
  out.u64(collisions_);
  out.flag(first_collision_.has_value());
  out.vec3(first_collision_.value_or(Vec3::Zero()));
  out.f64(path_length_);
  out.f64(min_clearance_);
}

void Vehicle::loadState(StateReader& in) {
  const Vec3 p = in.finiteVec3("vehicle.position");
  const std::uint64_t collisions = in.u64("vehicle.collisions");
  const bool collided = in.flag("vehicle.first_collision");
  const Vec3 first = in.finiteVec3("vehicle.first_collision");
  const double length = in.finite("vehicle.path_length");
  const double clearance = in.f64("vehicle.min_clearance");
  if (!in.ok()) return;
  if (collided != (collisions > 0))
    return in.failAt("a first collision exactly when it collided", "vehicle.collisions");
  position_ = p;
  collisions_ = static_cast<std::size_t>(collisions);
  first_collision_ = collided ? std::optional<Vec3>(first) : std::nullopt;
  path_length_ = length;
  min_clearance_ = clearance;
}

void CoverageTracker::saveState(StateWriter& out) const {
  out.u64(observed_.universe());
  out.vector(observed_.words(), [](StateWriter& w, std::uint64_t x) { w.u64(x); });
}

void CoverageTracker::loadState(StateReader& in) {
  const std::uint64_t n = in.u64("coverage.cells");
  std::vector<std::uint64_t> words;
  in.vector(words, "coverage.observed", 8, [](StateReader& r, std::uint64_t& x) { x = r.u64("coverage.observed"); });
  if (!in.ok()) return;
  if (n != gt_->cellCount())
    return in.failAt("observed cells of a grid of " + std::to_string(n) + " cells, this world's has " +
                         std::to_string(gt_->cellCount()),
                     "coverage.cells");
  CellSet observed;
  if (!observed.assignWords(static_cast<std::size_t>(n), std::move(words)))
    return in.failAt("the observed cells do not fit the grid", "coverage.observed");
  const std::vector<std::uint64_t>& volume = reachable_.volume.words();
  std::size_t reachable = 0;
  for (std::size_t k = 0; k < volume.size(); ++k)
    reachable += static_cast<std::size_t>(__builtin_popcountll(observed.words()[k] & volume[k]));
  observed_ = std::move(observed);
  observed_reachable_ = reachable;
}

}  // namespace omnitopo::sim
