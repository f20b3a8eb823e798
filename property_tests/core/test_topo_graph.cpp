// Topological graph properties (spec/core.md GRAPH-*): a stateful test against a simple model, growth on a
// synthetic scene with every post-condition checked, and bad input that leaves the graph unchanged.

#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <rapidcheck/state.h>

#include "omnitopo/core/topo_graph.h"
#include "property_tests/core/generators.h"
#include "property_tests/core/synthetic_scene.h"

using namespace omnitopo;
using namespace omnitopo::testing;

namespace {

// A descriptor that sees an obstacle 0.01 m away all round: no candidate, and no line of sight to any node at a
// distance (positions lie on a 0.05 m lattice, so a distinct one is at least 0.05 m away). A node at the very same
// place is still seen (a zero-length sight line is clear, VIS rule), so a visit joins exactly the nodes sitting where
// it lands. It makes visits predictable for the model.
Descriptor blindDescriptor(const GraphConfig& cfg) {
  return Descriptor::fromRanges(std::vector<float>(static_cast<std::size_t>(cfg.descriptor.sectorCount()), 0.01f),
                                static_cast<float>(cfg.descriptor.d_max))
      .value();
}

rc::Gen<Vec3> genPosition() {
  return rc::gen::apply([](int x, int y) { return Vec3(x * 0.25, y * 0.25, 1.0); }, rc::gen::inRange(-40, 40),
                        rc::gen::inRange(-40, 40));
}

struct Model {
  struct N {
    NodeType type;
    Vec3 position;
    bool alive;
  };
  std::vector<N> nodes;
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  bool started = false;

  std::vector<std::uint32_t> live(std::optional<NodeType> type = std::nullopt) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].alive && (!type || nodes[i].type == *type)) out.push_back(i);
    return out;
  }
  void join(std::uint32_t a, std::uint32_t b) { edges.insert({std::min(a, b), std::max(a, b)}); }
  // RC_PRE and RC_ASSERT capture `a && b` as an expression and evaluate both sides, so a bounds check must not be
  // written as the left operand of && inside them: it is one function here.
  bool alive(std::uint32_t i) const { return i < nodes.size() && nodes[i].alive; }
  bool alive(std::uint32_t i, NodeType type) const { return alive(i) && nodes[i].type == type; }
};

struct Sut {
  TopoGraph graph = TopoGraph::create(GraphConfig{}).value();
  std::uint64_t revision = graph.revision();
  std::size_t bytes = graph.bytes();
};

// GRAPH-10: every successful mutation advances revision() and a refused one leaves it; bytes() changes only with
// it (the explorer recomputes its memory figure only then).
void checkRevision(Sut& s, bool changed) {
  if (changed) {
    RC_ASSERT(s.graph.revision() > s.revision);
  } else {
    RC_ASSERT(s.graph.revision() == s.revision);
    RC_ASSERT(s.graph.bytes() == s.bytes);
  }
  s.revision = s.graph.revision();
  s.bytes = s.graph.bytes();
}

void compare(const Model& m, const TopoGraph& g) {
  g.checkInvariants();
  RC_ASSERT(g.idCount() == m.nodes.size());
  std::size_t w = 0, f = 0;
  for (std::uint32_t i = 0; i < m.nodes.size(); ++i) {
    const Node* n = g.find(NodeId{i});
    RC_ASSERT((n != nullptr) == m.nodes[i].alive);
    if (!n) continue;
    RC_ASSERT(n->type == m.nodes[i].type);
    RC_ASSERT(n->position_W == m.nodes[i].position);
    (n->type == NodeType::Waypoint ? w : f)++;
    std::vector<NodeId> frontier_neighbours;
    for (const Edge& e : n->adjacent) {
      RC_ASSERT(m.edges.count({std::min(i, e.to.value), std::max(i, e.to.value)}) == 1);
      // GRAPH-2: the cost follows the model's positions, however visits have moved them, from either end.
      RC_ASSERT(g.edgeCost(n->id, e.to) == (m.nodes[i].position - m.nodes[e.to.value].position).norm());
      RC_ASSERT(g.edgeCost(e.to, n->id) == g.edgeCost(n->id, e.to));
      if (m.nodes[e.to.value].type == NodeType::Frontier) frontier_neighbours.push_back(e.to);
    }
    RC_ASSERT(g.frontierNeighbours(n->id) == frontier_neighbours);  // GRAPH-3
  }
  RC_ASSERT(g.edgeCount() == m.edges.size());
  RC_ASSERT(g.waypointCount() == w);
  RC_ASSERT(g.frontierCount() == f);
}

