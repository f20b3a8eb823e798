#include "omnitopo/app/cli/demo_command.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/frontier.h"
#include "omnitopo/core/topo_graph.h"
#include "omnitopo/core/visibility.h"

namespace omnitopo::cli {
namespace {

// The built-in scene, world frame, metres: a 7 m x 5 m room, 2.5 m high, with a 1 m door in the east wall, a
// 1.2 m side corridor leaving the north wall, and a round pillar. The sensor is inside, 1.2 m above the floor.
struct Segment {
  double x0, y0, x1, y1;
};
struct Pillar {
  double x, y, r;
};
constexpr double kFloorZ = -1.2, kCeilingZ = 1.3;  // relative to the sensor
const std::vector<Segment> kWalls = {
    {-3.0, -2.5, 4.0, -2.5},                        // south
    {-3.0, -2.5, -3.0, 2.5},                        // west
    {-3.0, 2.5, 0.4, 2.5},   {1.6, 2.5, 4.0, 2.5},  // north, with the corridor's mouth between
    {0.4, 2.5, 0.4, 9.0},    {1.6, 2.5, 1.6, 9.0},  // the side corridor
    {4.0, -2.5, 4.0, -0.5},  {4.0, 0.5, 4.0, 2.5},  // east, with the door between
};
const Pillar kPillar = {-1.5, -1.0, 0.3};
const Vec3 kSensor_W(0.0, 0.0, 1.2);
constexpr double kYawDeg = 30.0;  // the body's yaw: points arrive in the body frame
constexpr int kRays = 1440;
constexpr double kMaxRange = 30.0;  // the sensor's own range: beyond it no return
constexpr int kDropoutEvery = 211;  // every so many rays the sensor returns NaN (counted, never binned)
constexpr double kNoise = 0.01;     // ± range noise, metres
const double kElevationsDeg[] = {0.0, 2.0, -15.0, -2.0, 15.0};  // 3 of 5 rays stay in the height band

// Horizontal distance along unit (cx, cy) from the origin to segment s, or +inf.
double hitSegment(const Segment& s, double cx, double cy) {
  const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
  const double den = cx * ey - cy * ex;
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  const double t = (s.x0 * ey - s.y0 * ex) / den;  // along the ray
  const double u = (s.x0 * cy - s.y0 * cx) / den;  // along the segment
  return (t > 0.0 && u >= 0.0 && u <= 1.0) ? t : std::numeric_limits<double>::infinity();
}

double hitPillar(double cx, double cy) {
  const double fx = -kPillar.x, fy = -kPillar.y;
  const double b = fx * cx + fy * cy, c = fx * fx + fy * fy - kPillar.r * kPillar.r;
  const double disc = b * b - c;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double t = -b - std::sqrt(disc);
  return t > 0.0 ? t : std::numeric_limits<double>::infinity();
}

// A small deterministic generator for the range noise (same output on every machine).
struct Lcg {
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  double uniform() {  // in [-1, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / static_cast<double>(1ull << 52) - 1.0;
  }
};

struct Scan {
  std::vector<Point3f> points_B;
  Eigen::Matrix3d R_W_B;
  std::size_t no_return = 0;
};

// kRays rays around the vertical axis, cycling through a few elevations, ray cast against walls, pillar, floor
// and ceiling; hits are put into the body frame (yawed by kYawDeg).
Scan syntheticScan() {
  Scan scan;
  scan.R_W_B = Eigen::AngleAxisd(kYawDeg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R_B_W = scan.R_W_B.transpose();
  Lcg rng;
  constexpr std::size_t kElevations = std::size(kElevationsDeg);
  for (int k = 0; k < kRays; ++k) {
    if (k % kDropoutEvery == kDropoutEvery - 1) {
      const float nan = std::numeric_limits<float>::quiet_NaN();
      scan.points_B.emplace_back(nan, nan, nan);
      continue;
    }
    const double a = (k + 0.5) * 2.0 * std::numbers::pi / kRays;
    const double el = kElevationsDeg[static_cast<std::size_t>(k) % kElevations] * std::numbers::pi / 180.0;
    const double cx = std::cos(a), cy = std::sin(a), slope = std::tan(el);
    double t = hitPillar(cx, cy);  // horizontal distance to the first hit
    for (const Segment& s : kWalls) t = std::min(t, hitSegment(s, cx, cy));
    if (slope < 0.0) t = std::min(t, kFloorZ / slope);
    if (slope > 0.0) t = std::min(t, kCeilingZ / slope);
    const double slant = t / std::cos(el);
    if (!std::isfinite(t) || slant > kMaxRange) {
      ++scan.no_return;
      continue;
    }
    const double r = t * (1.0 + kNoise / slant * rng.uniform());
    const Eigen::Vector3d p_C(r * cx, r * cy, r * slope);
    const Eigen::Vector3d p_B = R_B_W * p_C;
    scan.points_B.push_back(p_B.cast<float>());
  }
  return scan;
}

const char* kindName(IntervalKind k) { return k == IntervalKind::Empty ? "empty" : "discontinuity"; }

nlohmann::json intervalJson(const Interval& iv, int n, double sector_deg) {
  return {{"left", iv.left},
          {"right", iv.right},
          {"kind", kindName(iv.kind)},
          {"width_deg", intervalWidth(iv, n) * sector_deg}};
}

nlohmann::json candidatesJson(const CandidateSet& set, int n, double sector_deg) {
  nlohmann::json list = nlohmann::json::array();
  for (const Candidate& c : set.candidates) {
    nlohmann::json j = intervalJson(c.interval, n, sector_deg);
    j["position_W"] = {c.position_W.x(), c.position_W.y(), c.position_W.z()};
    list.push_back(j);
  }
  return {{"split_intervals", set.intervals.size()},
          {"dropped_heading", set.dropped_heading},
          {"dropped_placement", set.dropped_placement},
          {"merged", set.merged},
          {"candidates", list}};
}

nlohmann::json runDemo() {
  const Scan scan = syntheticScan();
  const GraphConfig cfg;  // the defaults: what `omnitopo` uses unless told otherwise
  const GraphConfig paper = GraphConfig::paperLiteral();

  auto made = makeDescriptor(scan.points_B, scan.R_W_B, cfg.descriptor);
  if (!made) throw std::runtime_error("descriptor: " + made.error().describe());
  const Descriptor& D = made.value().descriptor;
  const DescriptorStats& st = made.value().stats;
  const int n = D.size();
  const double sector_deg = cfg.descriptor.sector_deg;

  nlohmann::json out;
  out["scan"] = {{"rays", kRays},
                 {"points", scan.points_B.size()},
                 {"no_return", scan.no_return},
                 {"position_W", {kSensor_W.x(), kSensor_W.y(), kSensor_W.z()}},
                 {"yaw_deg", kYawDeg}};
  nlohmann::json ranges = nlohmann::json::array();
  for (float r : D.ranges()) ranges.push_back(std::round(r * 1000.0f) / 1000.0);
  out["descriptor"] = {{"sector_deg", sector_deg},
                       {"sectors", n},
                       {"height", cfg.descriptor.height},
                       {"d_max", cfg.descriptor.d_max},
                       {"ranges", ranges},
                       {"bytes", D.bytes()},
                       {"stats",
                        {{"binned", st.binned},
                         {"non_finite", st.non_finite},
                         {"out_of_height", st.out_of_height},
                         {"out_of_range", st.out_of_range},
                         {"too_close", st.too_close}}}};

  nlohmann::json intervals = nlohmann::json::array();
  for (const Interval& iv : traversableIntervals(D, cfg.frontier)) intervals.push_back(intervalJson(iv, n, sector_deg));
  out["intervals"] = intervals;

  const SectorGeometry geometry(n);
  const CandidateSet def =
      frontierCandidates(D, geometry, kSensor_W, std::nullopt, cfg.descriptor.height, cfg.frontier, cfg.visibility);
  const CandidateSet lit =
      frontierCandidates(D, geometry, kSensor_W, std::nullopt, cfg.descriptor.height, paper.frontier, paper.visibility);
  out["candidates"] = {{"default", candidatesJson(def, n, sector_deg)},
                       {"paper_literal", candidatesJson(lit, n, sector_deg)}};

  auto graph = TopoGraph::create(cfg);
  if (!graph) throw std::runtime_error("graph: " + graph.error().describe());
  TopoGraph& g = graph.value();
  auto report = g.addStart(kSensor_W, D);
  if (!report) throw std::runtime_error("addStart: " + report.error().describe());
  nlohmann::json nodes = nlohmann::json::array();
  for (NodeId id : g.nodeIds()) {
    const Node& node = *g.find(id);
    nlohmann::json adj = nlohmann::json::array();
    for (const Edge& e : node.adjacent) adj.push_back({{"to", e.to.value}, {"cost", g.edgeCost(node.id, e.to)}});
    nodes.push_back({{"id", id.value},
                     {"type", node.type == NodeType::Waypoint ? "waypoint" : "frontier"},
                     {"position_W", {node.position_W.x(), node.position_W.y(), node.position_W.z()}},
                     {"adjacent", adj}});
  }
  out["graph"] = {{"nodes", g.nodeCount()},
                  {"waypoints", g.waypointCount()},
                  {"frontiers", g.frontierCount()},
                  {"edges", g.edgeCount()},
                  {"bytes", g.bytes()},
                  {"dropped_bounds", report.value().dropped_bounds},
                  {"dropped_spacing", report.value().dropped_spacing},
                  {"dropped_observed", report.value().dropped_observed},
                  {"node_list", nodes}};
  return out;
}

void printCandidates(const char* title, const nlohmann::json& set) {
  std::printf("\n%s: %zu candidate(s) from %zu split interval(s); dropped: heading %zu, placement %zu; merged %zu\n",
              title, set["candidates"].size(), set["split_intervals"].get<std::size_t>(),
              set["dropped_heading"].get<std::size_t>(), set["dropped_placement"].get<std::size_t>(),
              set["merged"].get<std::size_t>());
  for (const auto& c : set["candidates"])
    std::printf("  sectors %3d..%-3d %-13s %5.1f deg  at (%6.2f, %6.2f, %5.2f)\n", c["left"].get<int>(),
                c["right"].get<int>(), c["kind"].get<std::string>().c_str(), c["width_deg"].get<double>(),
                c["position_W"][0].get<double>(), c["position_W"][1].get<double>(), c["position_W"][2].get<double>());
}

void printText(const nlohmann::json& out) {
  const auto& scan = out["scan"];
  const auto& d = out["descriptor"];
  const double sector_deg = d["sector_deg"].get<double>();
  std::printf("synthetic scan: %d rays at (%.1f, %.1f, %.1f), yaw %.0f deg: %zu points, %zu rays without return\n",
              scan["rays"].get<int>(), scan["position_W"][0].get<double>(), scan["position_W"][1].get<double>(),
              scan["position_W"][2].get<double>(), scan["yaw_deg"].get<double>(), scan["points"].get<std::size_t>(),
              scan["no_return"].get<std::size_t>());
  const auto& st = d["stats"];
  std::printf("\ndescriptor: %d sectors of %.0f deg, h = %.2f m, d_max = %.2f m, %zu bytes\n", d["sectors"].get<int>(),
              sector_deg, d["height"].get<double>(), d["d_max"].get<double>(), d["bytes"].get<std::size_t>());
  std::printf("points: binned %zu, non-finite %zu, out of height %zu, out of range %zu, too close %zu\n",
              st["binned"].get<std::size_t>(), st["non_finite"].get<std::size_t>(),
              st["out_of_height"].get<std::size_t>(), st["out_of_range"].get<std::size_t>(),
              st["too_close"].get<std::size_t>());
  const auto& ranges = d["ranges"];
  constexpr std::size_t kPerRow = 18;
  for (std::size_t j = 0; j < ranges.size(); j += kPerRow) {
    std::printf("  %3.0f deg:", static_cast<double>(j) * sector_deg);
    for (std::size_t k = j; k < std::min(ranges.size(), j + kPerRow); ++k)
      std::printf(" %4.2f", ranges[k].get<double>());
    std::printf("\n");
  }

  std::printf("\ntraversable intervals (default config, before splitting): %zu\n", out["intervals"].size());
  for (const auto& iv : out["intervals"])
    std::printf("  sectors %3d..%-3d %-13s %5.1f deg\n", iv["left"].get<int>(), iv["right"].get<int>(),
                iv["kind"].get<std::string>().c_str(), iv["width_deg"].get<double>());

  printCandidates("candidates, default config (clearance placement, merging)", out["candidates"]["default"]);
  printCandidates("candidates, paper-literal config (midpoints, heading filter, no merging)",
                  out["candidates"]["paper_literal"]);

  const auto& g = out["graph"];
  std::printf("\ntopological graph after addStart: %zu nodes (%zu waypoint, %zu frontiers), %zu edges, %zu bytes\n",
              g["nodes"].get<std::size_t>(), g["waypoints"].get<std::size_t>(), g["frontiers"].get<std::size_t>(),
              g["edges"].get<std::size_t>(), g["bytes"].get<std::size_t>());
  std::printf("dropped candidates: bounds %zu, spacing %zu, observed %zu\n", g["dropped_bounds"].get<std::size_t>(),
              g["dropped_spacing"].get<std::size_t>(), g["dropped_observed"].get<std::size_t>());
  for (const auto& node : g["node_list"]) {
    std::printf("  node %2u %-8s at (%6.2f, %6.2f, %5.2f), edges:", node["id"].get<unsigned>(),
                node["type"].get<std::string>().c_str(), node["position_W"][0].get<double>(),
                node["position_W"][1].get<double>(), node["position_W"][2].get<double>());
    for (const auto& e : node["adjacent"])
      std::printf(" %u (%.2f m)", e["to"].get<unsigned>(), e["cost"].get<double>());
    std::printf("\n");
  }
}

}  // namespace

void registerDemoCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("demo", "Run the core on a built-in synthetic scan and print what it finds");
  cmd->add_flag("--json", *json, "print one JSON object instead of text");
  cmd->callback([json] {
    const nlohmann::json out = runDemo();
    if (*json)
      std::printf("%s\n", out.dump().c_str());
    else
      printText(out);
  });
}

}  // namespace omnitopo::cli
