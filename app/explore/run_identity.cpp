#include "omnitopo/app/explore/run_identity.h"

#include <cstdio>
#include <sstream>

namespace omnitopo::explore {

namespace {
std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}
}  // namespace

RunIdentity identify(const sim::World& world, const sim::GroundTruth& gt, const RunConfig& cfg) {
  // The occupancy as bytes (one per cell), then the grid's shape: a moved or edited world changes it.
  std::string cells(gt.cellCount(), '\0');
  for (std::size_t i = 0; i < gt.cellCount(); ++i) cells[i] = gt.occupiedIndex(i) ? '1' : '0';
  StateWriter shape;
  shape.f64(gt.resolution());
  shape.vec3(gt.origin());
  for (int k = 0; k < 3; ++k) shape.u64(static_cast<std::uint64_t>(gt.dims()[k]));
  cells.append(shape.bytes().begin(), shape.bytes().end());
  // The seeds are set from --seed and are no config keys: they are part of the identity too.
  const std::string seeds = "# seeds: sensor " + std::to_string(cfg.sensor.seed) + ", global " +
                            std::to_string(cfg.explorer.global.seed) + ", render " +
                            std::to_string(cfg.depth.stereo.render.seed) + "\n";
  return RunIdentity{world.name, fnv1a64(cells), printRunConfig(cfg) + seeds};
}

void saveIdentity(StateWriter& out, const RunIdentity& id) {
  out.text(id.world);
  out.u64(id.world_cells);
  out.text(id.config);
}

Status checkIdentity(StateReader& in, const RunIdentity& mine) {
  const std::string world = in.text("identity.world");
  const std::uint64_t cells = in.u64("identity.world_cells");
  const std::string config = in.text("identity.config");
  if (!in.ok()) return in.error();
  if (world != mine.world)
    return Error{"written for world '" + world + "', this run flies '" + mine.world + "'", "checkpoint world"};
  if (cells != mine.world_cells)
    return Error{"written for another ground truth of world '" + world + "' (fingerprint " + hex(cells) +
                     ", this run's " + hex(mine.world_cells) + ")",
                 "checkpoint world"};
  if (config == mine.config) {
    OMNITOPO_ENSURES("CKPT-4", world == mine.world && cells == mine.world_cells);
    return Ok{};
  }
  std::istringstream a(config), b(mine.config);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a) la = "(end)";
    if (!more_b) lb = "(end)";
    if (la != lb || (!more_a && !more_b))
      return Error{"written with another run config: line " + std::to_string(line) + " is '" + la +
                       "' in the checkpoint, '" + lb + "' in this run",
                   "checkpoint config"};
  }
}

}  // namespace omnitopo::explore
