// Completion on evidence (spec/core.md OPEN-1 .. OPEN-4): the probes of every open border, which of them no other
// waypoint saw, and reopen()'s frontiers for them, against a reference written from the spec's words.

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/core/openings.h"
#include "omnitopo/core/topo_graph.h"
#include "property_tests/core/generators.h"
#include "property_tests/core/synthetic_scene.h"

using namespace omnitopo;
using namespace omnitopo::testing;

namespace {

struct RefProbe {
  Vec3 p;
  int group;
};

// OPEN-1 as written: empty sectors at d_max + margin (a group per empty run, split every max_interval_deg),
// one probe per depth jump a quarter sector into the nearer side, near + margin out.
std::vector<RefProbe> referenceProbes(const Vec3& P, const Descriptor& D, const OpeningConfig& oc,
                                      double max_interval_deg) {
  const int n = D.size();
  const double th = 2.0 * std::numbers::pi / n;
  const auto at = [&](double b, double r) { return Vec3(P.x() + r * std::cos(b), P.y() + r * std::sin(b), P.z()); };
  std::vector<RefProbe> out;
  int group = 0;
  const int split = std::max(1, static_cast<int>(std::floor(max_interval_deg * n / 360.0 + 1e-9)));
  // Runs of empty sectors; one with returns at both ends is an opening when its chord at the nearer of them,
  // 2 r sin(min(width / 2, 90°)), is at least 2 x clearance.
  std::vector<bool> in_run(n, false);
  for (int j = 0; j < n; ++j) {
    if (!D.isEmptySector(j) || in_run[j]) continue;
    int first = j;
    int guard = 0;
    while (D.isEmptySector((first - 1 + n) % n) && guard++ < n) first = (first - 1 + n) % n;
    int len = 0;
    while (len < n && D.isEmptySector((first + len) % n)) in_run[(first + len++) % n] = true;
    if (len < n) {
      const double r = std::min(D[(first - 1 + n) % n], D[(first + len) % n]);
      if (2.0 * r * std::sin(std::min(0.5 * len * th, 0.5 * std::numbers::pi)) < 2.0 * oc.clearance) continue;
    } else {
      first = 0;
    }
    for (int k = 0; k < len; ++k) {
      if (k > 0 && k % split == 0) ++group;
      out.push_back({at((first + k + 0.5) * th, D.dMax() + oc.margin), group});
    }
    ++group;
  }
  for (int j = 0; j < n; ++j) {
    const int k = (j + 1) % n;
    if (!(std::abs(D[j] - D[k]) > oc.min_jump)) continue;
    const double near = std::min(D[j], D[k]), far = std::min<double>(std::max(D[j], D[k]), D.dMax());
    if (near + oc.margin > far - oc.margin) continue;
    const double b = (j + 1) * th + (D[j] < D[k] ? -0.25 : 0.25) * th;
    out.push_back({at(b, near + oc.margin), group++});
  }
  return out;
}

// OPEN-2 as written, for one other waypoint.
bool referenceSeen(const Vec3& P, const Descriptor& D, const Vec3& p, double shell, double height) {
  const double dx = p.x() - P.x(), dy = p.y() - P.y(), rho = std::hypot(dx, dy);
  if (rho >= D.dMax() || !(std::abs(p.z() - P.z()) < 0.5 * height)) return false;
  if (rho == 0.0) return true;
  double a = std::atan2(dy, dx);
  if (a < 0) a += 2.0 * std::numbers::pi;
  int s = static_cast<int>(std::floor(a / (2.0 * std::numbers::pi / D.size())));
  if (s >= D.size()) s = 0;
  const double d = D[s];
  return rho < d || (d < D.dMax() && rho <= d + shell);
}

bool samePlace(const Vec3& a, const Vec3& b) { return (a - b).norm() < 1e-9; }

GraphConfig smallConfig() {
  GraphConfig cfg;
  cfg.descriptor.sector_deg = 10.0;  // 36 sectors: runs, wraps and jumps are common
  return cfg;
}

}  // namespace

// spec: OPEN-1 OPEN-2
RC_GTEST_PROP(Openings, aLoneWaypointsProbesAreItsOpenBordersAllUnseen, ()) {
  const GraphConfig cfg = smallConfig();
  const Descriptor D = *genDescriptor(cfg.descriptor.sectorCount(), static_cast<float>(cfg.descriptor.d_max));
  const Vec3 P(*rc::gen::inRange(-20, 20) * 0.25, *rc::gen::inRange(-20, 20) * 0.25, 1.0);
  TopoGraph g = TopoGraph::create(cfg).value();
  RC_ASSERT(g.addStart(P, D).ok());
  const std::vector<Probe> got = unseenOpenings(g, cfg.openings);
  const std::vector<RefProbe> want =
      referenceProbes(P, g.find(g.start())->descriptor.unpack(), cfg.openings, cfg.frontier.max_interval_deg);
  RC_ASSERT(got.size() == want.size());
  // The same places, and the same partition into groups.
  std::vector<int> got_group;
  for (const RefProbe& r : want) {
    const auto it = std::find_if(got.begin(), got.end(), [&](const Probe& p) { return samePlace(p.position_W, r.p); });
    RC_ASSERT(it != got.end());
    RC_ASSERT(it->waypoint == g.start());
    got_group.push_back(it->group);
  }
  for (std::size_t i = 0; i < want.size(); ++i)
    for (std::size_t k = 0; k < i; ++k) RC_ASSERT((want[i].group == want[k].group) == (got_group[i] == got_group[k]));
}

