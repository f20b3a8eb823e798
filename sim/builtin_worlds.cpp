#include "omnitopo/sim/builtin_worlds.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "omnitopo/sim/random.h"

namespace omnitopo::sim {

namespace {
bool positive(double v) { return v > 0.0 && std::isfinite(v); }

Passage passage(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width, double z_max) {
  return Passage{a, b, 0.5 * width, 0.0, z_max};
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i)
    i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}
}  // namespace

Status TunnelConfig::validate() const {
  if (!positive(size_x)) return Error{"must be positive", "size_x"};
  if (!positive(size_y)) return Error{"must be positive", "size_y"};
  if (!positive(size_z)) return Error{"must be positive", "size_z"};
  if (junctions_x < 1 || junctions_x > 100) return Error{"must be in 1..100", "junctions_x"};
  if (junctions_y < 1 || junctions_y > 100) return Error{"must be in 1..100", "junctions_y"};
  if (!positive(width_min)) return Error{"must be positive", "width_min"};
  if (!(width_max >= width_min) || !std::isfinite(width_max)) return Error{"must be >= width_min", "width_max"};
  if (size_x / junctions_x < width_max + 1.0)
    return Error{"junction spacing size_x / junctions_x must exceed width_max + 1 m", "junctions_x"};
  if (size_y / junctions_y < width_max + 1.0)
    return Error{"junction spacing size_y / junctions_y must exceed width_max + 1 m", "junctions_y"};
  if (!(loop_probability >= 0.0 && loop_probability <= 1.0)) return Error{"must be in [0, 1]", "loop_probability"};
  if (dead_ends < 0 || dead_ends > 1000) return Error{"must be in 0..1000", "dead_ends"};
  if (!(start_z > 0.0 && start_z < size_z)) return Error{"must be inside (0, size_z)", "start_z"};
  return Ok{};
}

Status ForestConfig::validate() const {
  if (!positive(size_x)) return Error{"must be positive", "size_x"};
  if (!positive(size_y)) return Error{"must be positive", "size_y"};
  if (!positive(size_z)) return Error{"must be positive", "size_z"};
  if (!(density_per_m2 >= 0.0 && density_per_m2 <= 1.0))
    return Error{"must be in [0, 1] trunks per m^2", "density_per_m2"};
  if (!positive(radius_min)) return Error{"must be positive", "radius_min"};
  if (!(radius_max >= radius_min) || !std::isfinite(radius_max)) return Error{"must be >= radius_min", "radius_max"};
  if (!(min_gap >= 0.0) || !std::isfinite(min_gap)) return Error{"must be >= 0", "min_gap"};
  if (!(clearing_radius >= 0.0) || !std::isfinite(clearing_radius)) return Error{"must be >= 0", "clearing_radius"};
  if (!(start_z > 0.0 && start_z < size_z)) return Error{"must be inside (0, size_z)", "start_z"};
  return Ok{};
}

TunnelConfig tunnelOfLength(double length_m) {
  OMNITOPO_EXPECTS("SIM-7", std::isfinite(length_m) && length_m >= 10.0);
  TunnelConfig cfg;
  cfg.size_x = length_m;
  cfg.junctions_x = std::max(1, static_cast<int>(std::lround(length_m / 20.0)));
  return cfg;
}

World makeTunnel(const TunnelConfig& cfg, std::uint64_t seed) {
  OMNITOPO_EXPECTS("SIM-7", cfg.validate().ok());
  std::mt19937_64 rng = seededRng(seed, 0x7475'6e6eULL);
  World w;
  w.name = "tunnel";
  w.solid = true;
  w.bounds = Box{Vec3::Zero(), Vec3(cfg.size_x, cfg.size_y, cfg.size_z)};
  const int nx = cfg.junctions_x;
  const int ny = cfg.junctions_y;
  const double sx = cfg.size_x / nx;
  const double sy = cfg.size_y / ny;
  const double keep_in = 0.5 * cfg.width_max + 0.5;  // a corridor never reaches the side faces of the bounds
  auto clampXY = [&](Eigen::Vector2d p) {
    p.x() = std::clamp(p.x(), keep_in, cfg.size_x - keep_in);
    p.y() = std::clamp(p.y(), keep_in, cfg.size_y - keep_in);
    return p;
  };
  std::vector<Eigen::Vector2d> node;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double jx = uniform(rng, -0.25, 0.25) * sx;
      const double jy = uniform(rng, -0.25, 0.25) * sy;
      node.push_back(clampXY(Eigen::Vector2d((i + 0.5) * sx + jx, (j + 0.5) * sy + jy)));
    }
  struct Edge {
    int a, b;
  };
  std::vector<Edge> edges;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) edges.push_back({j * nx + i, j * nx + i + 1});
      if (j + 1 < ny) edges.push_back({j * nx + i, (j + 1) * nx + i});
    }
  for (std::size_t i = edges.size(); i > 1; --i) std::swap(edges[i - 1], edges[rng() % i]);  // Fisher-Yates
  std::vector<int> parent(node.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto addCorridor = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double width = uniform(rng, cfg.width_min, cfg.width_max);
    const Eigen::Vector2d ab = b - a;
    const Eigen::Vector2d normal(-ab.y(), ab.x());
    const Eigen::Vector2d bend = clampXY(0.5 * (a + b) + uniform(rng, -0.25, 0.25) * normal);
    w.passages.push_back(passage(a, bend, width, cfg.size_z));
    w.passages.push_back(passage(bend, b, width, cfg.size_z));
  };
  for (const Edge& e : edges) {  // Kruskal on a shuffled edge list: a random spanning tree, plus some loops
    const int ra = findRoot(parent, e.a);
    const int rb = findRoot(parent, e.b);
    const double u = uniform01(rng);
    if (ra != rb) {
      parent[static_cast<std::size_t>(ra)] = rb;
      addCorridor(node[static_cast<std::size_t>(e.a)], node[static_cast<std::size_t>(e.b)]);
    } else if (u < cfg.loop_probability) {
      addCorridor(node[static_cast<std::size_t>(e.a)], node[static_cast<std::size_t>(e.b)]);
    }
  }
  for (int k = 0; k < cfg.dead_ends; ++k) {
    const Eigen::Vector2d& from = node[rng() % node.size()];
    const double angle = uniform(rng, 0.0, 2.0 * 3.14159265358979323846);
    const double length = uniform(rng, 0.3, 0.6) * std::min(sx, sy);
    const Eigen::Vector2d to = clampXY(from + length * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    w.passages.push_back(passage(from, to, uniform(rng, cfg.width_min, cfg.width_max), cfg.size_z));
  }
  const Eigen::Vector2d s = node[static_cast<std::size_t>((ny / 2) * nx)];  // the junction at the west end
  w.start = Vec3(s.x(), s.y(), cfg.start_z);
  return w;
}

