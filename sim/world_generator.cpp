#include "omnitopo/sim/world_generator.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>

#include "omnitopo/sim/builtin_worlds.h"
#include "omnitopo/sim/random.h"

namespace omnitopo::sim {

namespace {

constexpr double kWall = 0.15;       // wall thickness, metres
constexpr double kDoorMargin = 0.3;  // least wall between a door's edge and a crossing wall's face, metres
constexpr double kBelow = -0.5;      // walls reach below the floor and above the ceiling of the bounds
constexpr double kAbove = 0.5;
constexpr double kStartZ = 1.2;  // start height in worlds 2.5 m high, metres

// ---- parameters ----------------------------------------------------------------------------------------------

const std::vector<GeneratorParam> kRoomsParams = {
    {"length", 10, 60, 16, 30, false, "corridor length, metres"},
    {"corridor_width", 1.2, 4, 1.6, 2.4, false, "corridor width, metres"},
    {"room_depth", 2.5, 10, 3, 6, false, "depth of the rooms on either side, metres"},
    {"room_width", 2.5, 10, 3, 6, false, "mean room width along the corridor, metres (each within +-10 %)"},
    {"door_min", 0.7, 2, 0.8, 0.8, false, "narrowest door, metres"},
    {"door_max", 0.7, 2, 1.2, 1.2, false, "widest door, metres"},
    {"inner_doors", 0, 1, 0.25, 0.25, false, "chance that neighbouring rooms share a door"},
    {"height", 2, 4, 2.5, 2.5, false, "room height, metres"},
};
const std::vector<GeneratorParam> kMazeParams = {
    {"cells_x", 2, 12, 4, 10, true, "cells along x"},
    {"cells_y", 2, 12, 4, 10, true, "cells along y"},
    {"cell", 1.5, 5, 2, 4, false, "cell size, metres"},
    {"wall", 0.1, 0.4, 0.2, 0.2, false, "wall thickness, metres"},
    {"loops", 0, 0.5, 0, 0, false, "chance that a wall off the spanning tree is left out"},
    {"height", 1.5, 4, 2, 2, false, "wall height, metres"},
};
const std::vector<GeneratorParam> kForestParams = {
    {"size_x", 10, 100, 20, 36, false, "metres"},
    {"size_y", 10, 100, 20, 36, false, "metres"},
    {"density", 0, 0.2, 0.03, 0.08, false, "trunks per square metre"},
    {"min_gap", 0.6, 3, 0.8, 1.5, false, "least gap between trunk surfaces, metres"},
    {"radius_min", 0.05, 1, 0.1, 0.1, false, "metres"},
    {"radius_max", 0.05, 1, 0.3, 0.3, false, "metres"},
    {"height", 1.5, 4, 2, 2, false, "metres"},
};
const std::vector<GeneratorParam> kOfficeParams = {
    {"size_x", 14, 60, 20, 30, false, "metres"},
    {"corridor_width", 1.2, 4, 1.5, 2.2, false, "ring corridor width, metres"},
    {"room_depth", 2.5, 8, 3, 4.5, false, "depth of the rooms outside the ring, metres"},
    {"central_depth", 2.5, 12, 3, 7, false, "depth of the block inside the ring, metres (two rows from 6 m)"},
    {"room_width", 2.5, 10, 3, 5.5, false, "mean room width, metres (each within +-10 %)"},
    {"door_min", 0.7, 2, 0.8, 0.8, false, "narrowest door, metres"},
    {"door_max", 0.7, 2, 1.2, 1.2, false, "widest door, metres"},
    {"cabinets", 0, 3, 0, 2, true, "most cabinets against a room's back wall"},
    {"height", 2, 4, 2.5, 2.5, false, "metres"},
};
const std::vector<GeneratorParam> kWarehouseParams = {
    {"size_x", 14, 80, 20, 36, false, "metres"},
    {"size_y", 10, 60, 14, 26, false, "metres"},
    {"aisle", 1.2, 4, 1.4, 3, false, "least aisle width between rack rows, metres"},
    {"rack_depth", 0.5, 2.5, 0.8, 1.4, false, "metres"},
    {"end_aisle", 2, 6, 2.5, 4, false, "free width at either end of the rows, metres"},
    {"cross_aisles", 0, 4, 1, 2, true, "gaps through each rack row"},
    {"gap", 1.2, 4, 1.5, 2.5, false, "cross-aisle width, metres"},
    {"pillars", 0, 1, 1, 1, true, "1: a 0.4 m pillar in front of each rack end"},
    {"height", 2, 4, 2.5, 2.5, false, "metres"},
};

struct KindInfo {
  GeneratedKind kind;
  const char* name;
  const std::vector<GeneratorParam>* params;
  std::uint64_t stream;
  const char* description;
};
const KindInfo kKinds[] = {
    {GeneratedKind::Rooms, "rooms", &kRoomsParams, 0x726f'6f6dULL,
     "a straight corridor with rooms on both sides behind doors of 0.8-1.2 m"},
    {GeneratedKind::Maze, "maze", &kMazeParams, 0x6d61'7a65ULL, "a perfect maze of 4-10 x 4-10 cells of 2-4 m"},
    {GeneratedKind::Forest, "forest", &kForestParams, 0x666f'7265ULL,
     "20-36 m square forest of trunks, 0.03-0.08 per m^2"},
    {GeneratedKind::Office, "office", &kOfficeParams, 0x6f66'6669ULL,
     "a ring corridor around a block of rooms, rooms outside it, doors of 0.8-1.2 m, cabinets"},
    {GeneratedKind::Warehouse, "warehouse", &kWarehouseParams, 0x7761'7265ULL,
     "a hall with rows of racks, aisles of 1.4-3 m, cross-aisles and pillars"},
};

const KindInfo& info(GeneratedKind kind) {
  for (const KindInfo& k : kKinds)
    if (k.kind == kind) return k;
  OMNITOPO_EXPECTS("SIM-9", false);
  return kKinds[0];
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// The values of every parameter: each is drawn in turn whether given or not, so that fixing one in the name
// leaves the draws of the others as they were.
std::map<std::string, double> resolve(const KindInfo& k, const std::map<std::string, double>& given,
                                      std::uint64_t seed) {
  std::mt19937_64 rng = seededRng(seed, k.stream);
  std::map<std::string, double> out;
  for (const GeneratorParam& p : *k.params) {
    const double u = uniform01(rng);
    double v =
        p.integer ? p.draw_lo + std::floor(u * (p.draw_hi - p.draw_lo + 1.0)) : p.draw_lo + u * (p.draw_hi - p.draw_lo);
    if (p.integer) v = std::min(v, p.draw_hi);
    if (const auto it = given.find(p.name); it != given.end()) v = it->second;
    out[p.name] = v;
  }
  return out;
}

// ---- geometry helpers ----------------------------------------------------------------------------------------

struct Gap {
  double centre, width;
};

// Walls as boxes of thickness kWall centred on their line, from kBelow to height + kAbove.
class Builder {
 public:
  Builder(World& w, double height) : w_(w), z0_(kBelow), z1_(height + kAbove) {}
  /// A wall along x at y from x0 to x1, with gaps; it reaches half a thickness past both ends to close corners.
  void wallX(double y, double x0, double x1, std::vector<Gap> gaps = {}) { wall(0, y, x0, x1, std::move(gaps)); }
  /// A wall along y at x from y0 to y1, with gaps.
  void wallY(double x, double y0, double y1, std::vector<Gap> gaps = {}) { wall(1, x, y0, y1, std::move(gaps)); }
  /// An axis-aligned block standing on the floor (a cabinet, a pillar, a rack), full height.
  void block(double x0, double y0, double x1, double y1) {
    w_.boxes.push_back(Box{Vec3(x0, y0, z0_), Vec3(x1, y1, z1_)});
  }
  /// The four walls on the faces of the bounds (x, y).
  void enclose() {
    const Vec3& mx = w_.bounds.max;
    wallX(0.0, 0.0, mx.x());
    wallX(mx.y(), 0.0, mx.x());
    wallY(0.0, 0.0, mx.y());
    wallY(mx.x(), 0.0, mx.y());
  }

 private:
  void wall(int along, double at, double a, double b, std::vector<Gap> gaps) {
    std::sort(gaps.begin(), gaps.end(), [](const Gap& p, const Gap& q) { return p.centre < q.centre; });
    double from = a - 0.5 * kWall;
    auto piece = [&](double s0, double s1) {
      if (s1 - s0 <= 1e-9) return;
      if (along == 0)
        block(s0, at - 0.5 * kWall, s1, at + 0.5 * kWall);
      else
        block(at - 0.5 * kWall, s0, at + 0.5 * kWall, s1);
    };
    for (const Gap& g : gaps) {
      piece(from, g.centre - 0.5 * g.width);
      from = g.centre + 0.5 * g.width;
    }
    piece(from, b + 0.5 * kWall);
  }
  World& w_;
  double z0_, z1_;
};

// Cut points splitting [a, b] into pieces of about `mean` (each within +-10 % of b - a over their count).
std::vector<double> cuts(std::mt19937_64& rng, double a, double b, double mean) {
  const int n = std::max(1, static_cast<int>(std::floor((b - a) / mean)));
  const double piece = (b - a) / n;
  std::vector<double> out{a};
  for (int k = 1; k < n; ++k) out.push_back(a + k * piece + uniform(rng, -0.1, 0.1) * piece);
  out.push_back(b);
  return out;
}

// A door in the wall between a and b (crossing walls' centre lines), its edges kDoorMargin clear of their faces.
Gap door(std::mt19937_64& rng, double a, double b, double width_min, double width_max) {
  const double width = uniform(rng, width_min, width_max);
  const double m = kDoorMargin + 0.5 * kWall + 0.5 * width;
  return Gap{uniform(rng, a + m, b - m), width};
}

double leastRoom(double door_max) { return door_max + 2.0 * kDoorMargin + kWall; }

Status fitsDoor(double piece, double door_max, const char* param) {
  if (0.9 * piece < leastRoom(door_max))
    return Error{"must leave a room at least " + format(leastRoom(door_max) / 0.9) +
                     " m wide for a door of door_max = " + format(door_max) + " m",
                 param};
  return Ok{};
}

// ---- kinds ---------------------------------------------------------------------------------------------------

Result<GeneratedWorld> makeRooms(const std::map<std::string, double>& p, std::mt19937_64& rng) {
  const double L = p.at("length"), W = p.at("corridor_width"), D = p.at("room_depth"), H = p.at("height");
  const double dmin = p.at("door_min"), dmax = p.at("door_max");
  if (dmax < dmin) return Error{"must be at least door_min", "door_max"};
  if (Status s = fitsDoor(std::min(p.at("room_width"), L), dmax, "room_width"); !s) return s.error();
  if (Status s = fitsDoor(D, dmax, "room_depth"); !s) return s.error();
  GeneratedWorld g;
  World& w = g.world;
  w.bounds = Box{Vec3::Zero(), Vec3(L, 2.0 * D + W, H)};
  w.start = Vec3(1.0, D + 0.5 * W, kStartZ);
  Builder b(w, H);
  b.enclose();
  for (const bool north : {false, true}) {
    const double wall_y = north ? D + W : D;  // the corridor wall of this side
    const double back_y = north ? 2.0 * D + W : 0.0;
    const std::vector<double> x = cuts(rng, 0.0, L, p.at("room_width"));
    const std::size_t rooms = x.size() - 1;
    // Neighbours i and i+1 share a door with chance inner_doors; a room that does may leave its corridor door
    // out when its east neighbour keeps one (decided from the east, so such chains always reach the corridor).
    std::vector<bool> inner(rooms, false), corridor_door(rooms, true);
    for (std::size_t i = 0; i + 1 < rooms; ++i) inner[i] = uniform01(rng) < p.at("inner_doors");
    for (std::size_t i = rooms; i-- > 0;)
      if (i + 1 < rooms && inner[i] && corridor_door[i + 1] && uniform01(rng) < 0.5) corridor_door[i] = false;
    std::vector<Gap> gaps;
    for (std::size_t i = 0; i < rooms; ++i) {
      if (corridor_door[i]) {
        gaps.push_back(door(rng, x[i], x[i + 1], dmin, dmax));
        g.doors.push_back({Eigen::Vector2d(gaps.back().centre, wall_y), gaps.back().width});
      }
      g.places.emplace_back(0.5 * (x[i] + x[i + 1]), 0.5 * (wall_y + back_y), kStartZ);
      if (i + 1 < rooms) {
        const double y0 = std::min(wall_y, back_y), y1 = std::max(wall_y, back_y);
        std::vector<Gap> partition;
        if (inner[i]) {
          partition.push_back(door(rng, y0, y1, dmin, dmax));
          g.doors.push_back({Eigen::Vector2d(x[i + 1], partition.back().centre), partition.back().width});
        }
        b.wallY(x[i + 1], y0, y1, partition);
      }
    }
    b.wallX(wall_y, 0.0, L, gaps);
  }
  for (double x = 1.0; x < L; x += 3.0) g.places.emplace_back(x, D + 0.5 * W, kStartZ);
  return g;
}

Result<GeneratedWorld> makeMaze(const std::map<std::string, double>& p, std::mt19937_64& rng) {
  const int nx = static_cast<int>(p.at("cells_x")), ny = static_cast<int>(p.at("cells_y"));
  const double c = p.at("cell"), t = p.at("wall"), H = p.at("height");
  GeneratedWorld g;
  World& w = g.world;
  w.bounds = Box{Vec3::Zero(), Vec3(nx * c, ny * c, H)};
  const double z = 0.5 * H;
  w.start = Vec3(0.5 * c, 0.5 * c, z);
  // open_x[j][i]: no wall between cells (i, j) and (i + 1, j); open_y[j][i]: none between (i, j) and (i, j + 1).
  std::vector<std::vector<bool>> open_x(ny, std::vector<bool>(nx, false)), open_y(ny, std::vector<bool>(nx, false));
  std::vector<bool> seen(static_cast<std::size_t>(nx * ny), false);
  std::vector<int> stack{0};
  seen[0] = true;
  while (!stack.empty()) {  // depth-first backtracker: a random spanning tree of the cells
    const int cur = stack.back(), i = cur % nx, j = cur / nx;
    int options[4], count = 0;
    const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], bj = j + dj[k];
      if (a >= 0 && a < nx && bj >= 0 && bj < ny && !seen[static_cast<std::size_t>(bj * nx + a)]) options[count++] = k;
    }
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[rng() % static_cast<std::uint64_t>(count)];
    const int a = i + di[k], bj = j + dj[k];
    if (dj[k] == 0)
      open_x[j][std::min(i, a)] = true;
    else
      open_y[std::min(j, bj)][i] = true;
    seen[static_cast<std::size_t>(bj * nx + a)] = true;
    stack.push_back(bj * nx + a);
  }
  Builder b(w, H);
  const double h = 0.5 * t;
  auto box = [&](double x0, double y0, double x1, double y1) { b.block(x0, y0, x1, y1); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      g.places.emplace_back((i + 0.5) * c, (j + 0.5) * c, z);
      if (i + 1 < nx && !open_x[j][i] && !(uniform01(rng) < p.at("loops")))
        box((i + 1) * c - h, j * c - h, (i + 1) * c + h, (j + 1) * c + h);
      if (j + 1 < ny && !open_y[j][i] && !(uniform01(rng) < p.at("loops")))
        box(i * c - h, (j + 1) * c - h, (i + 1) * c + h, (j + 1) * c + h);
    }
  b.enclose();
  return g;
}

Result<GeneratedWorld> makeForestWorld(const std::map<std::string, double>& p, std::uint64_t seed) {
  ForestConfig cfg;
  cfg.size_x = p.at("size_x");
  cfg.size_y = p.at("size_y");
  cfg.size_z = p.at("height");
  cfg.density_per_m2 = p.at("density");
  cfg.min_gap = p.at("min_gap");
  cfg.radius_min = p.at("radius_min");
  cfg.radius_max = p.at("radius_max");
  cfg.clearing_radius = 2.0;
  cfg.start_z = 0.5 * cfg.size_z;
  if (cfg.radius_max < cfg.radius_min) return Error{"must be at least radius_min", "radius_max"};
  if (Status s = cfg.validate(); !s) return s.error();
  GeneratedWorld g;
  g.world = makeForest(cfg, seed);
  // Every point of a 2 m grid 0.5 m clear of the trunks and the faces: the gaps (at least min_gap) let the body
  // through everywhere.
  for (double x = 1.0; x < cfg.size_x - 0.5; x += 2.0)
    for (double y = 1.0; y < cfg.size_y - 0.5; y += 2.0) {
      const Vec3 q(x, y, cfg.start_z);
      if (std::all_of(g.world.cylinders.begin(), g.world.cylinders.end(),
                      [&](const Cylinder& cyl) { return distanceToCylinder(q, cyl) >= 0.5; }))
        g.places.push_back(q);
    }
  return g;
}

Result<GeneratedWorld> makeOffice(const std::map<std::string, double>& p, std::mt19937_64& rng) {
  const double X = p.at("size_x"), cw = p.at("corridor_width"), rd = p.at("room_depth");
  const double cd = p.at("central_depth"), rw = p.at("room_width"), H = p.at("height");
  const double dmin = p.at("door_min"), dmax = p.at("door_max");
  if (dmax < dmin) return Error{"must be at least door_min", "door_max"};
  if (Status s = fitsDoor(std::min(rw, X - 2.0 * cw), dmax, "room_width"); !s) return s.error();
  if (Status s = fitsDoor(rd, dmax, "room_depth"); !s) return s.error();
  const bool two_rows = cd >= 6.0;
  if (Status s = fitsDoor(two_rows ? 0.5 * cd : cd, dmax, "central_depth"); !s) return s.error();
  const double Y = 2.0 * rd + 2.0 * cw + cd;
  const double south = rd, block0 = rd + cw, block1 = rd + cw + cd, north = rd + 2.0 * cw + cd;
  GeneratedWorld g;
  World& w = g.world;
  w.bounds = Box{Vec3::Zero(), Vec3(X, Y, H)};
  w.start = Vec3(0.5 * cw, 0.5 * Y, kStartZ);
  Builder b(w, H);
  b.enclose();
  const int max_cabinets = static_cast<int>(p.at("cabinets"));
  // Cabinets 0.6 m deep stand against the wall at back_y, inside the room [x0, x1] (facing +dir).
  auto cabinets = [&](double x0, double x1, double back_y, double dir) {
    const int n = static_cast<int>(rng() % static_cast<std::uint64_t>(max_cabinets + 1));
    for (int k = 0; k < n; ++k) {
      const double len = uniform(rng, 0.8, std::min(1.6, x1 - x0 - kWall));
      const double cx = uniform(rng, x0 + 0.5 * kWall + 0.5 * len, x1 - 0.5 * kWall - 0.5 * len);
      const double face = back_y + dir * (0.5 * kWall + 0.6);
      b.block(cx - 0.5 * len, std::min(back_y, face), cx + 0.5 * len, std::max(back_y, face));
    }
  };
  // A row of rooms between wall_y (doors) and back_y, over [x0, x1].
  auto row = [&](double x0, double x1, double wall_y, double back_y, std::vector<Gap>& gaps, bool furnish) {
    const std::vector<double> x = cuts(rng, x0, x1, rw);
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      gaps.push_back(door(rng, x[i], x[i + 1], dmin, dmax));
      g.doors.push_back({Eigen::Vector2d(gaps.back().centre, wall_y), gaps.back().width});
      const double dir = wall_y > back_y ? 1.0 : -1.0;
      g.places.emplace_back(0.5 * (x[i] + x[i + 1]), 0.5 * (wall_y + back_y) + dir * 0.3, kStartZ);
      if (furnish && max_cabinets > 0) cabinets(x[i], x[i + 1], back_y, dir);
      if (i + 1 < x.size() - 1) b.wallY(x[i + 1], std::min(wall_y, back_y), std::max(wall_y, back_y));
    }
  };
  std::vector<Gap> south_gaps, north_gaps, block_south, block_north;
  row(0.0, X, south, 0.0, south_gaps, true);
  row(0.0, X, north, Y, north_gaps, true);
  if (two_rows) {
    const double mid = 0.5 * (block0 + block1);
    row(cw, X - cw, block0, mid, block_south, true);
    row(cw, X - cw, block1, mid, block_north, true);
    b.wallX(mid, cw, X - cw);
  } else {
    // One row spanning the block: each room's door opens on the south or north leg, some on both.
    const std::vector<double> x = cuts(rng, cw, X - cw, rw);
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      const double u = uniform01(rng);
      if (u < 0.65) {
        block_south.push_back(door(rng, x[i], x[i + 1], dmin, dmax));
        g.doors.push_back({Eigen::Vector2d(block_south.back().centre, block0), block_south.back().width});
      }
      if (u >= 0.35) {
        block_north.push_back(door(rng, x[i], x[i + 1], dmin, dmax));
        g.doors.push_back({Eigen::Vector2d(block_north.back().centre, block1), block_north.back().width});
      }
      g.places.emplace_back(0.5 * (x[i] + x[i + 1]), 0.5 * (block0 + block1), kStartZ);
      if (i + 2 < x.size()) b.wallY(x[i + 1], block0, block1);
    }
  }
  b.wallX(south, 0.0, X, south_gaps);
  b.wallX(north, 0.0, X, north_gaps);
  b.wallX(block0, cw, X - cw, block_south);
  b.wallX(block1, cw, X - cw, block_north);
  b.wallY(cw, block0, block1);
  b.wallY(X - cw, block0, block1);
  for (const double x : {0.5 * cw, 0.5 * X, X - 0.5 * cw})
    for (const double y : {0.5 * (south + block0), 0.5 * (block1 + north)}) g.places.emplace_back(x, y, kStartZ);
  return g;
}

