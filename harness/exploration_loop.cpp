#include "omnitopo/harness/exploration_loop.h"

#include <algorithm>
#include <string>

namespace omnitopo::harness {

SinkVerdict TeeSink::send(const Frame& frame, const planner::Step& step) {
  const SinkVerdict a = first_.send(frame, step);
  const SinkVerdict b = second_.send(frame, step);
  return a == SinkVerdict::Stop || b == SinkVerdict::Stop ? SinkVerdict::Stop : SinkVerdict::Continue;
}

Result<LoopRecord> runExplorationLoop(FrameSource& source, planner::ExplorationPolicy& policy, CommandSink& sink) {
  LoopRecord rec;
  for (std::size_t frame_index = 0;; ++frame_index) {
    std::optional<Frame> frame = source.next();
    if (!frame) break;
    auto step = policy.step(*frame);
    if (!step.ok())
      return Error{step.error().message, "frame " + std::to_string(frame_index) + ": " + step.error().where};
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
  }
  return rec;
}

}  // namespace omnitopo::harness
