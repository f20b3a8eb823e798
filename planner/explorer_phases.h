#pragma once
// The explorer as a state machine (spec/planner.md EXPL-8): its phases, the one transition function between them,
// and the decisions a frame makes, each a pure function of what the frame and the explorer's counters show, so
// that properties can drive them without a simulator. Explorer::step (planner/explorer.cpp) gathers the inputs,
// asks these functions, acts on their answers and reports each answer as an Event to transition().

#include <optional>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/frame.h"

namespace omnitopo::planner {

/// Where the explorer is between two frames.
enum class Phase {
  Start,           ///< no frame yet: the first one makes the start node
  Replan,          ///< no target (none yet, or just visited, removed or given up): this frame chooses one
  Flying,          ///< flying the plan to the target frontier (or to the point its visit was moved to)
  BrakingToVisit,  ///< braking: the target is visited wherever the vehicle comes to rest
  Finished,        ///< no frontier left: holding still
};

/// What a frame did, in the order it happened.
enum class Event {
  Started,        ///< the start node was made (Start → Replan)
  Planned,        ///< a target and a path to it were chosen (Replan → Flying)
  NothingLeft,    ///< no frontier is left (Replan → Finished)
  Waited,         ///< at the target, the frame was not clean enough to visit from (phase unchanged)
  SteppedAside,   ///< the visit was moved away from near returns, once per target (→ Flying)
  Visited,        ///< the target became a waypoint (→ Replan)
  StopToVisit,    ///< node correction, or a block at the target: brake and visit at rest (Flying → BrakingToVisit)
  TargetRemoved,  ///< node correction removed the target (Flying → Replan)
  AttemptFailed,  ///< no progress, a block on the way, or the trajectory ended short of the target (→ Replan)
};

/// Whether `event` can happen in `phase`.
bool allowed(Phase phase, Event event);
/// The phase after `event`; precondition: allowed(phase, event) (EXPL-8).
Phase transition(Phase phase, Event event);
/// "start", "replan", "flying", "braking_to_visit", "finished".
const char* phaseName(Phase phase);

/// What a frame near the target shows (EXPL-4).
struct VisitSituation {
  double distance_m = 0.0;        ///< horizontal distance from the vehicle to where the visit is made, metres
  bool at_rest = false;           ///< the commanded trajectory is at rest now
  bool braking_to_visit = false;  ///< Phase::BrakingToVisit: the visit is made wherever the vehicle rests
  double nearest_m = 0.0;         ///< the frame's least descriptor range, metres
  int waits = 0;                  ///< frames already waited at this target
  bool stepped = false;           ///< this target's visit was moved already
};

/// The rules of a visit (ExplorerConfig's reach_radius, visit_wait_frames, visit_clearance, and the graph's sight
/// corridor half-width).
struct VisitRules {
  double reach_radius = 0.3;          ///< metres
  double corridor_half_width = 0.25;  ///< metres
  int visit_wait_frames = 3;          ///< frames waited at most for one without a return inside corridor_half_width
  double visit_clearance = 0.5;       ///< metres (0: never step aside)
};

/// What a frame does about the visit.
enum class VisitAction {
  NotThere,   ///< not at rest where the visit is made: fly on
  Wait,       ///< a return inside the sight corridor: wait for a cleaner frame
  StepAside,  ///< returns nearer than visit_clearance: move the visit away from them
  Visit,      ///< visit from this frame
};

/// At rest, and within reach_radius of the visit point or braking to visit.
bool atVisitPoint(const VisitSituation& s, const VisitRules& r);
/// Whether a clearer visit point should be sought: at the visit point, once per target, from a frame a visit
/// could be made from (clean, or waited enough), with a return nearer than visit_clearance.
bool seeksClearerPoint(const VisitSituation& s, const VisitRules& r);
/// The action; clearer_found: seeksClearerPoint held and clearerVisitPoint (moved where the motion can rest, in
/// the flight bounds) gave a point.
VisitAction decideVisit(const VisitSituation& s, const VisitRules& r, bool clearer_found);
/// Where the visit from `position` with descriptor D should be made instead: away from the sectors nearer than
/// clearance (their shortfalls summed as vectors pointing away from them), by the shortfall of the nearest, at
/// the same height; nullopt when no sector is nearer or the sum vanishes (returns on opposite sides).
std::optional<Vec3> clearerVisitPoint(const Descriptor& D, const Vec3& position, double clearance);

/// Whether node correction judges the target on this frame (EXPL-2): on the final leg, nearer than
/// correction_range, and not braking to visit it already.
bool checksTarget(bool final_leg, double distance_m, double correction_range, bool braking_to_visit);

/// What node correction does after a verdict.
enum class CorrectionAction { Keep, StopToVisit, Remove };
/// invalid_streak: consecutive Invalid verdicts, this frame's included. Acts after `confirmations` of them: brakes to
/// visit (correction_visits) or removes the target.
CorrectionAction decideCorrection(int invalid_streak, int confirmations, bool correction_visits);

/// How the flight to the target goes on this frame (EXPL-3).
struct FlightSituation {
  double t = 0.0;                  ///< the frame's time, seconds
  double progress_since_s = 0.0;   ///< when the remaining path last shrank by more than progress_step_m
  bool at_rest = false;            ///< the commanded trajectory was at rest at the frame's time
  double trajectory_end_s = 0.0;   ///< when the commanded trajectory ends
  int blocked_streak = 0;          ///< consecutive frames the way ahead was found blocked, this one included
  bool final_leg = false;          ///< the vehicle flies the leg to the target itself
  double short_of_target_m = 0.0;  ///< when blocked: distance to the target less the corridor's clear length
};

/// The rules of an attempt (ExplorerConfig).
struct FlightRules {
  double progress_timeout_s = 6.0;    ///< no progress for this long fails the attempt, seconds
  int blocked_confirmations = 2;      ///< 0: no blocked check
  double blocked_visit_margin = 0.5;  ///< a block this near the target on the final leg is visited, metres
  double attempt_grace_s = 3.0;       ///< a trajectory that ended this long ago without the visit fails, seconds
};

/// What the flight does.
enum class FlightAction {
  Continue,         ///< fly on (the optimised motion refines its plan against this frame)
  NoProgress,       ///< no nearer for progress_timeout_s: the attempt failed
  BlockedAtTarget,  ///< blocked within blocked_visit_margin of the target on the final leg: brake and visit there
  BlockedLeg,       ///< blocked on the way: the leg is avoided from now on and the attempt failed
  EndedShort,       ///< the trajectory ended attempt_grace_s ago without the visit: the attempt failed
};

/// In this order: no progress, a confirmed block (at the target or on the way), a trajectory that ended short.
FlightAction decideFlight(const FlightSituation& s, const FlightRules& r);

/// The least remaining path length since the target was chosen and when it was reached.
struct Progress {
  double best_m = 0.0;   ///< the least remaining path length so far, metres
  double since_s = 0.0;  ///< when it was reached, seconds
};
/// Metres the remaining path must shrink by to count as progress.
inline constexpr double kProgressStepM = 0.05;
/// p with a new best when remaining_m fell below p.best_m by more than kProgressStepM at time t.
Progress updateProgress(const Progress& p, double remaining_m, double t);

}  // namespace omnitopo::planner
