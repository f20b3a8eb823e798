// Fuzz target: checkpoint bytes -> the reader and a resumed run (spec/checkpoint.md CKPT-1, CKPT-4). The first
// byte chooses what the rest is: even, a whole checkpoint file (decodeCheckpoint first, so that damage the
// checksum catches is refused there); odd, a payload given a valid header and checksum, so that mutations reach
// the state readers behind them. Either must give an Error or a run, never a crash; the run is of room.yaml with
// run.yaml (0.25 s), the world and config the committed corpus's checkpoints were written for.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "omnitopo/app/bench/method_run.h"
#include "omnitopo/app/explore/checkpoint_file.h"

namespace {
const omnitopo::explore::RunConfig& config() {
  static const omnitopo::explore::RunConfig rc = [] {
    auto cfg = omnitopo::explore::loadRunConfig(OMNITOPO_FUZZ_CHECKPOINT_DIR "/run.yaml");
    if (!cfg.ok()) __builtin_trap();
    omnitopo::explore::RunConfig c = cfg.value();
    c.setSeed(1);
    return c;
  }();
  return rc;
}

// The world, its ground truth and reachable set are built once; each input gets a fresh coverage tracker.
omnitopo::bench::ScoredWorld& scoredWorld() {
  static const std::unique_ptr<omnitopo::bench::ScoredWorld> s = [] {
    auto built = omnitopo::bench::buildScoredWorld({OMNITOPO_FUZZ_CHECKPOINT_DIR "/room.yaml"}, 1, config());
    if (!built.ok()) __builtin_trap();
    return std::move(built).value();
  }();
  static const omnitopo::sim::ReachableSet reachable = s->tracker->reachable();
  s->tracker.emplace(*s->gt, reachable);
  return *s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<std::uint8_t> rest(data + 1, data + size);
  if (data[0] % 2 == 1) rest = omnitopo::explore::encodeCheckpoint(rest);
  auto payload = omnitopo::explore::decodeCheckpoint(rest);
  if (!payload.ok()) {
    if (payload.error().message.empty()) __builtin_trap();
    return 0;
  }
  omnitopo::explore::Checkpointing ckpt;
  ckpt.resume = std::move(payload).value();
  ckpt.resume_offset = omnitopo::explore::kCheckpointHeaderBytes;
  auto flight = omnitopo::bench::flyTopo(scoredWorld(), config(), {}, &ckpt);
  if (!flight.ok() && flight.error().message.empty()) __builtin_trap();
  return 0;
}
