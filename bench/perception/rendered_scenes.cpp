#include "bench/perception/rendered_scenes.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "omnitopo/perception/itbt_config.h"
#include "omnitopo/perception/kalibr_camchain.h"
#include "omnitopo/perception/scaled_model.h"
#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/random.h"
#include "omnitopo/sim/world_source.h"

namespace omnitopo::bench_perception {

namespace {
template <class T>
T valueOr(Result<T> r, const std::string& what) {
  if (!r.ok()) throw std::runtime_error(what + ": " + r.error().describe());
  return std::move(r).value();
}
}  // namespace

std::string dataPath(const std::string& rel) { return std::string(OMNITOPO_DATA_DIR) + "/" + rel; }

std::string readData(const std::string& rel) {
  std::ifstream in(dataPath(rel), std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

perception::Rig omninxtRig(double scale) {
  perception::KalibrReadOptions o;
  o.max_fov_deg = 190.0;
  const perception::Rig rig =
      valueOr(perception::parseKalibrCamchain(readData("fisheye/omninxt/fisheye_cams.yaml"), "omninxt", o), "omninxt");
  return valueOr(perception::scaledRig(rig, scale), "omninxt scale");
}

perception::Rig itbtRig() {
  return valueOr(perception::parseItbtConfig(readData("fisheye/itbt_sample/config.yaml"), "itbt"), "itbt");
}

Scene loadScene(const std::string& name, std::uint64_t seed) {
  const std::string what = name.find(".yaml") != std::string::npos ? dataPath("worlds/" + name) : name;
  sim::World w = valueOr(sim::makeWorld(what, seed), name);
  sim::GroundTruthConfig g;
  g.point_radius = 0.1;  // as the runs build it (explore::defaultRunConfig)
  sim::GroundTruth gt = valueOr(sim::GroundTruth::build(w, g), name);
  return Scene{std::move(w), std::move(gt)};
}

std::vector<Eigen::Isometry3d> freePoses(const Scene& s, std::size_t n, double clearance, std::uint64_t seed) {
  const sim::ReachableSet reach = valueOr(sim::computeReachable(s.gt, s.world.start, 0.15), "reachable");
  std::mt19937_64 rng = sim::seededRng(seed, 0xb0a5e5ULL);
  std::vector<Eigen::Isometry3d> out;
  const auto& b = s.world.bounds;
  for (int tries = 0; out.size() < n && tries < 200000; ++tries) {
    const Vec3 p(sim::uniform(rng, b.min.x(), b.max.x()), sim::uniform(rng, b.min.y(), b.max.y()),
                 sim::uniform(rng, b.min.z(), b.max.z()));
    const sim::Cell c = s.gt.cellOf(p);
    if (!s.gt.inGrid(c) || !reach.centres.test(s.gt.index(c)) || !s.gt.isSphereFree(p, clearance)) continue;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = p;
    out.push_back(T);
  }
  return out;
}

}  // namespace omnitopo::bench_perception