Result<GeneratedWorld> makeWarehouse(const std::map<std::string, double>& p, std::mt19937_64& rng) {
  const double X = p.at("size_x"), Y = p.at("size_y"), aisle = p.at("aisle"), rd = p.at("rack_depth");
  const double E = p.at("end_aisle"), gap = p.at("gap"), H = p.at("height");
  const int crossings = static_cast<int>(p.at("cross_aisles"));
  const int racks = static_cast<int>(std::floor((Y - aisle) / (rd + aisle)));
  if (racks < 1) return Error{"must hold one rack row and its two aisles (size_y >= 2 aisle + rack_depth)", "size_y"};
  const double span = X - 2.0 * E;
  if (span < (crossings + 1) * (gap + 1.0))
    return Error{"must leave rows at least 1 m long between cross-aisles (size_x - 2 end_aisle)", "size_x"};
  const double a = (Y - racks * rd) / (racks + 1);  // the aisle width actually left
  GeneratedWorld g;
  World& w = g.world;
  w.bounds = Box{Vec3::Zero(), Vec3(X, Y, H)};
  Builder b(w, H);
  b.enclose();
  const int start_aisle = racks / 2;
  w.start = Vec3(0.5 * E, a * (start_aisle + 0.5) + rd * start_aisle, kStartZ);
  for (int k = 0; k <= racks; ++k) {
    const double y = a * (k + 0.5) + rd * k;
    for (const double x : {0.5 * E, 0.5 * X, X - 0.5 * E}) g.places.emplace_back(x, y, kStartZ);
  }
  for (int k = 0; k < racks; ++k) {
    const double y0 = a * (k + 1) + rd * k, y1 = y0 + rd;
    const double part = span / (crossings + 1);
    double from = E;
    for (int c = 1; c <= crossings; ++c) {
      const double centre = E + c * part + uniform(rng, -0.15, 0.15) * (part - gap - 1.0);
      b.block(from, y0, centre - 0.5 * gap, y1);
      g.places.emplace_back(centre, 0.5 * (y0 + y1), kStartZ);
      from = centre + 0.5 * gap;
    }
    b.block(from, y0, X - E, y1);
    if (p.at("pillars") > 0.0)
      for (const double x : {0.5 * E, X - 0.5 * E}) {
        const double yc = 0.5 * (y0 + y1);
        b.block(x - 0.2, yc - 0.2, x + 0.2, yc + 0.2);
      }
  }
  return g;
}