// spec: OPEN-2
RC_GTEST_PROP(Openings, aProbeIsListedExactlyWhenNoOtherWaypointSawItAndItIsInBounds, ()) {
  GraphConfig cfg = smallConfig();
  cfg.openings.shell = *rc::gen::inRange(0, 4) * 0.1;
  cfg.openings.depth = *rc::gen::inRange(0, 4) * 0.5;
  if (*rc::gen::arbitrary<bool>()) cfg.bounds = Box{Vec3(-6, -6, 0), Vec3(*rc::gen::inRange(0, 8), 6, 3)};
  const int n = cfg.descriptor.sectorCount();
  const float d_max = static_cast<float>(cfg.descriptor.d_max);
  const Vec3 A(0, 0, 1);
  const Vec3 B(*rc::gen::inRange(-24, 24) * 0.25, *rc::gen::inRange(-24, 24) * 0.25, 1.0);
  TopoGraph g = TopoGraph::create(cfg).value();
  RC_ASSERT(g.addStart(A, *genDescriptor(n, d_max)).ok());
  const NodeId f = g.addFrontier(B, g.start()).value();
  RC_ASSERT(g.visit(f, B, *genDescriptor(n, d_max)).ok());
  const Descriptor DA = g.find(g.start())->descriptor.unpack(), DB = g.find(f)->descriptor.unpack();
  const double h = cfg.descriptor.height;
  std::vector<std::pair<NodeId, Vec3>> want;
  const auto unseen = [&](const Vec3& from, const Vec3& p, const Vec3& other, const Descriptor& Do) {
    const Vec3 dir = Vec3(p.x() - from.x(), p.y() - from.y(), 0.0).normalized();
    const Vec3 deep = p + cfg.openings.depth * dir;
    return (!cfg.bounds || cfg.bounds->contains(p)) && !referenceSeen(other, Do, p, cfg.openings.shell, h) &&
           !referenceSeen(other, Do, deep, cfg.openings.shell, h);
  };
  for (const RefProbe& r : referenceProbes(A, DA, cfg.openings, cfg.frontier.max_interval_deg))
    if (unseen(A, r.p, B, DB)) want.push_back({g.start(), r.p});
  for (const RefProbe& r : referenceProbes(B, DB, cfg.openings, cfg.frontier.max_interval_deg))
    if (unseen(B, r.p, A, DA)) want.push_back({f, r.p});
  const std::vector<Probe> got = unseenOpenings(g, cfg.openings);
  RC_ASSERT(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    RC_ASSERT(got[i].waypoint == want[i].first);
    RC_ASSERT(std::any_of(want.begin(), want.end(), [&](const auto& w) {
      return w.first == got[i].waypoint && samePlace(w.second, got[i].position_W);
    }));
  }
}

// spec: OPEN-3
RC_GTEST_PROP(Openings, reopenOffersEachOpeningOnceSoThatARunOfCallsEnds, ()) {
  GraphConfig cfg = smallConfig();
  const int n = cfg.descriptor.sectorCount();
  const float d_max = static_cast<float>(cfg.descriptor.d_max);
  TopoGraph g = TopoGraph::create(cfg).value();
  RC_ASSERT(g.addStart(Vec3(0, 0, 1), *genDescriptor(n, d_max)).ok());
  const int visits = *rc::gen::inRange(0, 4);
  for (int k = 0; k < visits && g.frontierCount() > 0; ++k) {
    const NodeId f = *rc::gen::elementOf(g.frontierIds());
    RC_ASSERT(g.visit(f, g.find(f)->position_W, *genDescriptor(n, d_max)).ok());
  }
  for (NodeId f : g.frontierIds()) RC_ASSERT(g.removeFrontier(f).ok());  // as if each was visited or given up
  const std::vector<Probe> unseen = unseenOpenings(g, cfg.openings);
  std::set<std::pair<std::uint32_t, int>> groups;
  for (const Probe& p : unseen) groups.insert({p.waypoint.value, p.group});
  const std::vector<Vec3> removed = g.removedPositions();
  const ReopenReport r = g.reopen().value();
  g.checkInvariants();
  RC_ASSERT(r.openings == groups.size());
  RC_ASSERT(r.openings == r.added.size() + r.dropped_placement + r.dropped_spacing + r.dropped_tried);
  for (std::size_t i = 0; i < r.added.size(); ++i) {
    const Node* a = g.find(r.added[i]);
    RC_ASSERT(a != nullptr && a->type == NodeType::Frontier);
    const Node* w = g.find(a->parent);
    RC_ASSERT(w->type == NodeType::Waypoint);
    // In the waypoint's free space, with the opening clearance, never where a frontier was given up, and
    // spaced from the others.
    RC_ASSERT((a->position_W - w->position_W).head<2>().norm() < cfg.descriptor.d_max);
    const Descriptor Dw = w->descriptor.unpack();
    const Eigen::Vector2d off = (a->position_W - w->position_W).head<2>();
    RC_ASSERT(obstacleClearance(Dw, g.geometry(), off.x(), off.y()) >= cfg.openings.clearance);
    for (const Vec3& q : removed) RC_ASSERT((q - a->position_W).norm() >= cfg.min_node_spacing);
    for (std::size_t k = 0; k < i; ++k)
      RC_ASSERT((g.find(r.added[k])->position_W - a->position_W).norm() >= cfg.min_node_spacing);
  }
  // Each frontier "visited" from where its waypoint stands, seeing what it saw (the vehicle stopped short): the
  // openings stay unseen and their places are the same, offered already. A call may still add a place its spacing
  // kept out before, but never one offered before, so the rounds end: within one per place there is to offer.
  std::size_t rounds = 0;
  for (ReopenReport last = r; !last.added.empty(); ++rounds) {
    RC_ASSERT(rounds <= r.openings);
    for (NodeId f : last.added) {
      const Node* w = g.find(g.find(f)->parent);
      const Vec3 at = w->position_W;
      const Descriptor same = w->descriptor.unpack();
      RC_ASSERT(g.visit(f, at, same).ok());
    }
    last = g.reopen().value();
    RC_ASSERT(last.openings >= r.openings);
  }
}