using Cmd = rc::state::Command<Model, Sut>;

struct AddStart : Cmd {
  Vec3 p = *genPosition();
  void checkPreconditions(const Model& m) const override { RC_PRE(!m.started); }
  void apply(Model& m) const override {
    m.nodes.push_back({NodeType::Waypoint, p, true});
    m.started = true;
  }
  void run(const Model& m, Sut& s) const override {
    const auto r = s.graph.addStart(p, blindDescriptor(s.graph.config()));
    checkRevision(s, r.ok());
    RC_ASSERT(r.ok());
    RC_ASSERT(r.value().waypoint == NodeId{0});
    Model next = m;
    apply(next);
    compare(next, s.graph);
  }
  void show(std::ostream& os) const override { os << "AddStart(" << p.transpose() << ")"; }
};

struct AddFrontier : Cmd {
  std::uint32_t parent;
  Vec3 p = *genPosition();
  explicit AddFrontier(const Model& m) {
    const auto w = m.live(NodeType::Waypoint);
    RC_PRE(!w.empty());
    parent = *rc::gen::elementOf(w);
  }
  void checkPreconditions(const Model& m) const override { RC_PRE(m.alive(parent, NodeType::Waypoint)); }
  void apply(Model& m) const override {
    m.nodes.push_back({NodeType::Frontier, p, true});
    m.join(parent, static_cast<std::uint32_t>(m.nodes.size() - 1));
  }
  void run(const Model& m, Sut& s) const override {
    const auto r = s.graph.addFrontier(p, NodeId{parent});
    checkRevision(s, r.ok());
    RC_ASSERT(r.ok());
    RC_ASSERT(r.value() == NodeId{static_cast<std::uint32_t>(m.nodes.size())});
    Model next = m;
    apply(next);
    compare(next, s.graph);
  }
  void show(std::ostream& os) const override { os << "AddFrontier(" << parent << ", " << p.transpose() << ")"; }
};

struct Connect : Cmd {
  std::uint32_t a = 0, b = 0;
  explicit Connect(const Model& m) {
    const auto l = m.live();
    RC_PRE(l.size() >= 2);
    a = *rc::gen::elementOf(l);
    b = *rc::gen::elementOf(l);
  }
  bool valid(const Model& m) const { return a != b && m.edges.count({std::min(a, b), std::max(a, b)}) == 0; }
  void checkPreconditions(const Model& m) const override {
    RC_PRE(m.alive(a));
    RC_PRE(m.alive(b));
  }
  void apply(Model& m) const override {
    if (valid(m)) m.join(a, b);
  }
  void run(const Model& m, Sut& s) const override {
    const TopoGraph before = s.graph;
    const Status r = s.graph.connect(NodeId{a}, NodeId{b});
    checkRevision(s, r.ok());
    RC_ASSERT(r.ok() == valid(m));
    if (!r.ok()) RC_ASSERT(s.graph == before);  // GRAPH-10
    Model next = m;
    apply(next);
    compare(next, s.graph);
  }
  void show(std::ostream& os) const override { os << "Connect(" << a << ", " << b << ")"; }
};

struct Remove : Cmd {
  std::uint32_t id = 0;
  explicit Remove(const Model& m) {
    const auto l = m.live();
    RC_PRE(!l.empty());
    id = *rc::gen::elementOf(l);
  }
  void checkPreconditions(const Model& m) const override { RC_PRE(m.alive(id)); }
  void apply(Model& m) const override {
    if (m.nodes[id].type != NodeType::Frontier) return;
    m.nodes[id].alive = false;
    std::erase_if(m.edges, [&](const auto& e) { return e.first == id || e.second == id; });
  }
  void run(const Model& m, Sut& s) const override {
    const TopoGraph before = s.graph;
    const Status r = s.graph.removeFrontier(NodeId{id});
    checkRevision(s, r.ok());
    RC_ASSERT(r.ok() == (m.nodes[id].type == NodeType::Frontier));
    if (!r.ok()) RC_ASSERT(s.graph == before);  // GRAPH-10: removing a waypoint is refused, nothing changes
    Model next = m;
    apply(next);
    compare(next, s.graph);
    if (r.ok()) RC_ASSERT(!s.graph.removeFrontier(NodeId{id}).ok());  // GRAPH-6: gone for good
    checkRevision(s, false);
    RC_ASSERT(s.graph.removedPositions().size() == s.graph.removedCount());
  }
  void show(std::ostream& os) const override { os << "Remove(" << id << ")"; }
};

