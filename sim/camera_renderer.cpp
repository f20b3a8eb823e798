#include "omnitopo/sim/camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "omnitopo/core/contract.h"

namespace omnitopo::sim {

namespace {

/// Grey level of a ray that hits nothing within max_range (before exposure and noise).
constexpr double kFarGrey = 110.0;

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
std::uint64_t hash(std::uint64_t a, std::uint64_t b) { return mix(mix(a) ^ b); }
std::uint64_t hash(std::uint64_t a, std::uint64_t b, std::uint64_t c) { return hash(hash(a, b), c); }
std::uint64_t hash(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d) {
  return hash(hash(a, b, c), d);
}
/// Uniform in [0, 1) from the top 53 bits.
double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }
std::uint64_t lattice(std::int64_t i) { return static_cast<std::uint64_t>(i); }

/// Smooth value noise in [-0.5, 0.5) at (s, t) lattice units.
double valueNoise(std::uint64_t key, double s, double t) {
  const double fs = std::floor(s), ft = std::floor(t);
  const auto i = static_cast<std::int64_t>(fs), j = static_cast<std::int64_t>(ft);
  double a = s - fs, b = t - ft;
  a = a * a * (3 - 2 * a);
  b = b * b * (3 - 2 * b);
  auto at = [&](std::int64_t di, std::int64_t dj) { return unit(hash(key, lattice(i + di), lattice(j + dj))); };
  return (at(0, 0) * (1 - a) + at(1, 0) * a) * (1 - b) + (at(0, 1) * (1 - a) + at(1, 1) * a) * b - 0.5;
}

/// A standard normal value from a hash (Box-Muller on two uniforms derived from it).
double normalFrom(std::uint64_t h) {
  const double u1 = 1.0 - unit(h);  // (0, 1]
  const double u2 = unit(mix(h));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t surfaceKey(std::uint64_t seed, const SurfacePoint& q) {
  return hash(seed, static_cast<std::uint64_t>(q.axis * 2 + (q.side > 0 ? 1 : 0)), static_cast<std::uint64_t>(q.plane));
}

/// Salts that keep the streams drawn from one seed apart.
enum Salt : std::uint64_t { kExposure = 0xe7, kPatch = 0x7a, kOctave = 0x0c, kNoise = 0x9015e };

}  // namespace

Status CameraRenderConfig::validate() const {
  if (!(max_range > 0.0 && max_range <= 100.0)) return Error{"must be in (0, 100] metres", "max_range"};
  if (!(textureless_fraction >= 0.0 && textureless_fraction <= 1.0))
    return Error{"must be in [0, 1]", "textureless_fraction"};
  if (!(patch_size >= 0.05 && patch_size <= 100.0)) return Error{"must be 0.05 to 100 metres", "patch_size"};
  if (!(exposure_spread >= 0.0 && exposure_spread < 1.0)) return Error{"must be in [0, 1)", "exposure_spread"};
  if (!(offset_spread >= 0.0 && offset_spread <= 100.0)) return Error{"must be 0 to 100 grey levels", "offset_spread"};
  if (!(noise_sigma >= 0.0 && noise_sigma <= 100.0)) return Error{"must be 0 to 100 grey levels", "noise_sigma"};
  return Ok{};
}

Result<CameraRenderer> CameraRenderer::create(const perception::Rig& rig, const CameraRenderConfig& cfg) {
  if (Status s = cfg.validate(); !s) return s.error();
  if (Status s = perception::checkRig(rig); !s) return s.error();
  CameraRenderer r;
  r.rig_ = rig;
  r.cfg_ = cfg;
  for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
    const perception::Camera& cam = rig.cameras[c];
    const perception::ImageSize s = cam.model->imageSize();
    const auto w = static_cast<std::size_t>(s.width), h = static_cast<std::size_t>(s.height);
    std::vector<Eigen::Vector3f> rays(w * h, Eigen::Vector3f::Zero());
    const Eigen::Matrix3d R_B_C = cam.T_B_C.linear();
    for (std::size_t v = 0; v < h; ++v)
      for (std::size_t u = 0; u < w; ++u)
        if (const std::optional<Vec3> ray = cam.model->unproject(perception::Vec2(double(u), double(v))))
          rays[v * w + u] = (R_B_C * *ray).cast<float>();
    std::vector<float> angle(w * h, 0.0f);
    for (std::size_t v = 0; v < h; ++v)
      for (std::size_t u = 0; u < w; ++u) {
        const Eigen::Vector3f& a = rays[v * w + u];
        const Eigen::Vector3f& b = u + 1 < w ? rays[v * w + u + 1] : (u > 0 ? rays[v * w + u - 1] : a);
        if (a.squaredNorm() > 0.0f && b.squaredNorm() > 0.0f)
          angle[v * w + u] = std::atan2(a.cross(b).norm(), a.dot(b));
      }
    r.rays_B_.push_back(std::move(rays));
    r.pixel_angle_.push_back(std::move(angle));
    const std::uint64_t e = hash(cfg.seed, kExposure, c);
    r.exposure_.push_back(
        {1.0 + cfg.exposure_spread * (2.0 * unit(e) - 1.0), cfg.offset_spread * (2.0 * unit(mix(e)) - 1.0)});
    OMNITOPO_ENSURES("RENDER-2", std::abs(r.exposure_.back().gain - 1.0) <= cfg.exposure_spread &&
                                     std::abs(r.exposure_.back().offset) <= cfg.offset_spread);
  }
  return r;
}

