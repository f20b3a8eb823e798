// Fuzz target: bytes → a frame (points near the vehicle, some non-finite, a pose), a vehicle state and a guide;
// LocalPlanner::plan must return an Error or a plan whose certificate is honest (LOCAL-6, LOCAL-7), never crash.

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "fuzz/byte_reader.h"
#include "omnitopo/planner/local/local_planner.h"

namespace {
using namespace omnitopo;
using namespace omnitopo::planner;

double clock0() { return 0.0; }

// A coordinate in [-4, 4) m from one byte pair, or a non-finite value for the two top codes.
double coordinate(fuzz::ByteReader& in) {
  const auto v = in.take<std::uint16_t>();
  if (v == 0xFFFF) return std::numeric_limits<double>::quiet_NaN();
  if (v == 0xFFFE) return std::numeric_limits<double>::infinity();
  return (static_cast<double>(v) / 65536.0 - 0.5) * 8.0;
}

Vec3 vec(fuzz::ByteReader& in, double scale) {
  const double x = coordinate(in), y = coordinate(in), z = coordinate(in);
  return scale * Vec3(x, y, z);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  LocalPlannerConfig cfg;  // a fresh planner per input: no kept plan from an earlier input
  cfg.optimiser.max_iterations = 30;
  cfg.front_end.rrt.max_iterations = 300;
  LocalPlanner planner = LocalPlanner::create(cfg, VehicleLimits{}, &clock0).value();
  Frame frame;
  frame.stamp_s = in.below(1000) * 0.1;
  frame.T_W_B = Eigen::Translation3d(vec(in, 0.25)) * Eigen::AngleAxisd(in.below(628) * 0.01, Vec3::UnitZ());
  const std::uint32_t clusters = in.below(6);
  for (std::uint32_t c = 0; c < clusters; ++c) {
    const Vec3 centre = vec(in, 0.5);
    const std::uint32_t n = 1 + in.below(200);
    for (std::uint32_t k = 0; k < n; ++k)
      frame.points_B.push_back((centre + 0.002 * Vec3(k % 7, (k / 7) % 7, k / 49.0)).cast<float>());
  }
  VehicleState s;
  s.t = frame.stamp_s;
  s.p = frame.T_W_B.translation();
  s.v = vec(in, 0.3);
  s.a = vec(in, 0.3);
  std::vector<Vec3> guide(in.below(4));
  for (Vec3& g : guide) g = vec(in, 1.0);
  const auto r = planner.plan(frame, s, guide, in.take<std::uint8_t>() % 2 == 0);
  if (!r.ok()) return 0;
  const LocalPlan& p = r.value();
  const CertificateConfig cc{planner.limits().v_max, planner.limits().a_max, planner.config().sample_dt};
  if (certify(p.trajectory, planner.grid(), cc, s.t).ok != p.certificate.ok) __builtin_trap();
  if (p.stats.failed != (p.stats.fallback != Fallback::None)) __builtin_trap();
  return 0;
}
