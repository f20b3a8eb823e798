// Depth quality figures (issue 17's goals; prints, asserts nothing):
//  1. the stereo pipeline on the OmniNxt rig rendered in the simulator's worlds, against the renderer's ground
//     truth (the ray cast of each view pixel's ray): per range bin the median and 90th percentile relative error
//     and the fraction of pixels with no depth; the worlds the defaults were looked at on (tunnel, maze_6x6,
//     rooms) and held-out ones (forest, pillar, darpa_tunnel, another tunnel seed) separately;
//  2. the ray-cast sensor's noise model (range sigma k r^2, outliers, dropouts) fitted to those errors, next to
//     the defaults;
//  3. on the real ITBT frames: the floor plane and wall planes of the fused cloud, their RMS residuals, and the
//     floor's height as each pair sees it.
// Usage: depth_quality --help

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "bench/perception/plane_fit.h"
#include "bench/perception/rendered_scenes.h"
#include "omnitopo/core/descriptor.h"
#include "omnitopo/perception/depth_pipeline.h"
#include "omnitopo/perception/itbt_config.h"
#include "omnitopo/perception/sgbm_matcher.h"
#include "omnitopo/sim/camera_renderer.h"
#include "omnitopo/sim/sensor.h"

namespace omnitopo::bench_perception {

/// What the command line sets.
struct Options {
  std::size_t poses = 12;   ///< random free poses per world
  double scale = 0.5;       ///< render scale of the OmniNxt calibration
  double min_texture = -1;  ///< confidence.min_texture; < 0: the default
  int normalize = -1;       ///< normalize_exposure 0/1; < 0: the default
  double noise = -1;        ///< the renderer's noise_sigma; < 0: the default
  std::string world;        ///< only the worlds whose name contains this
  bool start = false;       ///< the world's start pose only, with its descriptor against the ray-cast sensor's
  std::string dump;         ///< folder: each pose's left views with the near false returns marked
};

namespace {

constexpr double kBins[] = {0.5, 1.0, 2.0, 3.0, 5.0};
constexpr int kNumBins = 4;

struct BinStats {
  std::vector<double> rel;         ///< |r_est - r_true| / r_true of pixels with depth
  std::vector<double> signed_err;  ///< r_est - r_true, metres
  std::vector<double> r_true;
  std::size_t pixels = 0;  ///< pixels whose true range is in the bin
  std::size_t no_depth = 0;
};

/// Depth pixels far nearer than the truth (estimate < 0.7 x true range, truth 10 m when the ray hits nothing) and
/// nearer than 3 m, in the descriptor's height band (|z| < 0.3 m in the body): the returns that make a
/// minimum-range descriptor see a wall that is not there. Counted by where they are, to find what makes them.
struct NearFalse {
  std::size_t band_depth = 0;          ///< depth pixels in the height band
  std::size_t total = 0;               ///< near false returns in the band
  std::size_t by_est[3] = {0, 0, 0};   ///< estimate in [0.25, 0.75), [0.75, 1.5), [1.5, 3) m
  std::size_t sky = 0;                 ///< the truth is nothing within 10 m
  std::size_t by_u[4] = {0, 0, 0, 0};  ///< view column quarter (left to right)
  std::size_t by_v[3] = {0, 0, 0};     ///< view row third (top to bottom)
  std::size_t right_invalid = 0;       ///< the matched right pixel (column u - d) has no source pixel
  std::map<std::size_t, std::size_t> by_pair;
};

struct ErrorTable {
  NearFalse near;
  BinStats bins[kNumBins];
  std::size_t spurious = 0;  ///< depth where the truth is nothing within 5 m (or nearer than 0.5 m)
  std::size_t depth_pixels = 0;
};

int binOf(double r) {
  for (int b = 0; b < kNumBins; ++b)
    if (r >= kBins[b] && r < kBins[b + 1]) return b;
  return -1;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

/// The height band of the descriptor (|z| < h/2 in the body, default h).
bool inBand(const Vec3& p_B) { return std::abs(p_B.z()) < DescriptorConfig{}.height / 2.0; }

void countNearFalse(const perception::VirtualPair& p, std::size_t k, int u, int v, double est, const sim::RayHit& hit,
                    NearFalse& nf, cv::Mat* marks) {
  ++nf.band_depth;
  const double truth = hit.hit ? hit.range : 10.0;
  if (!(est < 0.7 * truth && est < 3.0)) return;
  ++nf.total;
  ++nf.by_est[est < 0.75 ? 0 : est < 1.5 ? 1 : 2];
  nf.sky += !hit.hit;
  ++nf.by_u[std::min(3, 4 * u / p.width)];
  ++nf.by_v[std::min(2, 3 * v / p.height)];
  // Depth along the view axis is f b / d: the right pixel sits d columns to the left.
  const Vec3 ray = p.rayV(u, v);
  const int ur = u + p.pad - static_cast<int>(std::lround(p.f * p.baseline / (est * ray.z() / ray.norm())));
  nf.right_invalid += ur < 0 || !p.valid_right.at<std::uint8_t>(v, ur);
  ++nf.by_pair[k];
  if (marks) marks->at<cv::Vec3b>(v, u + p.pad) = est < 0.75 ? cv::Vec3b(0, 0, 255) : cv::Vec3b(0, 255, 255);
}

/// The stereo descriptor at pose T against the noise-free ray-cast sensor's: the sectors where stereo is nearer
/// than 0.8x or disagrees on empty, and the stereo points that make them.
void compareDescriptors(const Scene& scene, const Eigen::Isometry3d& T, const perception::DepthFrame& d) {
  const DescriptorConfig dc;
  sim::SensorConfig sc;
  sc.noise = false;
  sim::DepthSensor sensor(sc);
  const Frame rf = sensor.capture(scene.gt, T, 0.0);
  const Descriptor ds = makeDescriptor(d.points_B, T.linear(), dc).value().descriptor;
  const Descriptor dr = makeDescriptor(rf.points_B, T.linear(), dc).value().descriptor;
  int empty_s = 0, empty_r = 0;
  for (int j = 0; j < ds.size(); ++j) {
    empty_s += ds.isEmptySector(j);
    empty_r += dr.isEmptySector(j);
  }
  std::printf("descriptor at the start: %d empty sectors (ray-cast %d)\n", empty_s, empty_r);
  std::map<int, std::vector<std::pair<float, int>>> near;
  for (std::size_t q = 0; q < d.points_B.size(); ++q) {
    const Point3f& pt = d.points_B[q];
    if (!inBand(pt.cast<double>())) continue;
    const int j = sectorOf(pt.x(), pt.y(), ds.size());
    const float r = std::hypot(pt.x(), pt.y());
    if (r < 0.8f * dr[j]) near[j].push_back({r, d.camera_id[q]});
  }
  for (int j = 0; j < ds.size(); ++j) {
    if (!(ds[j] < 0.8f * dr[j] || ds.isEmptySector(j) != dr.isEmptySector(j))) continue;
    std::printf("  sector %d: stereo %.2f m, ray-cast %.2f m", j, ds[j], dr[j]);
    std::vector<std::pair<float, int>>& v = near[j];
    std::sort(v.begin(), v.end());
    if (!v.empty())
      std::printf("; %zu stereo points nearer than 0.8x, nearest %.2f m (camera %d)", v.size(), v[0].first,
                  v[0].second);
    std::printf("\n");
  }
}

/// Renders each pose, runs the pipeline and compares each view pixel (every other along u and v) with the truth.
void measure(const Scene& scene, const std::vector<Eigen::Isometry3d>& poses, const sim::CameraRenderer& renderer,
             const perception::DepthPipeline& pipe, perception::StereoMatcher& matcher, const Options& opt,
             ErrorTable& t) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Isometry3d& T = poses[i];
    const sim::RenderedFrame f = renderer.render(scene.gt, T, i);
    const perception::DepthFrame d = pipe.process(f.images, matcher);
    std::vector<cv::Mat> marks;
    for (std::size_t k = 0; !opt.dump.empty() && k < pipe.pairs().size(); ++k) {
      cv::Mat c;
      cv::cvtColor(pipe.rectify(k, f.images).first, c, cv::COLOR_GRAY2BGR);
      marks.push_back(c);
    }
    for (std::size_t k = 0; k < pipe.pairs().size(); ++k) {
      const perception::VirtualPair& p = pipe.pairs()[k];
      if (d.ranges[k].empty()) continue;
      const Vec3 o = T * p.c_left_B;
      for (int v = 0; v < p.height; v += 2)
        for (int u = 0; u < p.width; u += 2) {
          if (!p.valid_left.at<std::uint8_t>(v, u + p.pad)) continue;
          const Vec3 dir_B = (p.R_B_V * p.rayV(u, v)).normalized();
          const sim::RayHit hit = scene.gt.castRay(o, T.linear() * dir_B, 10.0);
          const double est = d.ranges[k].at<float>(v, u);
          if (est > 0.0 && inBand(p.c_left_B + est * dir_B))
            countNearFalse(p, k, u, v, est, hit, t.near, marks.empty() ? nullptr : &marks[k]);
          const int b = hit.hit ? binOf(hit.range) : -1;
          if (est > 0.0) ++t.depth_pixels;
          if (b < 0) {
            t.spurious += est > 0.0 && (!hit.hit || hit.range >= 5.0 + 0.5 || hit.range < 0.5 - 0.25);
            continue;
          }
          BinStats& s = t.bins[b];
          ++s.pixels;
          if (!(est > 0.0)) {
            ++s.no_depth;
            continue;
          }
          s.rel.push_back(std::abs(est - hit.range) / hit.range);
          s.signed_err.push_back(est - hit.range);
          s.r_true.push_back(hit.range);
        }
    }
    if (opt.start) compareDescriptors(scene, T, d);
    for (std::size_t k = 0; k < marks.size(); ++k)
      cv::imwrite(opt.dump + "/pose" + std::to_string(i) + "_pair" + std::to_string(k) + ".png", marks[k]);
  }
}

void printTable(const char* title, const ErrorTable& t) {
  std::printf("\n%s\n", title);
  std::printf("| range bin m | pixels | no depth | median rel. error | p90 rel. error | robust sigma m |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int b = 0; b < kNumBins; ++b) {
    const BinStats& s = t.bins[b];
    std::vector<double> abs_dev;
    const double med = quantile(s.signed_err, 0.5);
    for (double e : s.signed_err) abs_dev.push_back(std::abs(e - med));
    std::printf("| %.1f-%.1f | %zu | %.3f | %.4f | %.4f | %.4f |\n", kBins[b], kBins[b + 1], s.pixels,
                s.pixels ? double(s.no_depth) / double(s.pixels) : 0.0, quantile(s.rel, 0.5), quantile(s.rel, 0.9),
                1.4826 * quantile(abs_dev, 0.5));
  }
  const NearFalse& nf = t.near;
  const auto share = [&](std::size_t n) {
    return static_cast<double>(n) / static_cast<double>(std::max<std::size_t>(1, nf.total));
  };
  std::printf(
      "near false returns (estimate < 0.7 x truth and < 3 m, in the height band): %zu of %zu depth pixels in "
      "the band (%.4f); estimate 0.25-0.75 m %.2f, 0.75-1.5 %.2f, 1.5-3 %.2f; truth nothing within 10 m %.2f; "
      "view column quarters %.2f %.2f %.2f %.2f; row thirds %.2f %.2f %.2f; right pixel outside %.2f; by pair",
      nf.total, nf.band_depth,
      static_cast<double>(nf.total) / static_cast<double>(std::max<std::size_t>(1, nf.band_depth)), share(nf.by_est[0]),
      share(nf.by_est[1]), share(nf.by_est[2]), share(nf.sky), share(nf.by_u[0]), share(nf.by_u[1]), share(nf.by_u[2]),
      share(nf.by_u[3]), share(nf.by_v[0]), share(nf.by_v[1]), share(nf.by_v[2]), share(nf.right_invalid));
  for (const auto& [k, n] : nf.by_pair) std::printf(" %zu:%.2f", k, share(n));
  std::printf("\n");
  std::printf("depth pixels %zu, of them spurious (truth nothing within 5.5 m or nearer than 0.25 m): %.4f\n",
              t.depth_pixels, t.depth_pixels ? double(t.spurious) / double(t.depth_pixels) : 0.0);
}

/// The ray-cast sensor's model fitted to the errors: k from the per-bin robust sigma (least squares of
/// sigma = k r^2 through the bins' median true ranges), outliers beyond 5 sigma(r) (or 20 % of r), dropouts the
/// pixels without depth.
void fitNoiseModel(const ErrorTable& t) {
  double num = 0.0, den = 0.0;
  std::size_t pixels = 0, no_depth = 0, with = 0, outliers = 0;
  for (const BinStats& s : t.bins) {
    pixels += s.pixels;
    no_depth += s.no_depth;
    if (s.signed_err.size() < 50) continue;
    const double med = quantile(s.signed_err, 0.5);
    std::vector<double> abs_dev;
    for (double e : s.signed_err) abs_dev.push_back(std::abs(e - med));
    const double sigma = 1.4826 * quantile(abs_dev, 0.5), r = quantile(s.r_true, 0.5);
    num += sigma * r * r;
    den += r * r * r * r;
  }
  const double k = den > 0.0 ? num / den : 0.0;
  for (const BinStats& s : t.bins)
    for (std::size_t i = 0; i < s.signed_err.size(); ++i) {
      ++with;
      const double r = s.r_true[i];
      outliers += std::abs(s.signed_err[i]) > std::max(5.0 * k * r * r, 0.2 * r);
    }
  const sim::SensorConfig def;
  std::printf("\nnoise model fitted (sensor: range sigma = k r^2, outliers, dropouts)\n");
  std::printf("| parameter | default | fitted to stereo |\n|---|---|---|\n");
  std::printf("| range_noise_k (1/m) | %.4f | %.4f |\n", def.range_noise_k, k);
  std::printf("| outlier_fraction | %.4f | %.4f |\n", def.outlier_fraction,
              with ? double(outliers) / double(with) : 0.0);
  std::printf("| dropout_fraction | %.4f | %.4f |\n", def.dropout_fraction,
              pixels ? double(no_depth) / double(pixels) : 0.0);
  for (int b = 0; b < kNumBins; ++b) {
    const double r = quantile(t.bins[b].r_true, 0.5);
    std::printf("  sigma at the %.1f-%.1f m bin's median %.2f m: model %.4f m (default %.4f m)\n", kBins[b],
                kBins[b + 1], r, k * r * r, def.range_noise_k * r * r);
  }
}

void depthErrors(const Options& opt) {
  const perception::Rig rig = omninxtRig(opt.scale);
  sim::CameraRenderConfig rc;
  if (opt.noise >= 0.0) rc.noise_sigma = opt.noise;
  const sim::CameraRenderer renderer = sim::CameraRenderer::create(rig, rc).value();
  perception::DepthPipelineConfig pc;  // every pixel (point_step 1), default filter
  if (opt.min_texture >= 0.0) pc.confidence.min_texture = opt.min_texture;
  if (opt.normalize >= 0) pc.normalize_exposure = opt.normalize != 0;
  const perception::DepthPipeline pipe = perception::DepthPipeline::build(rig, pc).value();
  perception::SgbmConfig sc;
  sc.num_disparities = pipe.numDisparities();
  perception::SgbmMatcher sgbm(sc);
  std::printf(
      "OmniNxt rig rendered at %d x %d (scale %.2f), views %d x %d, %d disparities (nearest depth %.2f m), "
      "%zu poses per world, 0.3 m from all geometry\n",
      rig.cameras[0].model->imageSize().width, rig.cameras[0].model->imageSize().height, opt.scale,
      pipe.pairs()[0].width, pipe.pairs()[0].height, pipe.numDisparities(), pipe.minDepth(), opt.poses);
  struct Case {
    std::string world;
    std::uint64_t seed;
    bool held_out;
  };
  const Case cases[] = {{"tunnel", 1, false}, {"maze_6x6.yaml", 1, false}, {"rooms.yaml", 1, false},
                        {"forest", 1, true},  {"pillar.yaml", 1, true},    {"darpa_tunnel.yaml", 1, true},
                        {"tunnel", 7, true}};
  ErrorTable tuned, held;
  for (const Case& c : cases) {
    if (c.world.find(opt.world) == std::string::npos) continue;
    const Scene scene = loadScene(c.world, c.seed);
    auto poses = freePoses(scene, opt.poses, 0.3, 1000 + c.seed);
    if (opt.start) {
      poses.assign(1, Eigen::Isometry3d::Identity());
      poses[0].translation() = scene.world.start;
    }
    ErrorTable t;
    measure(scene, poses, renderer, pipe, sgbm, opt, t);
    printTable((c.world + " seed " + std::to_string(c.seed) + (c.held_out ? " (held out)" : "")).c_str(), t);
    ErrorTable& into = c.held_out ? held : tuned;
    for (int b = 0; b < kNumBins; ++b) {
      BinStats& s = into.bins[b];
      const BinStats& o = t.bins[b];
      s.rel.insert(s.rel.end(), o.rel.begin(), o.rel.end());
      s.signed_err.insert(s.signed_err.end(), o.signed_err.begin(), o.signed_err.end());
      s.r_true.insert(s.r_true.end(), o.r_true.begin(), o.r_true.end());
      s.pixels += o.pixels;
      s.no_depth += o.no_depth;
    }
    into.spurious += t.spurious;
    NearFalse& a = into.near;
    const NearFalse& o = t.near;
    a.band_depth += o.band_depth;
    a.total += o.total;
    a.sky += o.sky;
    a.right_invalid += o.right_invalid;
    for (int q = 0; q < 3; ++q) a.by_est[q] += o.by_est[q], a.by_v[q] += o.by_v[q];
    for (int q = 0; q < 4; ++q) a.by_u[q] += o.by_u[q];
    for (const auto& [k, n] : o.by_pair) a.by_pair[k] += n;
    into.depth_pixels += t.depth_pixels;
  }
  printTable("ALL of tunnel s1, maze_6x6, rooms", tuned);
  fitNoiseModel(tuned);
  printTable("ALL held out: forest s1, pillar, darpa_tunnel, tunnel s7", held);
  fitNoiseModel(held);
}

void itbtPlanes() {
  const perception::Rig rig = itbtRig();
  perception::DepthPipelineConfig pc;
  const perception::DepthPipeline pipe = perception::DepthPipeline::build(rig, pc).value();
  perception::SgbmConfig sc;
  sc.num_disparities = pipe.numDisparities();
  perception::SgbmMatcher sgbm(sc);
  std::printf(
      "\nITBT real frames (%d disparities, nearest depth %.2f m): floor and walls of the fused cloud, RANSAC "
      "at 5 cm, refitted; RMS over the points within 5 cm, and the share of points within 25 cm of the plane "
      "that are within 5 cm\n",
      pipe.numDisparities(), pipe.minDepth());
  for (int frame = 1; frame <= 2; ++frame) {
    std::vector<cv::Mat> imgs;
    for (int c = 1; c <= 4; ++c)
      imgs.push_back(
          cv::imread(dataPath("fisheye/itbt_sample/cam" + std::to_string(c) + "/0000" + std::to_string(frame) + ".png"),
                     cv::IMREAD_GRAYSCALE));
    const perception::DepthFrame d = pipe.process(imgs, sgbm);
    std::vector<Vec3> below;
    for (const Point3f& p : d.points_B)
      if (p.z() < -0.3f) below.push_back(p.cast<double>());
    const auto floor = ransacPlane(below, {Vec3::UnitZ(), false, 10.0}, 0.05, 2000, 400, frame);
    std::printf("frame %d: %zu points\n", frame, d.points_B.size());
    if (!floor) {
      std::printf("  no floor plane found\n");
      continue;
    }
    auto near = [](const std::vector<Vec3>& pts, const Plane& pl, double th) {
      std::vector<Vec3> out;
      for (const Vec3& p : pts)
        if (std::abs(pl.distance(p)) < th) out.push_back(p);
      return out;
    };
    const auto fin = near(below, *floor, 0.05), f25 = near(below, *floor, 0.25);
    const double height = floor->d / floor->n.z();
    std::printf(
        "  floor: height %.3f m below the rig, tilt %.2f deg, %zu points, RMS %.4f m, within 5 cm of 25 cm: "
        "%.3f\n",
        -height, std::acos(std::abs(floor->n.z())) * 180.0 / 3.14159265358979, fin.size(), rmsResidual(fin, *floor),
        double(fin.size()) / double(std::max<std::size_t>(1, f25.size())));
    // The floor's height as each pair sees it: the median signed height of its floor points.
    std::printf("  floor z per pair (median of its points within 25 cm of the plane, m):");
    for (std::size_t k = 0; k < pipe.pairs().size(); ++k) {
      std::vector<double> h;
      for (std::size_t i = 0; i < d.points_B.size(); ++i) {
        const Vec3 p = d.points_B[i].cast<double>();
        if (d.camera_id[i] == pipe.pairs()[k].left && p.z() < -0.3 && std::abs(floor->distance(p)) < 0.25)
          h.push_back(p.z());
      }
      std::printf(" %s-%s %.3f (%zu)", rig.cameras[pipe.pairs()[k].left].name.c_str(),
                  rig.cameras[pipe.pairs()[k].right].name.c_str(), quantile(h, 0.5), h.size());
    }
    std::printf("\n");
    // Walls: per pair, up to three vertical planes with at least 3000 points, above the floor.
    for (std::size_t k = 0; k < pipe.pairs().size(); ++k) {
      std::vector<Vec3> pts;
      for (std::size_t i = 0; i < d.points_B.size(); ++i) {
        const Vec3 p = d.points_B[i].cast<double>();
        if (d.camera_id[i] == pipe.pairs()[k].left && floor->distance(p) > 0.3) pts.push_back(p);
      }
      for (int w = 0; w < 3; ++w) {
        const auto wall = ransacPlane(pts, {Vec3::UnitZ(), true, 10.0}, 0.05, 3000, 400, 100 * frame + 10 * k + w);
        if (!wall) break;
        const auto in = near(pts, *wall, 0.05), in25 = near(pts, *wall, 0.25);
        std::printf("  pair %s-%s wall %d: %zu points, %.2f m from the rig, RMS %.4f m, within 5 cm of 25 cm: %.3f\n",
                    rig.cameras[pipe.pairs()[k].left].name.c_str(), rig.cameras[pipe.pairs()[k].right].name.c_str(),
                    w + 1, in.size(), std::abs(wall->d), rmsResidual(in, *wall),
                    double(in.size()) / double(std::max<std::size_t>(1, in25.size())));
        std::erase_if(pts, [&](const Vec3& p) { return std::abs(wall->distance(p)) < 0.25; });
      }
    }
  }
}

}  // namespace
}  // namespace omnitopo::bench_perception

