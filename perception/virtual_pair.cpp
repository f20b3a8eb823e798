#include "omnitopo/perception/virtual_pair.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "omnitopo/core/contract.h"

namespace omnitopo::perception {

namespace {
constexpr double kPi = std::numbers::pi;

/// Up axis of a rig: minus the mean of the cameras' image-down axes.
Vec3 rigUp(const Rig& rig) {
  Vec3 down = Vec3::Zero();
  for (const Camera& c : rig.cameras) down += c.T_B_C.linear() * Vec3::UnitY();
  return down.norm() > 1e-9 ? Vec3(-down.normalized()) : Vec3(Vec3::UnitZ());
}

/// Fills the table of one view: source pixel at `level` of each view pixel, or -1.
void buildTable(const VirtualPair& pair, const Camera& cam, int level, cv::Mat& map, cv::Mat& valid) {
  const int cols = pair.pad + pair.width + pair.pad_right;
  map.create(pair.height, cols, CV_32FC2);
  valid.create(pair.height, cols, CV_8U);
  const Eigen::Matrix3d R_C_V = cam.T_B_C.linear().transpose() * pair.R_B_V;
  const double scale = 1.0 / double(1 << level);
  for (int v = 0; v < pair.height; ++v) {
    auto* m = map.ptr<cv::Vec2f>(v);
    auto* ok = valid.ptr<std::uint8_t>(v);
    for (int u = 0; u < cols; ++u) {
      const std::optional<Vec2> uv = cam.model->project(R_C_V * pair.rayV(u - pair.pad, v));
      if (uv && cam.model->inImage(*uv)) {
        // Pixel centres at level L: (x + 0.5) / 2^L - 0.5.
        m[u] = cv::Vec2f(static_cast<float>((uv->x() + 0.5) * scale - 0.5),
                         static_cast<float>((uv->y() + 0.5) * scale - 0.5));
        ok[u] = 255;
        OMNITOPO_ENSURES("STEREO-2", m[u][0] >= -0.5f && m[u][1] >= -0.5f &&
                                         m[u][0] <= static_cast<float>(cam.model->imageSize().width * scale) &&
                                         m[u][1] <= static_cast<float>(cam.model->imageSize().height * scale));
      } else {
        m[u] = cv::Vec2f(-1.0f, -1.0f);
        ok[u] = 0;
      }
    }
  }
}

/// The pyramid level whose angular resolution (pixels per radian) along direction d_C is still at least f.
int levelFor(const Camera& cam, const Vec3& d_C, double f) {
  ProjectionJacobian J;
  if (!cam.model->project(d_C, J)) return 0;
  // Pixels per radian across the ray: the Jacobian's smaller singular value for a unit direction.
  const Eigen::Matrix<double, 2, 3> Jn = J * d_C.norm();
  const Eigen::Matrix2d JJt = Jn * Jn.transpose();
  const double tr = JJt.trace(), det = JJt.determinant();
  const double smin = std::sqrt(std::max(0.0, tr / 2.0 - std::sqrt(std::max(0.0, tr * tr / 4.0 - det))));
  int level = 0;
  while (level < 4 && smin / double(2 << level) >= f) ++level;
  return level;
}
}  // namespace

Status VirtualViewConfig::validate() const {
  if (width < 16 || width > 4096) return Error{"must be 16 to 4096 pixels", "width"};
  if (height < 16 || height > 4096) return Error{"must be 16 to 4096 pixels", "height"};
  if (!(hfov_deg >= 10.0 && hfov_deg <= 150.0)) return Error{"must be 10 to 150 degrees", "hfov_deg"};
  if (pad_left < 0 || pad_left > 1024) return Error{"must be 0 to 1024 columns", "pad_left"};
  if (pad_right < 0 || pad_right > 1024) return Error{"must be 0 to 1024 columns", "pad_right"};
  return Ok{};
}

double VirtualViewConfig::focal() const { return width / 2.0 / std::tan(hfov_deg * kPi / 360.0); }

std::size_t VirtualPair::memoryBytes() const {
  return map_left.total() * map_left.elemSize() + map_right.total() * map_right.elemSize() + valid_left.total() +
         valid_right.total();
}

Result<VirtualPair> makeVirtualPair(const Rig& rig, std::size_t a, std::size_t b, const VirtualViewConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (a >= rig.cameras.size() || b >= rig.cameras.size() || a == b)
    return Error{"a pair needs two different cameras of the rig", "pairs"};
  const Camera& ca = rig.cameras[a];
  const Camera& cb = rig.cameras[b];
  Vec3 x = cb.T_B_C.translation() - ca.T_B_C.translation();
  const double baseline = x.norm();
  if (!(baseline > 1e-3)) return Error{"cameras " + ca.name + " and " + cb.name + " are less than 1 mm apart", "pairs"};
  x /= baseline;
  const Vec3 d = ca.T_B_C.linear().col(2) + cb.T_B_C.linear().col(2);
  Vec3 z = d - d.dot(x) * x;
  if (!(z.norm() > 1e-6))
    return Error{"cameras " + ca.name + " and " + cb.name + " look along their baseline", "pairs"};
  z.normalize();
  Vec3 y = z.cross(x);
  const Vec3 mean_down = ca.T_B_C.linear().col(1) + cb.T_B_C.linear().col(1);
  VirtualPair p;
  p.left = a;
  p.right = b;
  if (y.dot(mean_down) < 0.0) {  // b is on the left: swap so the views stay upright
    std::swap(p.left, p.right);
    x = -x;
    y = -y;
  }
  p.R_B_V.col(0) = x;
  p.R_B_V.col(1) = y;
  p.R_B_V.col(2) = z;
  const Camera& left = rig.cameras[p.left];
  const Camera& right = rig.cameras[p.right];
  p.c_left_B = left.T_B_C.translation();
  p.c_right_B = right.T_B_C.translation();
  p.baseline = baseline;
  p.width = cfg.width;
  p.height = cfg.height;
  p.pad = cfg.pad_left;
  p.pad_right = cfg.pad_right;
  p.f = cfg.focal();
  p.cx = (cfg.width - 1) / 2.0;
  p.cy = (cfg.height - 1) / 2.0;
  p.level_left = levelFor(left, left.T_B_C.linear().transpose() * z, p.f);
  p.level_right = levelFor(right, right.T_B_C.linear().transpose() * z, p.f);
  buildTable(p, left, p.level_left, p.map_left, p.valid_left);
  buildTable(p, right, p.level_right, p.map_right, p.valid_right);
  // Rectified: both views share R_B_V, and the right centre lies on the left view's +x axis.
  OMNITOPO_ENSURES("STEREO-1", (p.R_B_V.transpose() * p.R_B_V).isIdentity(1e-9) &&
                                   std::abs(p.R_B_V.determinant() - 1.0) < 1e-9 &&
                                   (p.R_B_V.transpose() * (p.c_right_B - p.c_left_B) - Vec3(p.baseline, 0, 0)).norm() <=
                                       1e-9 * (1.0 + p.baseline));
  return p;
}

std::vector<std::pair<std::size_t, std::size_t>> ringPairs(const Rig& rig) {
  const std::size_t n = rig.cameras.size();
  if (n < 2) return {};
  if (n == 2) return {{0, 1}};
  const Vec3 up = rigUp(rig);
  Vec3 ref = rig.cameras[0].T_B_C.linear().col(2);
  ref = (ref - ref.dot(up) * up).normalized();
  const Vec3 ref90 = up.cross(ref);
  std::vector<std::pair<double, std::size_t>> by_azimuth;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 axis = rig.cameras[i].T_B_C.linear().col(2);
    by_azimuth.emplace_back(std::atan2(axis.dot(ref90), axis.dot(ref)), i);
  }
  std::sort(by_azimuth.begin(), by_azimuth.end());
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t k = 0; k < n; ++k) out.emplace_back(by_azimuth[k].second, by_azimuth[(k + 1) % n].second);
  return out;
}

}  // namespace omnitopo::perception
