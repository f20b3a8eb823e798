// The explorer's phase machine and the decisions a frame makes, driven without a simulator (spec/planner.md
// EXPL-8, with the rules of EXPL-2, EXPL-3 and EXPL-4 they decide).

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/planner/explorer_phases.h"

using namespace omnitopo;
using namespace omnitopo::planner;

namespace {

const std::vector<Phase> kPhases{Phase::Start, Phase::Replan, Phase::Flying, Phase::BrakingToVisit, Phase::Finished};
const std::vector<Event> kEvents{Event::Started,     Event::Planned,       Event::NothingLeft,
                                 Event::Waited,      Event::SteppedAside,  Event::Visited,
                                 Event::StopToVisit, Event::TargetRemoved, Event::AttemptFailed};

// The machine as the spec states it, written out as a table of (phase, event) -> next phase.
std::optional<Phase> model(Phase p, Event e) {
  using P = Phase;
  using E = Event;
  if (p == P::Start) return e == E::Started ? std::optional(P::Replan) : std::nullopt;
  if (p == P::Replan) {
    if (e == E::Planned) return P::Flying;
    if (e == E::NothingLeft) return P::Finished;
    return std::nullopt;
  }
  if (p == P::Flying || p == P::BrakingToVisit) {
    if (e == E::Waited) return p;
    if (e == E::SteppedAside) return P::Flying;
    if (e == E::Visited || e == E::AttemptFailed) return P::Replan;
    if (p == P::Flying && e == E::StopToVisit) return P::BrakingToVisit;
    if (p == P::Flying && e == E::TargetRemoved) return P::Replan;
    return std::nullopt;
  }
  return std::nullopt;  // Finished: nothing happens any more
}

VisitRules genRules() {
  VisitRules r;
  r.reach_radius = *rc::gen::inRange(1, 60) / 100.0;
  r.corridor_half_width = *rc::gen::inRange(0, 40) / 100.0;
  r.visit_wait_frames = *rc::gen::inRange(0, 5);
  r.visit_clearance = *rc::gen::inRange(0, 80) / 100.0;
  return r;
}

VisitSituation genSituation() {
  VisitSituation s;
  s.distance_m = *rc::gen::inRange(0, 100) / 100.0;
  s.at_rest = *rc::gen::arbitrary<bool>();
  s.braking_to_visit = *rc::gen::arbitrary<bool>();
  s.nearest_m = *rc::gen::inRange(1, 100) / 100.0;  // as near as the rules care about: up to 1 m
  s.waits = *rc::gen::inRange(0, 6);
  s.stepped = *rc::gen::arbitrary<bool>();
  return s;
}

}  // namespace

// spec: EXPL-8
RC_GTEST_PROP(ExplorerPhases, transitionIsTheSpecsTable, ()) {
  // Random walks from Start: every allowed event leads where the table says, no other event is allowed, and the
  // walk ends only in Finished, which allows nothing.
  Phase p = Phase::Start;
  for (int k = 0; k < 60; ++k) {
    for (Event e : kEvents) RC_ASSERT(allowed(p, e) == model(p, e).has_value());
    std::vector<Event> possible;
    for (Event e : kEvents)
      if (allowed(p, e)) possible.push_back(e);
    if (possible.empty()) {
      RC_ASSERT(p == Phase::Finished);
      break;
    }
    const Event e = *rc::gen::elementOf(possible);
    const Phase next = transition(p, e);
    RC_ASSERT(next == *model(p, e));
    p = next;
  }
}

// spec: EXPL-8
TEST(ExplorerPhases, everyPhaseButFinishedHasAWayOnAndTheTargetEndsInReplan) {
  for (Phase p : kPhases) {
    bool any = false;
    for (Event e : kEvents) any = any || allowed(p, e);
    EXPECT_EQ(any, p != Phase::Finished) << phaseName(p);
  }
  // Whatever ends the target (visited, removed, given up) leads to a plan on the same frame.
  for (Phase p : {Phase::Flying, Phase::BrakingToVisit})
    for (Event e : {Event::Visited, Event::AttemptFailed}) EXPECT_EQ(transition(p, e), Phase::Replan);
  EXPECT_EQ(transition(Phase::Flying, Event::TargetRemoved), Phase::Replan);
  EXPECT_FALSE(allowed(Phase::BrakingToVisit, Event::StopToVisit));  // already braking: no second stop
}