int main(int argc, char** argv) {
  omnitopo::bench_perception::Options opt;
  CLI::App app{"Depth quality of the stereo pipeline on rendered worlds and on the real ITBT frames"};
  app.add_option("--poses", opt.poses, "random free poses per world")->check(CLI::Range(1, 10000));
  app.add_option("--scale", opt.scale, "render scale of the OmniNxt calibration")->check(CLI::Range(0.05, 2.0));
  app.add_option("--min-texture", opt.min_texture,
                 "confidence.min_texture, camera grey levels (default: the pipeline's)");
  app.add_option("--normalize", opt.normalize, "normalize_exposure 0 or 1 (default: the pipeline's)")
      ->check(CLI::Range(0, 1));
  app.add_option("--noise", opt.noise, "the renderer's per-pixel noise sigma, grey levels (default: the renderer's)");
  app.add_option("--world", opt.world, "only the worlds whose name contains this");
  app.add_flag("--start", opt.start, "each world's start pose only, and its descriptor against the ray-cast sensor's");
  app.add_option("--dump", opt.dump, "folder for each pose's left views with the near false returns marked")
      ->check(CLI::ExistingDirectory);
  CLI11_PARSE(app, argc, argv);
  cv::setNumThreads(1);  // SGBM's 3-way mode splits by thread: a fixed count gives the same figures everywhere
  omnitopo::bench_perception::depthErrors(opt);
  if (opt.world.empty()) omnitopo::bench_perception::itbtPlanes();
  return 0;
}
