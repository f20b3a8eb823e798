#include "omnitopo/perception/kalibr_camchain.h"

#include <map>

#include "omnitopo/core/contract.h"
#include "omnitopo/perception/double_sphere_model.h"
#include "omnitopo/perception/kannala_brandt_model.h"
#include "omnitopo/perception/mei_model.h"
#include "omnitopo/perception/pinhole_model.h"
#include "omnitopo/perception/yaml_fields.h"

namespace omnitopo::perception {

namespace {

using detail::FieldReader;
using detail::ParseError;

struct CameraEntry {
  Camera camera;
  std::optional<Eigen::Matrix4d> T_cam_imu;
  std::optional<Eigen::Matrix4d> T_cn_cnm1;
  YAML::Node node;
};

class CamchainParser {
 public:
  CamchainParser(std::string source, const KalibrReadOptions& options) : r_(std::move(source)), options_(options) {}

  Rig parse(const YAML::Node& root) {
    if (!root.IsMap() || root.size() == 0) r_.fail(root, "camchain", "the document must be a map cam0, cam1, ...");
    std::map<int, YAML::Node> by_index;
    for (const auto& kv : root) {
      if (!kv.first.IsScalar()) r_.fail(kv.first, "camchain", "keys must be cam0, cam1, ...");
      const std::string key = kv.first.Scalar();
      int index = -1;
      if (key.size() > 3 && key.size() <= 5 && key.compare(0, 3, "cam") == 0 &&
          key.find_first_not_of("0123456789", 3) == std::string::npos)
        index = std::stoi(key.substr(3));
      if (index < 0 || index > 63)
        r_.fail(kv.first, key.substr(0, 64), "expected a key cam0, cam1, ... (at most cam63)");
      if (!by_index.emplace(index, kv.second).second) r_.fail(kv.first, key, "camera named twice");
    }
    std::vector<CameraEntry> entries;
    for (const auto& [index, node] : by_index) {
      const std::string name = "cam" + std::to_string(index);
      if (index != static_cast<int>(entries.size()))
        r_.fail(node, name,
                "cameras must be numbered cam0, cam1, ... without gaps (cam" + std::to_string(entries.size()) +
                    " is missing)");
      entries.push_back(parseCamera(node, name));
    }
    Rig rig;
    const bool all_imu = options_.extrinsics == KalibrExtrinsics::Auto &&
                         std::all_of(entries.begin(), entries.end(), [](const CameraEntry& e) { return e.T_cam_imu; });
    if (all_imu) {
      rig.body_frame = "imu";
      for (CameraEntry& e : entries) {
        e.camera.T_B_C = Eigen::Isometry3d(*e.T_cam_imu).inverse();
        OMNITOPO_ENSURES("CALIB-2", (e.camera.T_B_C.matrix() * *e.T_cam_imu).isIdentity(1e-9));
      }
    } else {
      rig.body_frame = "cam0";
      for (std::size_t i = 0; i < entries.size(); ++i) {
        CameraEntry& e = entries[i];
        if (i == 0) continue;
        if (!e.T_cn_cnm1)
          r_.fail(e.node, e.camera.name,
                  "no extrinsics: give T_cam_imu for every camera, or T_cn_cnm1 for every camera after cam0");
        e.camera.T_B_C = entries[i - 1].camera.T_B_C * Eigen::Isometry3d(*e.T_cn_cnm1).inverse();
      }
      OMNITOPO_ENSURES("CALIB-2", entries[0].camera.T_B_C.matrix().isIdentity(0.0));
    }
    for (CameraEntry& e : entries) rig.cameras.push_back(std::move(e.camera));
    return rig;
  }

