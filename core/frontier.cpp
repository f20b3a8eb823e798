#include "omnitopo/core/frontier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "omnitopo/core/sector_math.h"

namespace omnitopo {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

FrontierConfig FrontierConfig::paperLiteral() {
  FrontierConfig c;
  c.heading_rule = HeadingRule::DropContaining;
  c.placement = Placement::Midpoint;
  c.merge_distance = 0.0;
  return c;
}

Status FrontierConfig::validate() const {
  if (!std::isfinite(phi_d_deg) || phi_d_deg < 0.0 || phi_d_deg >= 360.0)
    return Error{"must be in [0, 360) degrees", "frontier.phi_d_deg"};
  if (!finitePositive(tau_d)) return Error{"must be finite and positive", "frontier.tau_d"};
  if (!std::isfinite(max_interval_deg) || max_interval_deg <= 0.0 || max_interval_deg > 360.0)
    return Error{"must be in (0, 360] degrees", "frontier.max_interval_deg"};
  if (!std::isfinite(clearance) || clearance < 0.0) return Error{"must be finite and ≥ 0", "frontier.clearance"};
  if (!std::isfinite(min_distance) || min_distance < 0.0)
    return Error{"must be finite and ≥ 0", "frontier.min_distance"};
  if (!finitePositive(step) || step > 10.0) return Error{"must be in (0, 10] metres", "frontier.step"};
  if (!std::isfinite(max_shift_deg) || max_shift_deg < 0.0 || max_shift_deg > 90.0)
    return Error{"must be in [0, 90] degrees", "frontier.max_shift_deg"};
  if (!std::isfinite(merge_distance) || merge_distance < 0.0)
    return Error{"must be finite and ≥ 0", "frontier.merge_distance"};
  return Ok{};
}

int intervalWidth(const Interval& iv, int n) { return (iv.right - iv.left + n) % n + 1; }

bool intervalContains(const Interval& iv, int s, int n) { return (s - iv.left + n) % n < intervalWidth(iv, n); }

std::vector<Interval> traversableIntervals(const Descriptor& D, const FrontierConfig& cfg) {
  OMNITOPO_EXPECTS("FRONT-1", !D.empty());
  const int n = D.size();
  const double width_deg = 360.0 / n;
  std::vector<Interval> out;

  // (a) runs of empty sectors, found from a non-empty sector so that a run through sector 0 stays whole.
  int anchor = -1;
  for (int j = 0; j < n && anchor < 0; ++j)
    if (!D.isEmptySector(j)) anchor = j;
  if (anchor < 0) {
    out.push_back({0, n - 1, IntervalKind::Empty});  // a full empty circle is wider than any φ_d < 360°
  } else {
    for (int step = 1; step <= n; ++step) {
      const int j = (anchor + step) % n;
      if (!D.isEmptySector(j) || D.isEmptySector((j - 1 + n) % n)) continue;
      int len = 0;
      while (D.isEmptySector((j + len) % n)) ++len;
      if (len * width_deg > cfg.phi_d_deg) out.push_back({j, (j + len - 1) % n, IntervalKind::Empty});
    }
  }
  // (b) depth discontinuities between neighbours j and j+1.
  for (int j = 0; j < n; ++j) {
    const int k = (j + 1) % n;
    if (n > 1 && std::abs(static_cast<double>(D[j]) - D[k]) > cfg.tau_d)
      out.push_back({j, k, IntervalKind::Discontinuity});
  }
  std::sort(out.begin(), out.end(),
            [](const Interval& a, const Interval& b) { return a.left != b.left ? a.left < b.left : a.kind < b.kind; });
#ifdef OMNITOPO_CHECKED
  for (const Interval& iv : out) {
    if (iv.kind == IntervalKind::Empty) {
      OMNITOPO_ENSURES("FRONT-1", intervalWidth(iv, n) * width_deg > cfg.phi_d_deg);
      for (int k = 0; k < intervalWidth(iv, n); ++k) OMNITOPO_ENSURES("FRONT-1", D.isEmptySector((iv.left + k) % n));
    } else {
      OMNITOPO_ENSURES("FRONT-2", iv.right == (iv.left + 1) % n &&
                                      std::abs(static_cast<double>(D[iv.left]) - D[iv.right]) > cfg.tau_d);
    }
  }
#endif
  OMNITOPO_ENSURES("FRONT-3", anchor >= 0 || (out.size() == 1 && intervalWidth(out[0], n) == n));
  return out;
}

std::vector<Interval> splitIntervals(const std::vector<Interval>& intervals, int n, const FrontierConfig& cfg) {
  const double width_deg = 360.0 / n;
  std::vector<Interval> out;
  for (const Interval& iv : intervals) {
    const int w = intervalWidth(iv, n);
    const int max_sectors = std::max(1, static_cast<int>(std::floor(cfg.max_interval_deg / width_deg + 1e-9)));
    const int effective = (w + max_sectors - 1) / max_sectors;
    int start = iv.left;
    for (int p = 0; p < effective; ++p) {
      const int len = w / effective + (p < w % effective ? 1 : 0);
      out.push_back({start, (start + len - 1) % n, iv.kind});
      start = (start + len) % n;
    }
  }
  OMNITOPO_ENSURES("FRONT-4", out.size() >= intervals.size());
#ifdef OMNITOPO_CHECKED
  int in = 0, parts_width = 0;
  for (const Interval& iv : intervals) in += intervalWidth(iv, n);
  for (const Interval& iv : out) {
    parts_width += intervalWidth(iv, n);
    OMNITOPO_ENSURES("FRONT-4",
                     intervalWidth(iv, n) == 1 || intervalWidth(iv, n) * width_deg <= cfg.max_interval_deg + 1e-9);
  }
  OMNITOPO_ENSURES("FRONT-4", in == parts_width);
#endif
  return out;
}

Eigen::Vector2d midpointOf(const Descriptor& D, const Interval& iv) {
  const double w = D.sectorWidthRad();
  auto boundary = [&](int j) {
    const double a = (j + 0.5) * w;
    return Eigen::Vector2d(D[j] * std::cos(a), D[j] * std::sin(a));
  };
  return 0.5 * (boundary(iv.left) + boundary(iv.right));
}

double obstacleClearance(const Descriptor& D, const SectorGeometry& g, double px, double py) {
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < D.size(); ++j)
    if (!D.isEmptySector(j)) best = std::min(best, distanceToSectorArc(g, j, D[j], px, py));
  return best;
}

