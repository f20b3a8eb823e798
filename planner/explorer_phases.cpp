#include "omnitopo/planner/explorer_phases.h"

#include <algorithm>
#include <cmath>

#include "omnitopo/core/contract.h"

namespace omnitopo::planner {

bool allowed(Phase phase, Event event) {
  switch (event) {
    case Event::Started: return phase == Phase::Start;
    case Event::Planned:
    case Event::NothingLeft: return phase == Phase::Replan;
    case Event::Waited:
    case Event::SteppedAside:
    case Event::Visited:
    case Event::AttemptFailed: return phase == Phase::Flying || phase == Phase::BrakingToVisit;
    case Event::StopToVisit:
    case Event::TargetRemoved: return phase == Phase::Flying;
  }
  return false;
}

Phase transition(Phase phase, Event event) {
  OMNITOPO_EXPECTS("EXPL-8", allowed(phase, event));
  switch (event) {
    case Event::Started:
    case Event::Visited:
    case Event::TargetRemoved:
    case Event::AttemptFailed: return Phase::Replan;
    case Event::Planned:
    case Event::SteppedAside: return Phase::Flying;
    case Event::NothingLeft: return Phase::Finished;
    case Event::StopToVisit: return Phase::BrakingToVisit;
    case Event::Waited: return phase;
  }
  return phase;
}

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::Start: return "start";
    case Phase::Replan: return "replan";
    case Phase::Flying: return "flying";
    case Phase::BrakingToVisit: return "braking_to_visit";
    case Phase::Finished: return "finished";
  }
  return "?";
}

namespace {
// A visit could be made from this frame: no return inside the sight corridor, or waited long enough for one.
bool mayVisitFrom(const VisitSituation& s, const VisitRules& r) {
  return s.nearest_m >= r.corridor_half_width || s.waits >= r.visit_wait_frames;
}
}  // namespace

bool atVisitPoint(const VisitSituation& s, const VisitRules& r) {
  return (s.distance_m <= r.reach_radius || s.braking_to_visit) && s.at_rest;
}

bool seeksClearerPoint(const VisitSituation& s, const VisitRules& r) {
  return atVisitPoint(s, r) && mayVisitFrom(s, r) && !s.stepped && s.nearest_m < r.visit_clearance;
}

VisitAction decideVisit(const VisitSituation& s, const VisitRules& r, bool clearer_found) {
  OMNITOPO_EXPECTS("EXPL-8", !clearer_found || seeksClearerPoint(s, r));
  if (!atVisitPoint(s, r)) return VisitAction::NotThere;
  if (!mayVisitFrom(s, r)) return VisitAction::Wait;
  if (clearer_found) return VisitAction::StepAside;
  return VisitAction::Visit;
}

std::optional<Vec3> clearerVisitPoint(const Descriptor& D, const Vec3& position, double clearance) {
  Eigen::Vector2d push = Eigen::Vector2d::Zero();
  double nearest = clearance;
  for (int j = 0; j < D.size(); ++j) {
    if (D[j] >= clearance) continue;
    const double a = (j + 0.5) * D.sectorWidthRad();
    push -= (clearance - D[j]) * Eigen::Vector2d(std::cos(a), std::sin(a));
    nearest = std::min(nearest, static_cast<double>(D[j]));
  }
  // Returns on opposite sides (a narrow passage) cancel: no way to more clearance, visit where it stands.
  if (push.norm() < 1e-3) return std::nullopt;
  const Eigen::Vector2d step = (clearance - nearest) * push.normalized();
  return Vec3(position.x() + step.x(), position.y() + step.y(), position.z());
}

bool checksTarget(bool final_leg, double distance_m, double correction_range, bool braking_to_visit) {
  return final_leg && distance_m < correction_range && !braking_to_visit;
}

CorrectionAction decideCorrection(int invalid_streak, int confirmations, bool correction_visits) {
  if (invalid_streak < confirmations) return CorrectionAction::Keep;
  return correction_visits ? CorrectionAction::StopToVisit : CorrectionAction::Remove;
}

FlightAction decideFlight(const FlightSituation& s, const FlightRules& r) {
  if (s.t - s.progress_since_s > r.progress_timeout_s) return FlightAction::NoProgress;
  if (r.blocked_confirmations > 0 && s.blocked_streak >= r.blocked_confirmations)
    return s.final_leg && s.short_of_target_m <= r.blocked_visit_margin ? FlightAction::BlockedAtTarget
                                                                        : FlightAction::BlockedLeg;
  if (s.at_rest && s.t > s.trajectory_end_s + r.attempt_grace_s) return FlightAction::EndedShort;
  return FlightAction::Continue;
}

Progress updateProgress(const Progress& p, double remaining_m, double t) {
  if (remaining_m < p.best_m - kProgressStepM) return Progress{remaining_m, t};
  return p;
}

}  // namespace omnitopo::planner