// spec: EXPL-8 EXPL-4
RC_GTEST_PROP(ExplorerPhases, aVisitIsMadeOnlyAtRestAtTheVisitPointFromACleanOrLongAwaitedFrame, ()) {
  const VisitRules r = genRules();
  const VisitSituation s = genSituation();
  const bool seeks = seeksClearerPoint(s, r);
  const bool found = seeks && *rc::gen::arbitrary<bool>();
  const VisitAction a = decideVisit(s, r, found);
  const bool there = s.at_rest && (s.distance_m <= r.reach_radius || s.braking_to_visit);
  const bool clean = s.nearest_m >= r.corridor_half_width;
  RC_ASSERT((a == VisitAction::NotThere) == !there);
  if (a == VisitAction::Visit) RC_ASSERT(there && (clean || s.waits >= r.visit_wait_frames));
  if (a == VisitAction::Wait) RC_ASSERT(!clean && s.waits < r.visit_wait_frames);
  if (a == VisitAction::StepAside) RC_ASSERT(!s.stepped && s.nearest_m < r.visit_clearance);
  // A clearer point is sought once per target, only where a visit could be made.
  if (seeks) RC_ASSERT(there && !s.stepped && s.nearest_m < r.visit_clearance);
}

// spec: EXPL-8 EXPL-4
RC_GTEST_PROP(ExplorerPhases, atRestAtTheTargetTheVisitComesAfterAtMostTheWaitsAndOneStep, ()) {
  // Frames at the visit point, each with a random nearest return: the explorer's own bookkeeping (waits count,
  // a step marks the target stepped and, at its end, starts anew at the visit point) reaches Visit within
  // visit_wait_frames + 1 frames of each place, and steps at most once.
  const VisitRules r = genRules();
  VisitSituation s;
  s.at_rest = true;
  int steps = 0, frames = 0;
  for (; frames < 40; ++frames) {
    s.nearest_m = *rc::gen::inRange(1, 100) / 100.0;
    const bool found = seeksClearerPoint(s, r) && *rc::gen::arbitrary<bool>();
    const VisitAction a = decideVisit(s, r, found);
    if (a == VisitAction::Visit) break;
    if (a == VisitAction::Wait) ++s.waits;
    if (a == VisitAction::StepAside) {
      ++steps;
      s.stepped = true;
    }
  }
  RC_ASSERT(steps <= 1);
  RC_ASSERT(frames <= 2 * (r.visit_wait_frames + 1));
}

// spec: EXPL-8 EXPL-4
RC_GTEST_PROP(ExplorerPhases, theClearerPointStepsAwayFromASingleNearReturn, ()) {
  const int n = 180;
  const int j = *rc::gen::inRange(0, n);
  const double clearance = 0.5, near = *rc::gen::inRange(5, 49) / 100.0;
  std::vector<float> ranges(n, 5.0f);
  ranges[static_cast<std::size_t>(j)] = static_cast<float>(near);
  const Descriptor D = Descriptor::fromRanges(ranges, 5.0f).value();
  const Vec3 at(1.0, -2.0, 1.2);
  const std::optional<Vec3> p = clearerVisitPoint(D, at, clearance);
  RC_ASSERT(p.has_value());
  const double a = (j + 0.5) * 2.0 * std::numbers::pi / n;
  const Vec3 away(-std::cos(a), -std::sin(a), 0.0);
  RC_ASSERT(((*p - at) - (clearance - static_cast<double>(static_cast<float>(near))) * away).norm() < 1e-6);
  RC_ASSERT(p->z() == at.z());
  // The same return on the opposite side too: the pushes cancel, no point is clearer.
  ranges[static_cast<std::size_t>((j + n / 2) % n)] = static_cast<float>(near);
  RC_ASSERT(!clearerVisitPoint(Descriptor::fromRanges(ranges, 5.0f).value(), at, clearance).has_value());
  // Nothing nearer than the clearance: no step.
  RC_ASSERT(!clearerVisitPoint(D, at, near - 0.01).has_value());
}

