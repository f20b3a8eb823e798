#include "omnitopo/app/explore/run_config.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "omnitopo/app/explore/config_tree.h"
#include "omnitopo/perception/yaml_fields.h"

namespace omnitopo::explore {

using config::Node;

Status SimConfig::validate() const {
  if (!(std::isfinite(max_sim_time_s) && max_sim_time_s > 0.0)) return Error{"must be positive", "sim.max_sim_time_s"};
  if (!(std::isfinite(physics_step_s) && physics_step_s > 0.0 && physics_step_s <= 0.1))
    return Error{"must be in (0, 0.1] seconds", "sim.physics_step_s"};
  if (!(std::isfinite(progress_period_s) && progress_period_s > 0.0))
    return Error{"must be positive", "sim.progress_period_s"};
  return Ok{};
}

void RunConfig::setSeed(std::uint64_t seed) {
  sensor.seed = seed;
  depth.stereo.render.seed = seed;
  explorer.global.seed = seed;
  dense.seed = seed;
}

namespace {

/// A run config is a page of keys; anything this large is not one.
constexpr std::size_t kMaxRunConfigBytes = std::size_t{1} << 20;

// A part's error with the part's key in front of its field, unless it names the part already.
Status within(const std::string& part, Status s) {
  if (s) return s;
  Error e = s.error();
  if (e.where.rfind(part + ".", 0) != 0) e.where = part + "." + e.where;
  return e;
}
}  // namespace

Status RunConfig::validate() const {
  if (Status s = within("sim", sim.validate()); !s) return s;
  if (Status s = within("ground_truth", ground_truth.validate()); !s) return s;
  if (Status s = within("sensor", sensor.validate()); !s) return s;
  if (Status s = within("vehicle", vehicle.validate()); !s) return s;
  if (Status s = within("explorer", explorer.validate(vehicle)); !s) return s;
  if (Status s = within("dense", dense.validate()); !s) return s;
  if (Status s = within("depth", depth.validate()); !s) return s;
  if (explorer.graph.descriptor.d_max != sensor.d_max)
    return Error{"the descriptor's d_max " + std::to_string(explorer.graph.descriptor.d_max) +
                     " differs from the sensor's " + std::to_string(sensor.d_max) + " (it follows sensor.d_max)",
                 "sensor.d_max"};
  if (sim.physics_step_s > sensor.periodS()) return Error{"must not exceed the sensor period", "sim.physics_step_s"};
  return Ok{};
}

RunConfig defaultRunConfig() {
  RunConfig c;
  // Point-cloud maps (darpa_tunnel.pcd) are sparse surfaces: one cell per point leaves holes the coverage
  // flood fill leaks through (1578 of 1680 m³ "reachable" instead of the tunnel's 329 m³). Each point marks
  // the cells within 0.1 m instead; primitives and meshes are unaffected.
  c.ground_truth.point_radius = 0.1;
  return c;
}

namespace {

std::string joinPath(const std::string& path, const std::string& name) {
  return path.empty() ? name : path + "." + name;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == '.') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// Every declared node with its path of nodes from the root (the root excluded).
void walk(const Node& n, std::vector<const Node*>& trail,
          const std::function<void(const std::vector<const Node*>&)>& visit) {
  for (const Node& c : n.children) {
    trail.push_back(&c);
    visit(trail);
    if (c.isGroup()) walk(c, trail, visit);
    trail.pop_back();
  }
}

std::string pathOf(const std::vector<const Node*>& trail) {
  std::string p;
  for (const Node* n : trail) p = joinPath(p, n->name);
  return p;
}

bool namedAs(const Node& n, const std::string& name) {
  return n.name == name || std::find(n.aliases.begin(), n.aliases.end(), name) != n.aliases.end();
}

// The full key a validation error names: the one declared node whose name is the last part of `where` and whose
// path holds the other parts in order (by name or alias); nullopt when none or several do.
std::optional<std::string> resolveKey(const std::string& where) {
  const std::vector<std::string> parts = split(where);
  std::vector<std::string> found;
  std::vector<const Node*> trail;
  walk(config::runConfigTree(), trail, [&](const std::vector<const Node*>& t) {
    if (!namedAs(*t.back(), parts.back())) return;
    std::size_t k = 0;
    for (std::size_t i = 0; i + 1 < t.size() && k + 1 < parts.size(); ++i)
      if (namedAs(*t[i], parts[k])) ++k;
    if (k + 1 == parts.size()) found.push_back(pathOf(t));
  });
  if (found.size() != 1) return std::nullopt;
  return found.front();
}

// Full paths of the declared nodes called `name` (for the hint of an unknown key).
std::vector<std::string> nodesNamed(const std::string& name) {
  std::vector<std::string> out;
  std::vector<const Node*> trail;
  walk(config::runConfigTree(), trail, [&](const std::vector<const Node*>& t) {
    if (t.back()->name == name) out.push_back(pathOf(t));
  });
  return out;
}

struct Reader {
  std::string source;
  std::map<std::string, int> given;  // full key -> line (1-based) of the keys the text sets