Result<double> parseNumber(const std::string& text, const std::string& key) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v))
    return Error{"'" + text + "' is not a finite number", key};
  return v;
}

}  // namespace

std::vector<std::string> generatedKindNames() {
  std::vector<std::string> out;
  for (const KindInfo& k : kKinds) out.emplace_back(k.name);
  return out;
}

const std::vector<GeneratorParam>& generatorParams(GeneratedKind kind) { return *info(kind).params; }

std::string generatedKindDescription(GeneratedKind kind) {
  const KindInfo& k = info(kind);
  std::string out = k.description;
  out += "; keys: seed";
  for (const GeneratorParam& p : *k.params) out += std::string(", ") + p.name;
  return out;
}

bool isGeneratedWorldName(const std::string& name) { return name.rfind("gen:", 0) == 0; }

Result<GeneratorSpec> parseGeneratedWorldName(const std::string& name) {
  if (!isGeneratedWorldName(name)) return Error{"a generated world's name starts with gen:", "world " + name};
  const std::string rest = name.substr(4);
  const std::size_t colon = rest.find(':');
  const std::string kind_name = rest.substr(0, colon);
  GeneratorSpec spec;
  const KindInfo* kind = nullptr;
  std::string kinds;
  for (const KindInfo& k : kKinds) {
    if (kind_name == k.name) kind = &k;
    kinds += (kinds.empty() ? "" : ", ") + std::string(k.name);
  }
  if (!kind) return Error{"unknown kind '" + kind_name + "' (known: " + kinds + ")", "world " + name};
  spec.kind = kind->kind;
  if (colon == std::string::npos) return spec;
  const std::string list = rest.substr(colon + 1);
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    const std::string item = list.substr(pos, comma - pos);
    pos = comma + 1;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) return Error{"expected key=value, got '" + item + "'", "world " + name};
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    const std::string where = "world " + name + ": " + key;
    if (key == "seed") {
      if (spec.seed) return Error{"given twice", where};
      std::uint64_t seed = 0;
      const char* end = value.data() + value.size();
      const auto [last, ec] = std::from_chars(value.data(), end, seed);
      if (value.empty() || ec != std::errc{} || last != end)
        return Error{"must be a non-negative integer of at most 2^64 - 1, got '" + value + "'", where};
      spec.seed = seed;
      continue;
    }
    const auto param = std::find_if(kind->params->begin(), kind->params->end(),
                                    [&](const GeneratorParam& p) { return key == p.name; });
    if (param == kind->params->end()) {
      std::string keys = "seed";
      for (const GeneratorParam& p : *kind->params) keys += std::string(", ") + p.name;
      return Error{"unknown key for " + kind_name + " (known: " + keys + ")", where};
    }
    if (spec.given.count(key)) return Error{"given twice", where};
    auto v = parseNumber(value, where);
    if (!v.ok()) return v.error();
    if (v.value() < param->lo || v.value() > param->hi || (param->integer && v.value() != std::floor(v.value())))
      return Error{"must be " + std::string(param->integer ? "an integer " : "") + "in [" + format(param->lo) + ", " +
                       format(param->hi) + "] (" + param->doc + "), got " + value,
                   where};
    spec.given[key] = v.value();
  }
  return spec;
}

