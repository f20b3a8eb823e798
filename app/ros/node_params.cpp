#include "omnitopo/app/ros/node_params.h"

#include <functional>
#include <set>
#include <sstream>

namespace omnitopo::app_ros {

namespace {

struct Reader {
  const ros::NodeHandle& nh;
  NodeParams& p;
  std::optional<Error> error;

  template <class T>
  bool get(const std::string& name, T& out) {
    return nh.getParam(name, out);
  }
  void fail(const std::string& name, const std::string& what) {
    if (!error) error = Error{what, "~" + name};
  }
  void str(const std::string& n, std::string& v) {
    if (nh.hasParam(n) && !get(n, v)) fail(n, "must be a string");
  }
  void num(const std::string& n, double& v) {
    if (nh.hasParam(n) && !get(n, v)) fail(n, "must be a number");
  }
  void optNum(const std::string& n, std::optional<double>& v) {
    double x = 0.0;
    if (!nh.hasParam(n)) return;
    if (get(n, x))
      v = x;
    else
      fail(n, "must be a number");
  }
  void flag(const std::string& n, bool& v) {
    if (nh.hasParam(n) && !get(n, v)) fail(n, "must be true or false");
  }
  std::optional<std::vector<double>> list(const std::string& n, std::size_t size) {
    if (!nh.hasParam(n)) return std::nullopt;
    std::vector<double> v;
    if (!get(n, v) || v.size() != size) {
      fail(n, "must be a list of " + std::to_string(size) + " numbers");
      return std::nullopt;
    }
    return v;
  }
  void vec(const std::string& n, std::optional<Vec3>& out) {
    if (auto v = list(n, 3)) out = Vec3((*v)[0], (*v)[1], (*v)[2]);
  }
  void extrinsic(const std::string& n, Eigen::Isometry3d& T) {
    auto v = list(n, 7);
    if (!v) return;
    const Eigen::Quaterniond q((*v)[6], (*v)[3], (*v)[4], (*v)[5]);
    if (!(std::abs(q.norm() - 1.0) < 1e-3)) {
      fail(n, "the quaternion (qx qy qz qw) must have unit length");
      return;
    }
    T = Eigen::Isometry3d::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = Vec3((*v)[0], (*v)[1], (*v)[2]);
  }
  void seed(const std::string& n, std::optional<std::uint64_t>& out) {
    int s = 0;
    if (!nh.hasParam(n)) return;
    if (get(n, s) && s >= 0)
      out = static_cast<std::uint64_t>(s);
    else
      fail(n, "must be a non-negative integer");
  }
};

struct Declared {
  const char* name;
  const char* doc;
  std::function<void(Reader&)> read;
};

const std::vector<Declared>& declared() {
  static const std::vector<Declared> d = {
      {"odom_topic", "nav_msgs/Odometry of the body in world_frame (default odom)",
       [](Reader& r) { r.str("odom_topic", r.p.edge.odom_topic); }},
      {"cloud_topic", "the clouds (default cloud)", [](Reader& r) { r.str("cloud_topic", r.p.edge.cloud_topic); }},
      {"cloud_type", "PointCloud2 (default) or PointCloud",
       [](Reader& r) { r.str("cloud_type", r.p.edge.cloud_type); }},
      {"world_frame", "frame of odometry, setpoints and markers (default world)",
       [](Reader& r) { r.str("world_frame", r.p.edge.world_frame); }},
      {"cloud_frame", "the frame every cloud must be in (default body)",
       [](Reader& r) { r.str("cloud_frame", r.p.edge.cloud_frame); }},
      {"extrinsic", "[x, y, z, qx, qy, qz, qw]: the cloud frame in the body frame (default identity)",
       [](Reader& r) { r.extrinsic("extrinsic", r.p.edge.T_B_S); }},
      {"setpoint_rate_hz", "setpoints per second, 50-100 (default 50)",
       [](Reader& r) { r.num("setpoint_rate_hz", r.p.edge.setpoint_rate_hz); }},
      {"future_limit_s", "a cloud stamped this far after the newest odometry is refused (default 0.5)",
       [](Reader& r) { r.num("future_limit_s", r.p.edge.future_limit_s); }},
      {"max_gap_s", "odometry samples further apart than this are not interpolated between (default 0.1)",
       [](Reader& r) { r.num("max_gap_s", r.p.edge.pairing.max_gap_s); }},
      {"tolerance_s", "a cloud outside the odometry takes the nearest sample this near (default 0.02)",
       [](Reader& r) { r.num("tolerance_s", r.p.edge.pairing.tolerance_s); }},
      {"history_s", "odometry kept for pairing, seconds (default 2)",
       [](Reader& r) { r.num("history_s", r.p.edge.pairing.history_s); }},
      {"odometry_timeout_s", "no odometry for this long while exploring: hover (default 0.1)",
       [](Reader& r) { r.num("odometry_timeout_s", r.p.edge.watchdog.odometry_timeout_s); }},
      {"cloud_timeout_s", "no usable cloud for this long while exploring: hover (default 1)",
       [](Reader& r) { r.num("cloud_timeout_s", r.p.edge.watchdog.cloud_timeout_s); }},
      {"autostart", "explore from the first odometry, without ~start (default false)",
       [](Reader& r) { r.flag("autostart", r.p.edge.autostart); }},
      {"planner_config", "a run config YAML as `omnitopo explore --config` reads (default: the defaults)",
       [](Reader& r) { r.str("planner_config", r.p.planner.config_file); }},
      {"bounds_min", "[x, y, z] of the flight volume, world frame",
       [](Reader& r) { r.vec("bounds_min", r.p.planner.bounds_min); }},
      {"bounds_max", "[x, y, z] of the flight volume, world frame",
       [](Reader& r) { r.vec("bounds_max", r.p.planner.bounds_max); }},
      {"v_max", "m/s (default the config's, 2)", [](Reader& r) { r.optNum("v_max", r.p.planner.v_max); }},
      {"a_max", "m/s^2 (default the config's, 2)", [](Reader& r) { r.optNum("a_max", r.p.planner.a_max); }},
      {"vehicle_radius", "metres, propeller guards included (default the config's, 0.15)",
       [](Reader& r) { r.optNum("vehicle_radius", r.p.planner.vehicle_radius); }},
      {"seed", "the ATSP's seed (default the config's)", [](Reader& r) { r.seed("seed", r.p.planner.seed); }},
  };
  return d;
}

}  // namespace

Result<NodeParams> readNodeParams(const ros::NodeHandle& pnh, std::vector<std::string>& unknown) {
  NodeParams p;
  Reader r{pnh, p, std::nullopt};
  std::set<std::string> known;
  for (const Declared& d : declared()) {
    d.read(r);
    known.insert(d.name);
  }
  if (r.error) return *r.error;
  if (Status s = p.edge.validate(); !s) return Error{s.error().message, "~" + s.error().where};
  std::vector<std::string> names;
  pnh.getParamNames(names);
  const std::string prefix = pnh.getNamespace() + "/";
  for (const std::string& n : names) {
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string key = n.substr(prefix.size(), n.find('/', prefix.size()) - prefix.size());
    if (!known.count(key)) unknown.push_back("~" + key);
  }
  return p;
}

std::string describeNodeParams() {
  std::ostringstream out;
  for (const Declared& d : declared()) out << "~" << d.name << ": " << d.doc << "\n";
  return out.str();
}

}  // namespace omnitopo::app_ros
