#include "omnitopo/sim/world_yaml.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "omnitopo/perception/yaml_fields.h"
#include "omnitopo/sim/pcd.h"
#include "omnitopo/sim/stl.h"

namespace omnitopo::sim {

namespace {

/// Thrown inside the parser and turned into an Error at the top: keeps the field checks short.
struct ParseError {
  Error error;
};

class Parser {
 public:
  Parser(std::string source, std::string base_dir, const WorldLoadConfig& cfg)
      : source_(std::move(source)), base_dir_(std::move(base_dir)), cfg_(cfg) {}

  World parse(const YAML::Node& root) {
    World world;
    if (!root.IsMap()) fail(root, "world", "the document must be a map with bounds and start");
    checkKeys(root, "world", {"name", "bounds", "start", "map", "obstacles"});
    if (const YAML::Node n = root["name"]) world.name = scalar(n, "name");
    const YAML::Node bounds = required(root, "bounds", "world");
    if (!bounds.IsMap()) fail(bounds, "bounds", "expected a map {min: [x, y, z], max: [x, y, z]}");
    checkKeys(bounds, "bounds", {"min", "max"});
    world.bounds.min = vec3(required(bounds, "min", "bounds"), "bounds.min");
    world.bounds.max = vec3(required(bounds, "max", "bounds"), "bounds.max");
    const YAML::Node start = required(root, "start", "world");
    world.start = vec3(start, "start");
    if (Status s = world.validate(); !s)
      fail(s.error().where == "start" ? start : bounds, s.error().where, s.error().message);
    if (const YAML::Node map = root["map"]) parseMap(map, world);
    if (const YAML::Node obstacles = root["obstacles"]) parseObstacles(obstacles, world);
    if (const std::optional<StartConflict> c = findStartConflict(world, cfg_.vehicle_radius)) {
      std::ostringstream os;
      os << "start is inside or within the vehicle radius " << cfg_.vehicle_radius << " m of " << c->describe();
      if (c->kind == StartConflict::Kind::Box) os << " (obstacle at " << box_marks_[c->index] << ")";
      if (c->kind == StartConflict::Kind::Cylinder) os << " (obstacle at " << cylinder_marks_[c->index] << ")";
      if (c->kind == StartConflict::Kind::Point || c->kind == StartConflict::Kind::Triangle) os << " of the map file";
      os << ", distance " << c->distance << " m";
      fail(start, "start", os.str());
    }
    return world;
  }