Result<GeneratedWorld> generateWorld(const GeneratorSpec& spec, std::uint64_t seed_default) {
  const KindInfo& k = info(spec.kind);
  const std::uint64_t seed = spec.seed.value_or(seed_default);
  const std::map<std::string, double> params = resolve(k, spec.given, seed);
  std::mt19937_64 rng = seededRng(seed, k.stream + 1);
  auto build = [&]() -> Result<GeneratedWorld> {
    switch (spec.kind) {
      case GeneratedKind::Rooms: return makeRooms(params, rng);
      case GeneratedKind::Maze: return makeMaze(params, rng);
      case GeneratedKind::Forest: return makeForestWorld(params, seed);
      case GeneratedKind::Office: return makeOffice(params, rng);
      case GeneratedKind::Warehouse: return makeWarehouse(params, rng);
    }
    return Error{"unknown kind", "world"};
  };
  Result<GeneratedWorld> made = build();
  std::string name = std::string("gen:") + k.name + ":seed=" + std::to_string(seed);
  for (const auto& [key, v] : spec.given) name += "," + key + "=" + format(v);
  if (!made.ok()) return Error{made.error().message, "world " + name + ": " + made.error().where};
  GeneratedWorld g = std::move(made).value();
  g.world.name = name;
  g.params = params;
  OMNITOPO_ENSURES("SIM-9", g.world.validate().ok() && checkStartClear(g.world, 0.15).ok());
  for (const Doorway& d : g.doors)
    OMNITOPO_ENSURES("SIM-9", d.width >= params.at("door_min") && d.width <= params.at("door_max"));
  return g;
}

Result<GeneratedWorld> generateWorld(const std::string& name, std::uint64_t seed) {
  auto spec = parseGeneratedWorldName(name);
  if (!spec.ok()) return spec.error();
  return generateWorld(spec.value(), seed);
}

}  // namespace omnitopo::sim
