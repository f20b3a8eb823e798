#include "omnitopo/app/ros/node_planner.h"

#include "omnitopo/app/explore/run_config.h"
#include "omnitopo/core/descriptor.h"
#include "omnitopo/harness/clock.h"
#include "omnitopo/planner/explorer.h"

namespace omnitopo::app_ros {

Result<NodePlanner> makeNodePlanner(const PlannerParams& p) {
  auto rc = p.config_file.empty() ? Result<explore::RunConfig>(explore::defaultRunConfig())
                                  : explore::loadRunConfig(p.config_file);
  if (!rc.ok()) return rc.error();
  explore::RunConfig cfg = rc.value();
  if (p.seed) cfg.setSeed(*p.seed);
  if (p.v_max) cfg.vehicle.v_max = *p.v_max;
  if (p.a_max) cfg.vehicle.a_max = *p.a_max;
  if (p.vehicle_radius) cfg.vehicle.radius = *p.vehicle_radius;
  if (Status s = cfg.validate(); !s) return s.error();
  planner::ExplorerConfig ex = cfg.explorer;
  if (p.bounds_min.has_value() != p.bounds_max.has_value())
    return Error{"give both bounds_min and bounds_max, or neither", p.bounds_min ? "bounds_max" : "bounds_min"};
  if (p.bounds_min) {
    if (!((p.bounds_min->array() < p.bounds_max->array()).all()))
      return Error{"must be below bounds_max on every axis", "bounds_min"};
    ex.graph.bounds = Box{*p.bounds_min, *p.bounds_max};
  }
  auto created = planner::Explorer::create(ex, cfg.vehicle, harness::steadySeconds);
  if (!created.ok()) return created.error();
  auto explorer = std::make_shared<planner::Explorer>(std::move(created).value());
  NodePlanner out;
  // The policy and the two views share the one explorer; the views run on the loop's thread, between steps.
  struct Shared final : planner::ExplorationPolicy {
    std::shared_ptr<planner::Explorer> e;
    Result<planner::Step> step(const Frame& f) override { return e->step(f); }
    std::string name() const override { return e->name(); }
  };
  auto policy = std::make_unique<Shared>();
  policy->e = explorer;
  out.policy = std::move(policy);
  out.status = [explorer](nlohmann::json& j) {
    const TopoGraph& g = explorer->graph();
    const planner::ExplorerStats& st = explorer->stats();
    j["graph"] = {{"waypoints", g.waypointCount()}, {"frontiers", g.frontierCount()},
                  {"edges", g.edgeCount()},         {"visits", st.visits},
                  {"replans", st.replans},          {"atsp_calls", st.atsp_calls}};
    j["iterations"] = st.iterations;
    j["memory_bytes"] = {{"graph", g.bytes()}};
  };
  const DescriptorConfig dcfg = ex.graph.descriptor;
  const planner::LocalGridConfig grid = ex.local.grid;
  out.scene = [explorer, dcfg, grid](const Frame& f, harness::MarkerScene& s) {
    harness::addGraph(s, explorer->graph());
    if (auto d = makeDescriptor(f.points_B, f.T_W_B.linear(), dcfg); d.ok()) harness::addFan(s, d.value().descriptor);
    harness::addLocalGrid(s, grid, f);
  };
  out.sensor_period_s = cfg.sensor.periodS();
  return out;
}

}  // namespace omnitopo::app_ros