struct Visit : Cmd {
  std::uint32_t id = 0;
  Vec3 p;
  explicit Visit(const Model& m) {
    const auto l = m.live();
    RC_PRE(!l.empty());
    id = *rc::gen::elementOf(l);
    p = m.nodes[id].position + Vec3(*rc::gen::inRange(-3, 4) * 0.1, *rc::gen::inRange(-3, 4) * 0.1, 0.0);
  }
  void checkPreconditions(const Model& m) const override { RC_PRE(m.alive(id)); }
  void apply(Model& m) const override {
    if (m.nodes[id].type != NodeType::Frontier) return;
    m.nodes[id].type = NodeType::Waypoint;
    m.nodes[id].position = p;
    for (std::uint32_t j : m.live())
      if (j != id && m.nodes[j].position == p) m.join(id, j);
  }
  void run(const Model& m, Sut& s) const override {
    const TopoGraph before = s.graph;
    const auto r = s.graph.visit(NodeId{id}, p, blindDescriptor(s.graph.config()));
    checkRevision(s, r.ok());
    RC_ASSERT(r.ok() == (m.nodes[id].type == NodeType::Frontier));
    if (!r.ok()) RC_ASSERT(s.graph == before);  // GRAPH-10: visiting a waypoint is refused
    Model next = m;
    apply(next);
    compare(next, s.graph);
  }
  void show(std::ostream& os) const override { os << "Visit(" << id << ", " << p.transpose() << ")"; }
};

struct BadInput : Cmd {
  int kind = *rc::gen::inRange(0, 6);
  void apply(Model&) const override {}
  void run(const Model& m, Sut& s) const override {
    const TopoGraph before = s.graph;
    const auto f = m.live(NodeType::Frontier);
    const NodeId target = f.empty() ? NodeId{999999} : NodeId{f.front()};
    const Descriptor wrong_size = Descriptor::fromRanges(std::vector<float>(7, 1.0f), 5.0f).value();
    const Descriptor wrong_dmax = Descriptor::fromRanges(std::vector<float>(180, 1.0f), 4.0f).value();
    bool failed = false;
    switch (kind) {
      case 0: failed = !s.graph.visit(NodeId{999999}, Vec3::Zero(), blindDescriptor(s.graph.config())).ok(); break;
      case 1: failed = !s.graph.visit(target, Vec3::Zero(), wrong_size).ok(); break;
      case 2: failed = !s.graph.visit(target, Vec3(std::nan(""), 0, 0), blindDescriptor(s.graph.config())).ok(); break;
      case 3: failed = !s.graph.visit(target, Vec3::Zero(), wrong_dmax).ok(); break;
      case 4: failed = !s.graph.addFrontier(Vec3::Zero(), NodeId{999999}).ok(); break;
      case 5: failed = !s.graph.addStart(Vec3::Zero(), wrong_size).ok(); break;
    }
    RC_ASSERT(failed);
    RC_ASSERT(s.graph == before);
    checkRevision(s, false);
    compare(m, s.graph);
  }
  void show(std::ostream& os) const override { os << "BadInput(" << kind << ")"; }
};

}  // namespace

// spec: GRAPH-1 GRAPH-2 GRAPH-3 GRAPH-4 GRAPH-5 GRAPH-6 GRAPH-7 GRAPH-8 GRAPH-9 GRAPH-10
RC_GTEST_PROP(TopoGraph, randomOperationSequencesKeepInvariantsAndMatchModel, ()) {
  Model m;
  Sut s;
  rc::state::check(
      m, s,
      rc::state::gen::execOneOfWithArgs<AddStart, AddFrontier, AddFrontier, Connect, Remove, Visit, Visit, BadInput>());
}