// spec: OPEN-3
TEST(Openings, aRoomSeenThroughItsDoorGetsAFrontierTheCandidateRulesDrop) {
  // A corridor along y in [0, 1.4] with a 0.8 m door (x 3.1 - 3.9) in its 0.6 m thick north wall to a 3 x 1.5 m
  // room, seen at an angle from (2.5, 0.5): the part of the room behind the door's east jamb is not seen.
  Scene s;
  s.rects = {{-1, -0.2, 10, 0.0},  {-1, 1.4, 3.1, 2.0},  {3.9, 1.4, 10, 2.0}, {2.0, 3.5, 5.0, 3.7},
             {1.8, 2.0, 2.0, 3.7}, {5.0, 2.0, 5.2, 3.7}, {-1, 0, -0.8, 1.4}};
  GraphConfig cfg;
  cfg.bounds = Box{Vec3(-0.8, 0.0, 0.0), Vec3(10, 3.5, 2.0)};
  TopoGraph g = TopoGraph::create(cfg).value();
  const Vec3 P(2.5, 0.5, 1.0);
  ASSERT_TRUE(g.addStart(P, s.descriptorAt(P.x(), P.y(), cfg.descriptor)).ok());
  for (NodeId f : g.frontierIds()) ASSERT_TRUE(g.removeFrontier(f).ok());
  const std::vector<Probe> unseen = unseenOpenings(g, cfg.openings);
  const bool room_probe = std::any_of(unseen.begin(), unseen.end(), [](const Probe& p) {
    return p.position_W.y() > 2.0 && p.position_W.x() > 2.0 && p.position_W.x() < 5.0;
  });
  EXPECT_TRUE(room_probe);
  const ReopenReport r = g.reopen().value();
  ASSERT_FALSE(r.added.empty());
  // One of them stands where the room shows: in its door or inside it, in free space.
  std::string where;
  const bool at_door = std::any_of(r.added.begin(), r.added.end(), [&](NodeId id) {
    const Vec3& p = g.find(id)->position_W;
    where += " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ")";
    return p.x() > 2.0 && p.x() < 5.0 && p.y() > 1.4 && !s.occupied(p.x(), p.y());
  });
  EXPECT_TRUE(at_door) << "frontiers at" << where;
}

// spec: OPEN-4
TEST(Openings, aBadConfigNamesItsField) {
  const auto where = [](OpeningConfig c) { return c.validate().error().where; };
  OpeningConfig c;
  EXPECT_TRUE(c.validate().ok());
  c = {};
  c.margin = 0.0;
  EXPECT_EQ(where(c), "graph.openings.margin");
  c = {};
  c.margin = std::nan("");
  EXPECT_EQ(where(c), "graph.openings.margin");
  c = {};
  c.shell = -0.1;
  EXPECT_EQ(where(c), "graph.openings.shell");
  c = {};
  c.shell = c.margin;  // a view from the same place would see its own shadow
  EXPECT_EQ(where(c), "graph.openings.shell");
  c = {};
  c.clearance = 11.0;
  EXPECT_EQ(where(c), "graph.openings.clearance");
  c = {};
  c.depth = 20.0;
  EXPECT_EQ(where(c), "graph.openings.depth");
  c = {};
  c.aim_beyond = -1.0;
  EXPECT_EQ(where(c), "graph.openings.aim_beyond");
  c = {};
  c.min_jump = 0.5;  // below 2 x margin
  EXPECT_EQ(where(c), "graph.openings.min_jump");
  GraphConfig g;
  g.openings.margin = -1.0;
  EXPECT_EQ(g.validate().error().where, "graph.openings.margin");
}
