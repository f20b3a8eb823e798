#include "omnitopo/planner/local/certificate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omnitopo::planner {

Status CertificateConfig::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(v_max)) return Error{"must be finite and positive", "certificate.v_max"};
  if (!positive(a_max)) return Error{"must be finite and positive", "certificate.a_max"};
  if (!(positive(sample_dt) && sample_dt <= 0.01)) return Error{"must be in (0, 0.01] s", "certificate.sample_dt"};
  if (!(std::isfinite(exact_clearance_m) && exact_clearance_m >= 0.0))
    return Error{"must be finite and ≥ 0", "certificate.exact_clearance_m"};
  return Ok{};
}

Certificate certify(const Trajectory& traj, const LocalGrid& grid, const CertificateConfig& cfg, double from_t) {
  OMNITOPO_EXPECTS("LOCAL-4", cfg.validate().ok() && std::isfinite(from_t));
  const double t0 = std::max(from_t, traj.startTime());
  const double span = std::max(0.0, traj.endTime() - t0);
  const auto steps = static_cast<std::size_t>(std::ceil(span / cfg.sample_dt));
  Certificate c;
  c.min_clearance_m = std::numeric_limits<double>::infinity();
  c.inside_window = true;
  bool finite = true;
  // clearanceBound is 1-Lipschitz inside the window: a sample at distance d from the last one read (the anchor)
  // has at least the anchor's bound less d. Such a sample is read only when that falls below `exact`, so every
  // sample whose bound is below `exact` is read, and the verdict is the one of reading them all.
  const double exact = std::max(cfg.exact_clearance_m, grid.vehicleRadius());
  Vec3 anchor = Vec3::Zero();
  double anchor_bound = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = steps == 0 ? t0 : t0 + span * static_cast<double>(i) / static_cast<double>(steps);
    const Vec3 p = traj.position(t), v = traj.velocity(t), a = traj.acceleration(t);
    finite = finite && p.allFinite() && v.allFinite() && a.allFinite();
    c.max_speed = std::max(c.max_speed, v.norm());
    c.max_acc = std::max(c.max_acc, a.norm());
    const bool inside = grid.inside(p);
    c.inside_window = c.inside_window && inside;
    double bound = inside ? anchor_bound - (p - anchor).norm() : -std::numeric_limits<double>::infinity();
    if (!(bound >= exact)) {
      bound = grid.clearanceBound(p);
      ++c.reads;
      if (inside) {
        anchor = p;
        anchor_bound = bound;
      }
    }
    c.min_clearance_m = std::min(c.min_clearance_m, bound);
  }
  c.samples = steps + 1;
  // A relative 1e-9 on the dynamic limits absorbs rounding of trajectories that sit exactly on them.
  c.ok = finite && c.inside_window && c.max_speed <= cfg.v_max * (1.0 + 1e-9) &&
         c.max_acc <= cfg.a_max * (1.0 + 1e-9) && c.min_clearance_m >= grid.vehicleRadius();
  OMNITOPO_ENSURES("LOCAL-4", !c.ok || (c.inside_window && c.min_clearance_m >= grid.vehicleRadius() &&
                                        span / static_cast<double>(std::max<std::size_t>(steps, 1)) <=
                                            cfg.sample_dt * (1.0 + 1e-12)));
  return c;
}

}  // namespace omnitopo::planner