namespace {
// Explores the synthetic room from its start by visiting frontiers in id order; checks every post-condition.
void exploreScene(const Scene& scene, const GraphConfig& cfg, Vec3 start, int max_visits) {
  TopoGraph g = TopoGraph::create(cfg).value();
  auto report = g.addStart(start, scene.descriptorAt(start.x(), start.y(), cfg.descriptor));
  RC_ASSERT(report.ok());
  for (int k = 0; k < max_visits && g.frontierCount() > 0; ++k) {
    const NodeId f = *rc::gen::elementOf(g.frontierIds());
    const Vec3 vacated = g.find(f)->position_W;
    // At the frontier, halfway along the way its parent saw clear, or from beside the start, out of sight of what
    // the frontier's spacing kept out (node correction and blocks visit short of the frontier).
    const int where = *rc::gen::inRange(0, 3);
    const Vec3 p = where == 0   ? vacated
                   : where == 1 ? Vec3(0.5 * (vacated + g.find(g.find(f)->parent)->position_W))
                                : Vec3(start + Vec3(0.3, 0.3, 0.0));
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges_before;
    for (NodeId id : g.nodeIds())
      for (const Edge& e : g.find(id)->adjacent)
        edges_before.insert({std::min(id.value, e.to.value), std::max(id.value, e.to.value)});
    const auto old_ids = g.nodeIds();
    const auto r = g.visit(f, p, scene.descriptorAt(p.x(), p.y(), cfg.descriptor));
    RC_ASSERT(r.ok());
    const VisitReport& v = r.value();
    g.checkInvariants();
    for (NodeId a : v.added) {
      const Node* n = g.find(a);
      RC_ASSERT(n->type == NodeType::Frontier);
      RC_ASSERT(!g.observedByWaypoints(n->position_W, f));  // GRAPH-11
      // GRAPH-11: a node within min_node_spacing, or a frontier within min_frontier_spacing, is one the visit saw
      // behind an obstacle, never the waypoint.
      const Node& w = *g.find(f);
      const VisibilityConfig thin = cfg.visibility.thin();
      auto hidden = [&](NodeId o) {
        return o != f && sightLine(w.descriptor.unpack(), g.geometry(), w.position_W, g.find(o)->position_W,
                                   cfg.descriptor.height, thin) == Sight::BlockedByObstacle;
      };
      auto spacing = [&](NodeId o) {
        return g.find(o)->type == NodeType::Frontier ? std::max(cfg.min_node_spacing, cfg.min_frontier_spacing)
                                                     : cfg.min_node_spacing;
      };
      for (NodeId o : old_ids)
        if (g.find(o) && (g.find(o)->position_W - n->position_W).norm() < spacing(o)) RC_ASSERT(hidden(o));
      for (NodeId b : v.added)
        if (b.value < a.value && (g.find(b)->position_W - n->position_W).norm() < spacing(b)) RC_ASSERT(hidden(b));
    }
    for (NodeId c : v.connected) {  // GRAPH-12
      const Node& w = *g.find(f);
      RC_ASSERT(sightLine(w.descriptor.unpack(), g.geometry(), w.position_W, g.find(c)->position_W,
                          cfg.descriptor.height, cfg.visibility) == Sight::Clear);
    }
    for (NodeId a : v.revived) {  // GRAPH-13
      const Node* n = g.find(a);
      RC_ASSERT(n->type == NodeType::Frontier);
      const Node* w = g.find(n->parent);
      RC_ASSERT(w->type == NodeType::Waypoint && w->id != f);
      const double d = (n->position_W - vacated).norm();
      RC_ASSERT(d >= cfg.min_node_spacing && d <= std::max(cfg.min_node_spacing, cfg.min_frontier_spacing));
      RC_ASSERT(!g.observedByWaypoints(n->position_W, w->id));
      RC_ASSERT(std::find(w->adjacent.begin(), w->adjacent.end(), Edge{a}) != w->adjacent.end());
    }
    if (cfg.min_frontier_spacing <= cfg.min_node_spacing) RC_ASSERT(v.revived.empty());
    // Nothing else changed: edges = before ∪ new frontier edges ∪ connected ∪ revived.
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected = edges_before;
    for (NodeId a : v.revived) {
      const std::uint32_t w = g.find(a)->parent.value;
      expected.insert({std::min(w, a.value), std::max(w, a.value)});
    }
    for (NodeId a : v.added) expected.insert({std::min(f.value, a.value), std::max(f.value, a.value)});
    for (NodeId c : v.connected) expected.insert({std::min(f.value, c.value), std::max(f.value, c.value)});
    RC_ASSERT(g.edgeCount() == expected.size());
  }
}
}  // namespace