// FRONT-7: the acceptable position nearest to the midpoint. For each bearing β0 + k·(θ/2), |k·θ/2| ≤ max_shift,
// the corridor from the node stays clear up to a range found by bisection (clear is monotone in range); from
// min(that range, |mid|) inward in steps, the first point with clearance is the bearing's best. The bearing
// whose point lies nearest to the midpoint wins; ties go to the smaller shift, then to the positive one.
std::optional<Eigen::Vector2d> placeWithClearance(const Descriptor& D, const SectorGeometry& g,
                                                  const Eigen::Vector2d& mid, double height, const FrontierConfig& cfg,
                                                  const VisibilityConfig& vis) {
  const double rho0 = mid.norm();
  if (!(rho0 >= cfg.min_distance) || rho0 == 0.0) return std::nullopt;
  const double beta0 = std::atan2(mid.y(), mid.x());
  const double shift_step = g.widthRad() / 2.0;
  const int shifts = static_cast<int>(std::floor(cfg.max_shift_deg * kDeg / shift_step + 1e-9));
  VisibilityConfig corridor = vis;
  corridor.rule = SightRule::Corridor;
  auto clearTo = [&](double c, double s, double rho) {
    return sightLine(D, g, Vec3::Zero(), Vec3(rho * c, rho * s, 0.0), height, corridor) == Sight::Clear;
  };
  std::optional<Eigen::Vector2d> best;
  double best_err = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 2 * shifts; ++k) {
    const int steps = (k + 1) / 2;  // 0, 1, 1, 2, 2, ...: whole steps, alternating sign
    const double beta = beta0 + (k == 0 ? 0.0 : (k % 2 == 1 ? 1.0 : -1.0) * static_cast<double>(steps) * shift_step);
    // Every point of a bearing Δ off mid's lies at least |mid|·sin Δ from it: no later bearing can do better.
    if (best && rho0 * std::sin(std::min(steps * shift_step, std::numbers::pi / 2)) >= best_err) break;
    const double c = std::cos(beta), s = std::sin(beta);
    double reach = rho0;
    if (!clearTo(c, s, reach)) {
      if (!clearTo(c, s, cfg.min_distance)) continue;
      double lo = cfg.min_distance, hi = rho0;
      while (hi - lo > 0.5 * cfg.step) {
        const double m = 0.5 * (lo + hi);
        (clearTo(c, s, m) ? lo : hi) = m;
      }
      reach = lo;
    }
    for (double rho = reach; rho >= cfg.min_distance; rho -= cfg.step) {
      const Eigen::Vector2d p(rho * c, rho * s);
      const double err = (p - mid).norm();
      if (err >= best_err) break;  // further inward only moves away from the midpoint
      if (obstacleClearance(D, g, p.x(), p.y()) < cfg.clearance) continue;
      // Clear is monotone in range up to rounding at the corridor's edge: confirm the point itself.
      if (rho != reach && !clearTo(c, s, rho)) continue;
      best = p;
      best_err = err;
      break;
    }
    if (best && best_err < 0.5 * cfg.step) break;  // the midpoint itself is acceptable
  }
  return best;
}

