#include "omnitopo/perception/itbt_config.h"

#include <set>

#include "omnitopo/core/contract.h"
#include "omnitopo/perception/ocam_model.h"
#include "omnitopo/perception/yaml_fields.h"

namespace omnitopo::perception {

namespace {

using detail::FieldReader;
using detail::ParseError;

class ItbtParser {
 public:
  explicit ItbtParser(std::string source) : r_(std::move(source)) {}

  Rig parse(const YAML::Node& root) {
    if (!root.IsMap()) r_.fail(root, "config", "the document must be a map with a cameras list");
    r_.checkKeys(root, "config", {"config", "dataset", "cameras"});
    const YAML::Node cams = r_.required(root, "cameras", "");
    if (!cams.IsSequence() || cams.size() == 0 || cams.size() > 64)
      r_.fail(cams, "cameras", "expected a list of 1 to 64 cameras");
    Rig rig;
    rig.body_frame = "itbt rig turned z up (x = rig z, y = -rig x, z = -rig y)";
    std::set<int> ids;
    for (std::size_t i = 0; i < cams.size(); ++i) {
      const std::string field = "cameras[" + std::to_string(i) + "]";
      Camera c = parseCamera(cams[i], field);
      const int id = std::stoi(c.name.substr(3));
      if (!ids.insert(id).second) r_.fail(cams[i]["cam_id"], field + ".cam_id", "camera id used twice");
      rig.cameras.push_back(std::move(c));
    }
    return rig;
  }

 private:
  std::vector<double> counted(const YAML::Node& n, const std::string& field) {
    const std::vector<double> v = r_.numbers(n, field, 0);
    if (!detail::isWholeIn(v[0], 1, 64) || static_cast<std::size_t>(v[0]) != v.size() - 1)
      r_.fail(n, field,
              "the first element must be the number of coefficients that follow (" + std::to_string(v.size() - 1) +
                  " follow)");
    return {v.begin() + 1, v.end()};
  }

  Camera parseCamera(const YAML::Node& node, const std::string& field) {
    if (!node.IsMap()) r_.fail(node, field, "expected a map with cam_id, model, poly, ...");
    r_.checkKeys(node, field,
                 {"cam_id", "img_dir", "model", "poly", "inv_poly", "center", "affine", "image_size", "invalid_mask",
                  "pose", "max_fov"});
    const YAML::Node id_node = r_.required(node, "cam_id", field);
    const int id = r_.integer(id_node, field + ".cam_id");
    if (id < 0 || id > 999) r_.fail(id_node, field + ".cam_id", "expected 0 to 999");
    const YAML::Node model = r_.required(node, "model", field);
    if (r_.scalar(model, field + ".model") != "ocam")
      r_.fail(model, field + ".model", "unsupported model '" + model.Scalar().substr(0, 64) + "' (supported: ocam)");
    if (const YAML::Node n = node["img_dir"]) r_.scalar(n, field + ".img_dir");
    if (const YAML::Node n = node["invalid_mask"]) r_.scalar(n, field + ".invalid_mask");
    OCamParams p;
    const YAML::Node poly = r_.required(node, "poly", field);
    p.poly = counted(poly, field + ".poly");
    const YAML::Node inv_poly = r_.required(node, "inv_poly", field);
    p.inv_poly = counted(inv_poly, field + ".inv_poly");
    const YAML::Node center = r_.required(node, "center", field);
    const std::vector<double> cen = r_.numbers(center, field + ".center", 2);
    p.center_row = cen[0];
    p.center_col = cen[1];
    const YAML::Node affine = r_.required(node, "affine", field);
    const std::vector<double> aff = r_.numbers(affine, field + ".affine", 3);
    p.c = aff[0];
    p.d = aff[1];
    p.e = aff[2];
    const YAML::Node size = r_.required(node, "image_size", field);
    const std::vector<double> hw = r_.numbers(size, field + ".image_size", 2);
    if (!detail::isWholeIn(hw[0], 1, 32768) || !detail::isWholeIn(hw[1], 1, 32768))
      r_.fail(size, field + ".image_size", "expected [height, width] in whole pixels, 1 to 32768");
    p.size = ImageSize{static_cast<int>(hw[1]), static_cast<int>(hw[0])};
    const YAML::Node fov = r_.required(node, "max_fov", field);
    p.max_fov_deg = r_.number(fov, field + ".max_fov");
    Result<CameraModelPtr> made = OCamModel::make(p);
    if (!made) {
      const std::string& w = made.error().where;
      const YAML::Node& at = w == "poly"       ? poly
                             : w == "inv_poly" ? inv_poly
                             : w == "center"   ? center
                             : w == "affine"   ? affine
                             : w == "max_fov"  ? fov
                                               : size;
      r_.fail(at, field + "." + w, made.error().message);
    }
    const YAML::Node pose = r_.required(node, "pose", field);
    const std::vector<double> v = r_.numbers(pose, field + ".pose", 6);
    const Vec3 rotvec(v[0], v[1], v[2]);
    Eigen::Isometry3d T_rig_C = Eigen::Isometry3d::Identity();
    if (rotvec.norm() > 0.0)
      T_rig_C.linear() = Eigen::AngleAxisd(rotvec.norm(), rotvec.normalized()).toRotationMatrix();
    T_rig_C.translation() = Vec3(v[3], v[4], v[5]);
    Camera c;
    c.name = "cam" + std::to_string(id);
    c.model = std::move(made.value());
    c.T_B_C = itbtBodyFromRig() * T_rig_C;
    OMNITOPO_ENSURES("CALIB-3", (itbtBodyFromRig().inverse() * c.T_B_C.translation() - T_rig_C.translation()).norm() <=
                                    1e-12 * (1.0 + T_rig_C.translation().norm()));
    return c;
  }

  FieldReader r_;
};

}  // namespace

Eigen::Isometry3d itbtBodyFromRig() {
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  return T;
}

Result<Rig> parseItbtConfig(std::string_view yaml_text, const std::string& source, std::size_t max_bytes) {
  Result<YAML::Node> root = detail::loadYaml(yaml_text, source, max_bytes);
  if (!root) return root.error();
  try {
    Rig rig = ItbtParser(source).parse(root.value());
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