// spec: GRAPH-11 GRAPH-12 GRAPH-13
RC_GTEST_PROP(TopoGraph, visitsOnASceneKeepEveryPostcondition, ()) {
  GraphConfig cfg = *rc::gen::element(GraphConfig{}, GraphConfig::paperLiteral());
  exploreScene(roomWithDoor(), cfg, Vec3(2.0, 2.0, 1.0), 12);
}

// spec: GRAPH-11
TEST(TopoGraph, boundsDropCandidatesOutside) {
  GraphConfig cfg;
  cfg.bounds = Box{Vec3(0, 0, 0), Vec3(7, 8, 2)};
  TopoGraph g = TopoGraph::create(cfg).value();
  const Scene scene = roomWithDoor();
  const auto r = g.addStart(Vec3(5, 4, 1), scene.descriptorAt(5, 4, cfg.descriptor)).value();
  EXPECT_GT(r.dropped_bounds, 0u);  // the room's east half lies outside the box
  for (NodeId f : g.frontierIds()) EXPECT_TRUE(cfg.bounds->contains(g.find(f)->position_W));
}

namespace {
/// A corridor 1.2 m wide along +x, closed at x = 0, open to the east; a thin wall (y 0.6-0.7) parts it from the
/// free space north of it.
Scene corridorBesideFreeSpace() {
  Scene s;
  s.rects = {{-0.1, -0.7, 40.0, -0.6}, {-0.1, 0.6, 40.0, 0.7}, {-0.1, -0.7, 0.0, 0.7}};
  return s;
}

/// The frontiers a visit at (1, 0) adds in a graph holding a far start and one extra frontier at `extra`.
std::vector<Vec3> frontiersOfVisitWith(const GraphConfig& cfg, const Vec3& extra) {
  const Scene scene = corridorBesideFreeSpace();
  TopoGraph g = TopoGraph::create(cfg).value();
  const Vec3 far(-60, -60, 1), here(1, 0, 1);
  EXPECT_TRUE(g.addStart(far, scene.descriptorAt(far.x(), far.y(), cfg.descriptor)).ok());
  const NodeId target = g.addFrontier(here, g.start()).value();
  EXPECT_TRUE(g.addFrontier(extra, g.start()).ok());
  const VisitReport r = g.visit(target, here, scene.descriptorAt(here.x(), here.y(), cfg.descriptor)).value();
  std::vector<Vec3> out;
  for (NodeId f : r.added) out.push_back(g.find(f)->position_W);
  return out;
}
}  // namespace

// spec: GRAPH-11
TEST(TopoGraph, spacingIgnoresANodeTheVisitSeesBehindAWall) {
  GraphConfig cfg;
  const Scene scene = corridorBesideFreeSpace();
  // Where a visit at (1, 0) puts its corridor frontier when nothing else is near.
  const std::vector<Vec3> alone = frontiersOfVisitWith(cfg, Vec3(-60, -40, 1));
  ASSERT_EQ(alone.size(), 1u);
  const Vec3 c = alone[0];
  const Vec3 behind_wall = c + Vec3(0, 0.9, 0), in_corridor = c + Vec3(0.5, 0.3, 0);
  ASSERT_LT((behind_wall - c).norm(), cfg.min_node_spacing);
  ASSERT_FALSE(scene.occupied(behind_wall.x(), behind_wall.y()));
  const VisibilityConfig thin = cfg.visibility.thin();
  const Descriptor d = scene.descriptorAt(1, 0, cfg.descriptor);
  ASSERT_EQ(sightLine(d, SectorGeometry(d.size()), Vec3(1, 0, 1), behind_wall, cfg.descriptor.height, thin),
            Sight::BlockedByObstacle);
  // A node in the next space, behind the wall, does not crowd the candidate out; one in the corridor does.
  EXPECT_EQ(frontiersOfVisitWith(cfg, behind_wall), alone);
  EXPECT_TRUE(frontiersOfVisitWith(cfg, in_corridor).empty());
}