  std::string at(const YAML::Mark& m, const std::string& key) const {
    return source + ":" + std::to_string(m.line + 1) + (key.empty() ? "" : ": " + key);
  }

  std::optional<Error> read(const Node& group, const YAML::Node& map, void* object, const std::string& path) {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar()) return Error{"keys must be plain words", at(kv.first.Mark(), path)};
      const std::string name = kv.first.Scalar();
      const std::string key = joinPath(path, name);
      const auto it =
          std::find_if(group.children.begin(), group.children.end(), [&](const Node& c) { return c.name == name; });
      if (it == group.children.end()) {
        std::string message = "unknown key '" + name + "'";
        const std::vector<std::string> elsewhere = nodesNamed(name);
        for (std::size_t k = 0; k < elsewhere.size(); ++k)
          message += (k == 0 ? " (did you mean " : " or ") + elsewhere[k] + (k + 1 == elsewhere.size() ? "?)" : "");
        return Error{message, at(kv.first.Mark(), key)};
      }
      if (it->isGroup()) {
        if (!kv.second.IsMap()) return Error{"'" + name + "' must be a mapping of keys", at(kv.first.Mark(), key)};
        if (auto e = read(*it, kv.second, it->enter(object), key)) return e;
        continue;
      }
      if (auto message = it->read(object, kv.second)) return Error{*message, at(kv.second.Mark(), key)};
      given[key] = kv.first.Mark().line + 1;
    }
    return std::nullopt;
  }

  // A validation error named by the user's key, with its line when the text set it.
  Error located(const Error& e) const {
    const std::optional<std::string> key = resolveKey(e.where);
    if (!key) return Error{e.message, source + ": " + e.where};
    const auto it = given.find(*key);
    if (it == given.end()) return Error{e.message + " (" + *key + " was not set in the file)", source + ": " + *key};
    return Error{e.message, source + ":" + std::to_string(it->second) + ": " + *key};
  }
};

void printGroup(const Node& group, const void* object, int depth, std::ostringstream& out) {
  const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
  for (const Node& c : group.children) {
    if (c.isGroup()) {
      out << indent << "# " << c.doc << "\n" << indent << c.name << ":\n";
      printGroup(c, c.enter(const_cast<void*>(object)), depth + 1, out);
      continue;
    }
    out << indent << c.name << ": " << c.text(object) << "  #";
    if (!c.unit.empty()) out << " [" << c.unit << "]";
    if (!c.choices.empty()) {
      out << " {";
      for (std::size_t k = 0; k < c.choices.size(); ++k) out << (k ? ", " : "") << c.choices[k];
      out << "}";
    }
    out << " " << c.doc << "\n";
  }
}

nlohmann::json groupJson(const Node& group, const void* object) {
  nlohmann::json j = nlohmann::json::object();
  for (const Node& c : group.children)
    j[c.name] = c.isGroup() ? groupJson(c, c.enter(const_cast<void*>(object))) : c.json(object);
  return j;
}

}  // namespace

Result<RunConfig> parseRunConfig(const std::string& yaml_text, const std::string& source, RunConfig cfg) {
  Result<YAML::Node> loaded = perception::detail::loadYaml(yaml_text, source, kMaxRunConfigBytes);
  if (!loaded) return loaded.error();
  const YAML::Node& root = loaded.value();
  Reader reader{source, {}};
  if (!root.IsNull()) {
    if (!root.IsMap()) return Error{"the config must be a mapping of sections", source};
    if (auto e = reader.read(config::runConfigTree(), root, &cfg, "")) return *e;
  }
  // The key of every validation error is found from its name: each key given must be found again by its path.
  for (const auto& [key, line] : reader.given) OMNITOPO_ENSURES("EXPL-9", resolveKey(key) == key);
  // The descriptor sees what the sensor returns.
  cfg.explorer.graph.descriptor.d_max = cfg.sensor.d_max;
  if (Status s = cfg.validate(); !s) return reader.located(s.error());
  return cfg;
}

Result<RunConfig> loadRunConfig(const std::string& path, RunConfig base) {
  std::ifstream in(path);
  if (!in) return Error{"cannot open the config file", path};
  std::stringstream ss;
  ss << in.rdbuf();
  return parseRunConfig(ss.str(), path, std::move(base));
}

std::string printRunConfig(const RunConfig& cfg) {
  std::ostringstream out;
  out << "# omnitopo run config: every key with its value, [unit], {choices} and meaning. Every key is optional;\n"
         "# a file sets only what differs from the defaults (omnitopo explore --config FILE).\n";
  printGroup(config::runConfigTree(), &cfg, 0, out);
  return out.str();
}

nlohmann::json runConfigJson(const RunConfig& cfg) { return groupJson(config::runConfigTree(), &cfg); }

}  // namespace omnitopo::explore