 private:
  std::string at(const YAML::Node& node) const {
    const YAML::Mark m = node.Mark();
    if (m.is_null()) return source_;
    return source_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& message) const {
    throw ParseError{Error{"field '" + field + "': " + message, at(node)}};
  }
  void checkKeys(const YAML::Node& map, const std::string& field, std::initializer_list<const char*> allowed) {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) fail(kv.first, field, "keys must be plain words");
      const std::string key = kv.first.Scalar();
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(kv.first, field, "unknown key '" + key.substr(0, 64) + "' (allowed: " + list + ")");
      }
    }
  }
  YAML::Node required(const YAML::Node& map, const char* key, const std::string& parent) {
    const YAML::Node n = map[key];
    if (!n) fail(map, parent + "." + key, "missing");
    return n;
  }
  std::string scalar(const YAML::Node& n, const std::string& field) {
    if (!n.IsScalar()) fail(n, field, "expected a single value");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const std::string& field) {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(n, field, "expected a number");
    if (!std::isfinite(v)) fail(n, field, "expected a finite number");
    return v;
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& field, std::size_t count) {
    if (!n.IsSequence() || n.size() != count)
      fail(n, field, "expected a sequence of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(number(n[i], field + "[" + std::to_string(i) + "]"));
    return out;
  }
  Vec3 vec3(const YAML::Node& n, const std::string& field) {
    const std::vector<double> v = numbers(n, field, 3);
    return Vec3(v[0], v[1], v[2]);
  }

  void parseMap(const YAML::Node& map, World& world) {
    if (!map.IsMap()) fail(map, "map", "expected a map {file: PATH, scale: s, transform: 4x4}");
    checkKeys(map, "map", {"file", "scale", "transform"});
    const YAML::Node file = required(map, "file", "map");
    const std::string name = scalar(file, "map.file");
    double scale = 1.0;
    if (const YAML::Node s = map["scale"]) {
      scale = number(s, "map.scale");
      if (!(scale > 0.0)) fail(s, "map.scale", "must be positive");
    }
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    if (const YAML::Node t = map["transform"]) {
      if (!t.IsSequence() || t.size() != 4) fail(t, "map.transform", "expected 4 rows of 4 numbers (row-major)");
      for (std::size_t r = 0; r < 4; ++r) {
        const std::vector<double> row = numbers(t[r], "map.transform[" + std::to_string(r) + "]", 4);
        for (std::size_t c = 0; c < 4; ++c) T(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = row[c];
      }
      if (T.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
        fail(t, "map.transform", "the last row must be [0, 0, 0, 1] (an affine map)");
    }
    const std::filesystem::path rel(name);
    const std::filesystem::path path = rel.is_absolute() ? rel : std::filesystem::path(base_dir_) / rel;
    const std::string ext = rel.extension().string();
    if (ext != ".pcd" && ext != ".stl" && ext != ".PCD" && ext != ".STL")
      fail(file, "map.file", "unsupported map file '" + name + "' (expected .pcd or .stl)");
    if (!cfg_.load_map) return;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) fail(file, "map.file", "map file not found: " + path.string());
    Result<std::string> bytes = readFileBytes(path.string(), cfg_.max_map_bytes);
    if (!bytes) fail(file, "map.file", bytes.error().describe());
    const auto apply = [&](const Point3f& p) -> Point3f {
      const Eigen::Vector4d h(scale * p.x(), scale * p.y(), scale * p.z(), 1.0);
      return (T * h).head<3>().cast<float>();
    };
    if (ext == ".pcd" || ext == ".PCD") {
      Result<PointCloud> cloud = parsePcd(bytes.value(), path.string());
      if (!cloud) fail(file, "map.file", "corrupt point cloud: " + cloud.error().describe());
      world.points_W = std::move(cloud.value().points);
      for (Point3f& p : world.points_W) p = apply(p);
    } else {
      Result<std::vector<Triangle>> mesh = parseStl(bytes.value(), path.string());
      if (!mesh) fail(file, "map.file", "corrupt mesh: " + mesh.error().describe());
      world.triangles_W = std::move(mesh.value());
      for (Triangle& tri : world.triangles_W)
        for (Point3f& v : tri.v) v = apply(v);
    }
    for (const Point3f& p : world.points_W)
      if (!p.allFinite()) fail(file, "map.file", "a point is not finite after scale and transform");
    for (const Triangle& tri : world.triangles_W)
      for (const Point3f& v : tri.v)
        if (!v.allFinite()) fail(file, "map.file", "a vertex is not finite after scale and transform");
  }

  void parseObstacles(const YAML::Node& list, World& world) {
    if (!list.IsSequence()) fail(list, "obstacles", "expected a sequence of {box: ...} or {cylinder: ...}");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const std::string field = "obstacles[" + std::to_string(i) + "]";
      if (!item.IsMap() || item.size() != 1) fail(item, field, "expected one of {box: ...} or {cylinder: ...}");
      checkKeys(item, field, {"box", "cylinder"});
      if (const YAML::Node box = item["box"]) {
        if (!box.IsMap()) fail(box, field + ".box", "expected {min: [x, y, z], max: [x, y, z]}");
        checkKeys(box, field + ".box", {"min", "max"});
        Box b;
        b.min = vec3(required(box, "min", field + ".box"), field + ".box.min");
        b.max = vec3(required(box, "max", field + ".box"), field + ".box.max");
        if ((b.min.array() >= b.max.array()).any())
          fail(box, field + ".box", "min must be less than max on every axis");
        world.boxes.push_back(b);
        box_marks_.push_back(at(box));
      } else {
        const YAML::Node cyl = item["cylinder"];
        if (!cyl.IsMap()) fail(cyl, field + ".cylinder", "expected {center: [x, y], radius: r, z: [zmin, zmax]}");
        checkKeys(cyl, field + ".cylinder", {"center", "radius", "z"});
        Cylinder c;
        const std::vector<double> center =
            numbers(required(cyl, "center", field + ".cylinder"), field + ".cylinder.center", 2);
        c.center = Eigen::Vector2d(center[0], center[1]);
        const YAML::Node radius = required(cyl, "radius", field + ".cylinder");
        c.radius = number(radius, field + ".cylinder.radius");
        if (!(c.radius > 0.0)) fail(radius, field + ".cylinder.radius", "must be positive");
        const YAML::Node z = required(cyl, "z", field + ".cylinder");
        const std::vector<double> zr = numbers(z, field + ".cylinder.z", 2);
        c.z_min = zr[0];
        c.z_max = zr[1];
        if (!(c.z_min < c.z_max)) fail(z, field + ".cylinder.z", "zmin must be less than zmax");
        world.cylinders.push_back(c);
        cylinder_marks_.push_back(at(cyl));
      }
    }
  }

  std::string source_;
  std::string base_dir_;
  WorldLoadConfig cfg_;
  std::vector<std::string> box_marks_;
  std::vector<std::string> cylinder_marks_;
};

}  // namespace

Status WorldLoadConfig::validate() const {
  if (!(vehicle_radius >= 0.0) || !std::isfinite(vehicle_radius))
    return Error{"must be a finite number >= 0", "vehicle_radius"};
  if (max_yaml_bytes == 0) return Error{"must be positive", "max_yaml_bytes"};
  if (max_map_bytes == 0) return Error{"must be positive", "max_map_bytes"};
  return Ok{};
}

Result<World> parseWorld(std::string_view yaml_text, const std::string& source, const std::string& base_dir,
                         const WorldLoadConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  Result<YAML::Node> root = perception::detail::loadYaml(yaml_text, source, cfg.max_yaml_bytes);
  if (!root) return root.error();
  try {
    return Parser(source, base_dir, cfg).parse(root.value());
  } catch (const ParseError& e) {
    return e.error;
  } catch (const YAML::Exception& e) {
    return Error{"malformed YAML: " + e.msg,
                 source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1)};
  }
}

Result<World> loadWorld(const std::string& yaml_path, const WorldLoadConfig& cfg) {
  Result<std::string> bytes = readFileBytes(yaml_path, cfg.max_yaml_bytes);
  if (!bytes) return bytes.error();
  const std::string dir = std::filesystem::path(yaml_path).parent_path().string();
  return parseWorld(bytes.value(), yaml_path, dir.empty() ? "." : dir, cfg);
}

}  // namespace omnitopo::sim