// spec: VIS-4
TEST(TopoGraph, checkTargetFlagsAFrontierInsideAWall) {
  GraphConfig cfg;
  TopoGraph g = TopoGraph::create(cfg).value();
  const Scene scene = roomWithDoor();
  ASSERT_TRUE(g.addStart(Vec3(2, 2, 1), scene.descriptorAt(2, 2, cfg.descriptor)).ok());
  const NodeId in_wall = g.addFrontier(Vec3(2, -0.05, 1), g.start()).value();  // wrong depth put it in the wall
  const NodeId free = g.addFrontier(Vec3(4, 3, 1), g.start()).value();
  const Descriptor here = scene.descriptorAt(2, 1, cfg.descriptor);
  EXPECT_EQ(g.checkTarget(in_wall, Vec3(2, 1, 1), here).value(), TargetCheck::Invalid);
  EXPECT_EQ(g.checkTarget(free, Vec3(2, 1, 1), here).value(), TargetCheck::Valid);
  EXPECT_EQ(g.checkTarget(NodeId{12345}, Vec3(2, 1, 1), here).error().where, "node 12345");
}

// spec: GRAPH-10
TEST(TopoGraph, errorsNameWhatWasWrong) {
  TopoGraph g = TopoGraph::create(GraphConfig{}).value();
  const Descriptor D = blindDescriptor(g.config());
  ASSERT_TRUE(g.addStart(Vec3::Zero(), D).ok());
  EXPECT_NE(g.addStart(Vec3::Zero(), D).error().message.find("exists"), std::string::npos);
  EXPECT_NE(g.visit(g.start(), Vec3::Zero(), D).error().message.find("WAYPOINT"), std::string::npos);
  EXPECT_NE(g.visit(NodeId{77}, Vec3::Zero(), D).error().where.find("77"), std::string::npos);
  const NodeId f = g.addFrontier(Vec3(1, 0, 0), g.start()).value();
  const auto wrong = Descriptor::fromRanges(std::vector<float>(7, 1.0f), 5.0f).value();
  EXPECT_NE(g.visit(f, Vec3::Zero(), wrong).error().message.find("7 sectors"), std::string::npos);
  EXPECT_FALSE(g.removeFrontier(g.start()).ok());
  GraphConfig bad;
  bad.min_node_spacing = -1;
  EXPECT_EQ(TopoGraph::create(bad).error().where, "graph.min_node_spacing");
  bad = {};
  bad.min_frontier_spacing = 6.0;  // beyond d_max
  EXPECT_EQ(TopoGraph::create(bad).error().where, "graph.min_frontier_spacing");
  bad = {};
  bad.bounds = Box{Vec3(1, 1, 1), Vec3(0, 2, 2)};
  EXPECT_EQ(TopoGraph::create(bad).error().where, "graph.bounds");
}

// spec: GRAPH-7
TEST(TopoGraph, neighbourQueryEqualsLinearScan) {
  TopoGraph g = TopoGraph::create(GraphConfig{}).value();
  const Descriptor D = blindDescriptor(g.config());
  ASSERT_TRUE(g.addStart(Vec3::Zero(), D).ok());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-30, 30);
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(g.addFrontier(Vec3(u(rng), u(rng), u(rng) / 10), g.start()).ok());
  for (int q = 0; q < 50; ++q) {
    const Vec3 p(u(rng), u(rng), 0);
    const double radius = std::abs(u(rng)) / 3;
    std::vector<NodeId> linear;
    for (NodeId id : g.nodeIds())
      if ((g.find(id)->position_W - p).norm() <= radius) linear.push_back(id);
    EXPECT_EQ(g.nodesWithin(p, radius), linear);
  }
  EXPECT_GT(g.bytes(), 500 * sizeof(Node));
}