 private:
  CameraEntry parseCamera(const YAML::Node& node, const std::string& name) {
    if (!node.IsMap()) r_.fail(node, name, "expected a map with camera_model, intrinsics, ...");
    r_.checkKeys(node, name,
                 {"T_cam_imu", "T_cn_cnm1", "cam_overlaps", "camera_model", "distortion_model", "distortion_coeffs",
                  "intrinsics", "resolution", "rostopic", "timeshift_cam_imu"});
    CameraEntry e;
    e.node = node;
    e.camera.name = name;
    if (const YAML::Node t = node["T_cam_imu"]) e.T_cam_imu = r_.rigid4x4(t, name + ".T_cam_imu");
    if (const YAML::Node t = node["T_cn_cnm1"]) e.T_cn_cnm1 = r_.rigid4x4(t, name + ".T_cn_cnm1");
    if (const YAML::Node o = node["cam_overlaps"]; o && !o.IsSequence())
      r_.fail(o, name + ".cam_overlaps", "expected a sequence of camera indices");
    const YAML::Node model_node = r_.required(node, "camera_model", name);
    const std::string model = r_.scalar(model_node, name + ".camera_model");
    const YAML::Node dist_model_node = r_.required(node, "distortion_model", name);
    const std::string dist_model = r_.scalar(dist_model_node, name + ".distortion_model");
    const YAML::Node intr_node = r_.required(node, "intrinsics", name);
    const YAML::Node coeffs_node = r_.required(node, "distortion_coeffs", name);
    const YAML::Node res_node = r_.required(node, "resolution", name);
    const std::vector<double> res = r_.numbers(res_node, name + ".resolution", 2);
    if (!detail::isWholeIn(res[0], 1, 32768) || !detail::isWholeIn(res[1], 1, 32768))
      r_.fail(res_node, name + ".resolution", "expected [width, height] in whole pixels, 1 to 32768");
    const ImageSize size{static_cast<int>(res[0]), static_cast<int>(res[1])};

    Result<CameraModelPtr> made = Error{"", ""};
    if (model == "omni") {
      const std::vector<double> in = r_.numbers(intr_node, name + ".intrinsics", 5);
      MeiParams p;
      p.xi = in[0];
      p.fx = in[1];
      p.fy = in[2];
      p.cx = in[3];
      p.cy = in[4];
      p.distortion = radtan(dist_model, dist_model_node, coeffs_node, name);
      p.size = size;
      p.max_fov_deg = options_.max_fov_deg;
      made = MeiModel::make(p);
    } else if (model == "pinhole" && dist_model == "equidistant") {
      const std::vector<double> in = r_.numbers(intr_node, name + ".intrinsics", 4);
      const std::vector<double> k = r_.numbers(coeffs_node, name + ".distortion_coeffs", 4);
      KannalaBrandtParams p{in[0], in[1], in[2], in[3], k[0],
                            k[1],  k[2],  k[3],  size,  options_.max_fov_deg.value_or(180.0)};
      made = KannalaBrandtModel::make(p);
    } else if (model == "pinhole") {
      const std::vector<double> in = r_.numbers(intr_node, name + ".intrinsics", 4);
      PinholeParams p{in[0], in[1], in[2], in[3], radtan(dist_model, dist_model_node, coeffs_node, name), size};
      made = PinholeModel::make(p);
    } else if (model == "ds") {
      if (dist_model != "none")
        r_.fail(dist_model_node, name + ".distortion_model", "a ds camera takes distortion_model none");
      const std::vector<double> in = r_.numbers(intr_node, name + ".intrinsics", 6);
      DoubleSphereParams p{in[0], in[1], in[2], in[3], in[4], in[5], size, options_.max_fov_deg};
      made = DoubleSphereModel::make(p);
    } else {
      r_.fail(model_node, name + ".camera_model",
              "unsupported model '" + model.substr(0, 64) + "' (supported: omni, pinhole, ds)");
    }
    if (!made) {
      const std::string& field = made.error().where;
      const YAML::Node& at = field == "distortion_coeffs" ? coeffs_node : field == "resolution" ? res_node : intr_node;
      r_.fail(at, name + "." + field, made.error().message);
    }
    e.camera.model = std::move(made.value());
    return e;
  }

  RadTan radtan(const std::string& dist_model, const YAML::Node& dist_model_node, const YAML::Node& coeffs,
                const std::string& name) {
    if (dist_model == "none") {
      if (coeffs.IsSequence() && coeffs.size() != 0) r_.numbers(coeffs, name + ".distortion_coeffs", 0);
      return RadTan{};
    }
    if (dist_model != "radtan")
      r_.fail(dist_model_node, name + ".distortion_model",
              "unsupported distortion '" + dist_model.substr(0, 64) + "' here (supported: radtan, none" +
                  std::string(dist_model_node.Scalar() == "equidistant" ? "; equidistant only with pinhole" : "") +
                  ")");
    const std::vector<double> k = r_.numbers(coeffs, name + ".distortion_coeffs", 4);
    return RadTan{k[0], k[1], k[2], k[3]};
  }

  FieldReader r_;
  KalibrReadOptions options_;
};

}  // namespace

Result<Rig> parseKalibrCamchain(std::string_view yaml_text, const std::string& source,
                                const KalibrReadOptions& options) {
  if (options.max_fov_deg && !(*options.max_fov_deg > 0.0 && *options.max_fov_deg <= 360.0))
    return Error{"must be in (0, 360]", "max_fov_deg"};
  Result<YAML::Node> root = detail::loadYaml(yaml_text, source, options.max_bytes);
  if (!root) return root.error();
  try {
    Rig rig = CamchainParser(source, options).parse(root.value());
    OMNITOPO_ENSURES("CALIB-1", checkRig(rig).ok());
    return rig;
  } catch (const ParseError& e) {
    return e.error;
  } catch (const YAML::Exception& e) {
    return Error{"malformed YAML: " + e.msg,
                 source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1)};
  }
}

}  // namespace omnitopo::perception