// spec: EXPL-8 EXPL-2
RC_GTEST_PROP(ExplorerPhases, correctionActsOnlyAfterItsConfirmations, ()) {
  const int confirmations = *rc::gen::inRange(1, 5);
  const bool visits = *rc::gen::arbitrary<bool>();
  int streak = 0;
  for (int k = 0; k < 12; ++k) {
    const bool invalid = *rc::gen::arbitrary<bool>();
    streak = invalid ? streak + 1 : 0;
    const CorrectionAction a = decideCorrection(streak, confirmations, visits);
    if (streak < confirmations) {
      RC_ASSERT(a == CorrectionAction::Keep);
    } else {
      RC_ASSERT(a == (visits ? CorrectionAction::StopToVisit : CorrectionAction::Remove));
      break;
    }
  }
  // Judged only on the final leg, near enough, and not while braking to visit the target anyway.
  const bool final_leg = *rc::gen::arbitrary<bool>(), braking = *rc::gen::arbitrary<bool>();
  const double dist = *rc::gen::inRange(0, 800) / 100.0, range = *rc::gen::inRange(0, 800) / 100.0;
  RC_ASSERT(checksTarget(final_leg, dist, range, braking) == (final_leg && dist < range && !braking));
}

// spec: EXPL-8 EXPL-3
RC_GTEST_PROP(ExplorerPhases, anAttemptFailsOnlyForItsStatedReasons, ()) {
  FlightRules r;
  r.progress_timeout_s = *rc::gen::inRange(1, 10);
  r.blocked_confirmations = *rc::gen::inRange(0, 4);
  r.blocked_visit_margin = *rc::gen::inRange(0, 100) / 100.0;
  r.attempt_grace_s = *rc::gen::inRange(0, 5);
  FlightSituation s;
  s.t = *rc::gen::inRange(0, 3000) / 100.0;
  s.progress_since_s = s.t - *rc::gen::inRange(0, 1200) / 100.0;
  s.at_rest = *rc::gen::arbitrary<bool>();
  s.trajectory_end_s = s.t - *rc::gen::inRange(-500, 800) / 100.0;
  s.blocked_streak = *rc::gen::inRange(0, 5);
  s.final_leg = *rc::gen::arbitrary<bool>();
  s.short_of_target_m = *rc::gen::inRange(-50, 300) / 100.0;
  const FlightAction a = decideFlight(s, r);
  const bool stalled = s.t - s.progress_since_s > r.progress_timeout_s;
  const bool blocked = r.blocked_confirmations > 0 && s.blocked_streak >= r.blocked_confirmations;
  const bool ended = s.at_rest && s.t > s.trajectory_end_s + r.attempt_grace_s;
  // No progress comes first; then a confirmed block; a trajectory that ended short last.
  RC_ASSERT((a == FlightAction::NoProgress) == stalled);
  if (!stalled) RC_ASSERT((a == FlightAction::BlockedAtTarget || a == FlightAction::BlockedLeg) == blocked);
  if (!stalled && !blocked) RC_ASSERT((a == FlightAction::EndedShort) == ended);
  // A block at the target on the final leg is a visit, never a failed attempt; a block elsewhere never is.
  if (a == FlightAction::BlockedAtTarget) RC_ASSERT(s.final_leg && s.short_of_target_m <= r.blocked_visit_margin);
  if (a == FlightAction::BlockedLeg) RC_ASSERT(!(s.final_leg && s.short_of_target_m <= r.blocked_visit_margin));
}

// spec: EXPL-8 EXPL-3
RC_GTEST_PROP(ExplorerPhases, progressIsALeastDistanceAndWhenItWasReached, ()) {
  Progress p{*rc::gen::inRange(0, 5000) / 100.0, 0.0};
  double least = p.best_m;
  for (int k = 1; k <= 30; ++k) {
    const double remaining = *rc::gen::inRange(0, 5000) / 100.0;
    const Progress q = updateProgress(p, remaining, 0.1 * k);
    RC_ASSERT(q.best_m <= p.best_m);
    RC_ASSERT((q.since_s == 0.1 * k) == (remaining < p.best_m - kProgressStepM));
    if (q.since_s == 0.1 * k) RC_ASSERT(q.best_m == remaining);
    least = std::min(least, remaining);
    RC_ASSERT(q.best_m <= least + kProgressStepM + 1e-9);  // the step is strict: rounding of least + step
    p = q;
  }
}