CandidateSet frontierCandidates(const Descriptor& D, const SectorGeometry& g, const Vec3& node_W,
                                std::optional<double> prev_heading_rad, double height, const FrontierConfig& cfg,
                                const VisibilityConfig& vis) {
  OMNITOPO_EXPECTS("FRONT-1", !D.empty() && g.size() == D.size() && node_W.allFinite());
#ifdef OMNITOPO_CHECKED
  OMNITOPO_EXPECTS("FRONT-9", cfg.validate().ok() && vis.validate().ok());
#endif
  const int n = D.size();
  CandidateSet out;
  out.intervals = splitIntervals(traversableIntervals(D, cfg), n, cfg);
  std::optional<int> heading_sector;
  if (cfg.heading_rule == HeadingRule::DropContaining && prev_heading_rad && std::isfinite(*prev_heading_rad))
    heading_sector = sector_math::exactSector(std::cos(*prev_heading_rad), std::sin(*prev_heading_rad), n);

  for (const Interval& iv : out.intervals) {
    if (heading_sector && intervalContains(iv, *heading_sector, n)) {
      ++out.dropped_heading;
      continue;
    }
    Eigen::Vector2d p = midpointOf(D, iv);
    if (cfg.placement == Placement::Clearance) {
      const auto placed = placeWithClearance(D, g, p, height, cfg, vis);
      if (!placed) {
        ++out.dropped_placement;
        continue;
      }
      p = *placed;
    }
    const Vec3 pos(node_W.x() + p.x(), node_W.y() + p.y(), node_W.z());
    const bool near_earlier = std::any_of(out.candidates.begin(), out.candidates.end(), [&](const Candidate& c) {
      return (c.position_W - pos).head<2>().norm() < cfg.merge_distance;
    });
    if (near_earlier) {
      ++out.merged;
      continue;
    }
    out.candidates.push_back({iv, p, pos});
  }
#ifdef OMNITOPO_CHECKED
  VisibilityConfig corridor = vis;
  corridor.rule = SightRule::Corridor;
  for (std::size_t i = 0; i < out.candidates.size(); ++i) {
    const Vec3& p = out.candidates[i].position_W;
    OMNITOPO_ENSURES("FRONT-6", p.z() == node_W.z());
    const double px = out.candidates[i].offset_C.x(), py = out.candidates[i].offset_C.y();
    if (cfg.placement == Placement::Clearance) {
      OMNITOPO_ENSURES("FRONT-7", obstacleClearance(D, g, px, py) >= cfg.clearance);
      OMNITOPO_ENSURES("FRONT-7", sightLine(D, g, Vec3::Zero(), Vec3(px, py, 0.0), height, corridor) == Sight::Clear);
    }
    for (std::size_t k = 0; k < i; ++k)
      OMNITOPO_ENSURES("FRONT-8", (out.candidates[k].position_W - p).head<2>().norm() >= cfg.merge_distance);
  }
#endif
  const auto inHeading = [&](const Candidate& c) { return intervalContains(c.interval, *heading_sector, n); };
  OMNITOPO_ENSURES("FRONT-5", !heading_sector || std::none_of(out.candidates.begin(), out.candidates.end(), inHeading));
  return out;
}

}  // namespace omnitopo