World makeForest(const ForestConfig& cfg, std::uint64_t seed) {
  OMNITOPO_EXPECTS("SIM-7", cfg.validate().ok());
  std::mt19937_64 rng = seededRng(seed, 0x666f'7265ULL);
  World w;
  w.name = "forest";
  w.bounds = Box{Vec3::Zero(), Vec3(cfg.size_x, cfg.size_y, cfg.size_z)};
  w.start = Vec3(0.5 * cfg.size_x, 0.5 * cfg.size_y, cfg.start_z);
  const auto target = static_cast<std::size_t>(std::llround(cfg.density_per_m2 * cfg.size_x * cfg.size_y));
  for (std::size_t attempt = 0; attempt < 100 * target + 100 && w.cylinders.size() < target; ++attempt) {
    Cylinder c;
    c.center = Eigen::Vector2d(uniform(rng, 0.0, cfg.size_x), uniform(rng, 0.0, cfg.size_y));
    c.radius = uniform(rng, cfg.radius_min, cfg.radius_max);
    c.z_min = -1.0;
    c.z_max = cfg.size_z + 2.0;
    if ((c.center - w.start.head<2>()).norm() < cfg.clearing_radius + c.radius) continue;
    bool ok = true;
    for (const Cylinder& o : w.cylinders)
      if ((o.center - c.center).norm() < o.radius + c.radius + cfg.min_gap) {
        ok = false;
        break;
      }
    if (ok) w.cylinders.push_back(c);
  }
  return w;
}

World makeCorridor() {
  World w;
  w.name = "corridor";
  w.solid = true;
  w.bounds = Box{Vec3::Zero(), Vec3(10.0, 4.0, 2.5)};
  w.start = Vec3(1.0, 1.0, 1.2);
  w.passages.push_back(passage({0.8, 1.0}, {7.8, 1.0}, 1.4, 2.5));        // main corridor, 1.4 m wide
  w.passages.push_back(passage({7.8, 1.0}, {7.8, 3.2}, 1.4, 2.5));        // the bend, ending in a dead end
  w.free_boxes.push_back(Box{Vec3(2.0, 2.3, 0.0), Vec3(5.0, 3.8, 2.5)});  // side room
  w.free_boxes.push_back(Box{Vec3(3.1, 1.5, 0.0), Vec3(3.9, 2.4, 2.5)});  // its 0.8 m door
  return w;
}

std::vector<std::string> builtinWorldNames() { return {"corridor", "forest", "tunnel"}; }

std::string builtinWorldDescription(const std::string& name) {
  if (name == "corridor")
    return "10 x 4 x 2.5 m corridor with one bend and a side room behind a 0.8 m door (for quick tests)";
  if (name == "forest")
    return "50 x 50 x 2 m forest: about 100 vertical trunks (0.04 per m^2), start in a 3 m clearing";
  if (name == "tunnel")
    return "120 x 53 x 3 m subterranean tunnel network: corridors 2-5 m wide, branches, bends, loops, dead ends";
  return "";
}

Result<World> makeBuiltinWorld(const std::string& name, std::uint64_t seed) {
  World w;
  if (name == "corridor") {
    w = makeCorridor();
  } else if (name == "forest") {
    w = makeForest(ForestConfig{}, seed);
  } else if (name == "tunnel") {
    w = makeTunnel(TunnelConfig{}, seed);
  } else {
    std::string known;
    for (const std::string& n : builtinWorldNames()) known += (known.empty() ? "" : ", ") + n;
    return Error{"unknown built-in world '" + name + "' (known: " + known + ")", "world"};
  }
  OMNITOPO_ENSURES("SIM-7", w.validate().ok() && checkStartClear(w, 0.15).ok());
  return w;
}

}  // namespace omnitopo::sim
