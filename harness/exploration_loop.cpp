#include "omnitopo/harness/exploration_loop.h"

#include <algorithm>
#include <optional>
#include <string>

#include "omnitopo/core/contract.h"

namespace omnitopo::harness {

SinkVerdict TeeSink::send(const Frame& frame, const planner::Step& step) {
  const SinkVerdict a = first_.send(frame, step);
  const SinkVerdict b = second_.send(frame, step);
  return a == SinkVerdict::Stop || b == SinkVerdict::Stop ? SinkVerdict::Stop : SinkVerdict::Continue;
}

Result<LoopRecord> runExplorationLoop(FrameSource& source, planner::ExplorationPolicy& policy, CommandSink& sink,
                                      LoopRecord resumed, const BetweenFrames& between) {
  LoopRecord rec = std::move(resumed);
  for (std::size_t frame_index = rec.iterations;; ++frame_index) {
    std::optional<Frame> frame = source.next();
    if (!frame) break;
    const std::string at = "frame " + std::to_string(frame_index);
    std::optional<Result<planner::Step>> tried;
    try {
      tried.emplace(policy.step(*frame));
    } catch (const ContractViolation& v) {
      // Only under the report policy (a flight build): a bug in the planner, reported by its clause; nothing of
      // this frame reached the sink, and the edge holds the vehicle as for any planner failure.
      OMNITOPO_ENSURES("HARN-4", rec.iterations == frame_index && rec.timings.size() == frame_index);
      return Error{v.what(), at + ": contract " + v.clause()};
    }
    const Result<planner::Step>& step = *tried;
    if (!step.ok()) return Error{step.error().message, at + ": " + step.error().where};
    ++rec.iterations;
    rec.timings.push_back(step.value().timing);
    rec.peak_memory.graph = std::max(rec.peak_memory.graph, step.value().memory.graph);
    rec.peak_memory.local_grid = std::max(rec.peak_memory.local_grid, step.value().memory.local_grid);
    const SinkVerdict verdict = sink.send(*frame, step.value());
    if (step.value().command.finished) {
      rec.finished = true;
      break;
    }
    if (verdict == SinkVerdict::Stop) break;
    if (between && between(rec) == SinkVerdict::Stop) break;
  }
  return rec;
}

}  // namespace omnitopo::harness
