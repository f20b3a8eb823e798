#pragma once
// What a checkpoint was written for (spec/checkpoint.md CKPT-4): the world (its name and a fingerprint of its ground
// truth) and the run config as `omnitopo config --print` shows it (seeds included). A run resumes only from a
// checkpoint of the same world and config: anything else would continue another run's state.

#include <cstdint>
#include <string>

#include "omnitopo/app/explore/run_config.h"
#include "omnitopo/core/state_bytes.h"
#include "omnitopo/sim/ground_truth.h"
#include "omnitopo/sim/world.h"

namespace omnitopo::explore {

/// A run's identity.
struct RunIdentity {
  std::string world;              ///< the world's name
  std::uint64_t world_cells = 0;  ///< FNV-1a 64 of the ground truth's dimensions and occupied cells
  std::string config;             ///< printRunConfig of the run config, then a line with its seeds
};

/// The identity of a run of cfg in world (with ground truth gt).
RunIdentity identify(const sim::World& world, const sim::GroundTruth& gt, const RunConfig& cfg);

/// Writes it.
void saveIdentity(StateWriter& out, const RunIdentity& id);

/// Reads a checkpoint's identity and compares it with this run's. Error: the bytes are cut short, or the world or
/// the config differ (the world's names, or the first config line that differs, both sides quoted).
Status checkIdentity(StateReader& in, const RunIdentity& mine);

}  // namespace omnitopo::explore