SurfacePoint CameraRenderer::surfaceAt(const GroundTruth& gt, const Vec3& origin, const Vec3& dir, double range,
                                       std::size_t cell) {
  const Vec3 p = origin + range * dir;
  const Vec3 lo = gt.cellCenter(gt.cellAt(cell)) - Vec3::Constant(gt.resolution() / 2.0);
  // The ray enters through the face it travels towards: the low face along +dir, the high face along -dir.
  SurfacePoint q;
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0) continue;
    const double face = dir[a] > 0.0 ? lo[a] : lo[a] + gt.resolution();
    const double off = std::abs(p[a] - face);
    if (off < best) {
      best = off;
      q.axis = a;
      q.side = dir[a] > 0.0 ? -1 : 1;
      q.plane = static_cast<std::int64_t>(std::llround((face - gt.origin()[a]) / gt.resolution()));
    }
  }
  q.s = p[(q.axis + 1) % 3];
  q.t = p[(q.axis + 2) % 3];
  return q;
}

bool CameraRenderer::textureless(const SurfacePoint& q) const {
  const auto i = static_cast<std::int64_t>(std::floor(q.s / cfg_.patch_size));
  const auto j = static_cast<std::int64_t>(std::floor(q.t / cfg_.patch_size));
  return unit(hash(surfaceKey(cfg_.seed, q), kPatch, lattice(i), lattice(j))) < cfg_.textureless_fraction;
}

double CameraRenderer::albedo(const SurfacePoint& q, double footprint_m) const {
  const std::uint64_t key = surfaceKey(cfg_.seed, q);
  const double base = 60.0 + 130.0 * unit(hash(key, 1));
  if (textureless(q)) {
    OMNITOPO_ENSURES("RENDER-3", base >= 60.0 && base < 190.0);
    return base;
  }
  const double contrast = 30.0 + 40.0 * unit(hash(key, 2));
  const double finest = 0.03 + 0.09 * unit(hash(key, 3));  // metres per lattice cell of the finest octave
  double v = 0.0;
  for (int o = 0; o < 4; ++o) {
    const double cell = finest * double(1 << o);
    const double w = std::clamp(cell / (2.0 * footprint_m) - 0.5, 0.0, 1.0);
    if (w > 0.0) v += w * valueNoise(hash(key, kOctave, static_cast<std::uint64_t>(o)), q.s / cell, q.t / cell);
  }
  return base + contrast * v;
}

RenderedFrame CameraRenderer::render(const GroundTruth& gt, const Eigen::Isometry3d& T_W_B,
                                     std::uint64_t frame_index) const {
  OMNITOPO_EXPECTS("RENDER-1", T_W_B.matrix().allFinite());
  RenderedFrame out;
  const Eigen::Matrix3d R_W_B = T_W_B.linear();
  for (std::size_t c = 0; c < rig_.cameras.size(); ++c) {
    const perception::Camera& cam = rig_.cameras[c];
    const perception::ImageSize size = cam.model->imageSize();
    const Vec3 o = T_W_B * cam.T_B_C.translation();
    const std::vector<Eigen::Vector3f>& rays = rays_B_[c];
    const std::vector<float>& angle = pixel_angle_[c];
    cv::Mat img(size.height, size.width, CV_8U, cv::Scalar(0));
    cv::Mat range(size.height, size.width, CV_32F, cv::Scalar(0.0f));
    auto* img_px = img.ptr<std::uint8_t>();
    auto* range_px = range.ptr<float>();
    const std::uint64_t noise_key = hash(cfg_.seed, kNoise, frame_index, c);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (rays[i].squaredNorm() == 0.0f) continue;
      const Vec3 d = (R_W_B * rays[i].cast<double>()).normalized();
      const RayHit hit = gt.castRay(o, d, cfg_.max_range);
      double grey = kFarGrey;
      if (hit.hit) {
        const SurfacePoint q = surfaceAt(gt, o, d, hit.range, hit.cell);
        const double cos_incidence = std::max(std::abs(d[q.axis]), 0.05);
        grey = albedo(q, std::max(hit.range, 1e-3) * angle[i] / cos_incidence);
        range_px[i] = static_cast<float>(hit.range);
      }
      const Exposure& e = exposure_[c];
      const double value = e.gain * grey + e.offset + cfg_.noise_sigma * normalFrom(hash(noise_key, i));
      img_px[i] = static_cast<std::uint8_t>(std::clamp<long>(std::lround(value), 0, 255));
    }
    OMNITOPO_ENSURES("RENDER-1", cv::checkRange(range, true, nullptr, 0.0, cfg_.max_range + 1e-6));
    out.images.push_back(img);
    out.range_m.push_back(range);
  }
  OMNITOPO_ENSURES("RENDER-1", out.images.size() == rig_.cameras.size() && out.range_m.size() == out.images.size());
  return out;
}

}  // namespace omnitopo::sim
