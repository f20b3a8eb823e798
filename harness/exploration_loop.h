#pragma once
// One exploration loop for simulated and real flight: frames come from a FrameSource (the simulator's sensor, a
// ROS subscription, a bag), the policy plans, and each step goes to a CommandSink (the simulated vehicle, the
// setpoint publishers, a bag). The loop, its record and its timings are the same code whatever the source and sink.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/planner/exploration_policy.h"

namespace omnitopo::harness {

/// Where pose-stamped clouds come from.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame (stamps increasing), or nullopt when the source has ended (time out, end of a bag, shutdown).
  virtual std::optional<Frame> next() = 0;
};

/// What the loop does after a sink took a step.
enum class SinkVerdict {
  Continue,  ///< go on with the next frame
  Stop,      ///< end the loop (the simulated vehicle collided, the node was stopped)
};

/// Where the policy's steps go: the command (trajectory) with the iteration's timings and memory.
class CommandSink {
 public:
  virtual ~CommandSink() = default;
  /// The policy's step on `frame`. Also called for the step that finished exploration, after which the loop ends.
  virtual SinkVerdict send(const Frame& frame, const planner::Step& step) = 0;
};

/// Sends each step to both sinks (a run recorded to a bag while it flies); stops when either says stop.
class TeeSink final : public CommandSink {
 public:
  TeeSink(CommandSink& first, CommandSink& second) : first_(first), second_(second) {}
  SinkVerdict send(const Frame& frame, const planner::Step& step) override;

 private:
  CommandSink& first_;
  CommandSink& second_;
};

/// What the loop saw, whatever the source and sink.
struct LoopRecord {
  bool finished = false;  ///< the policy declared completion
  std::size_t iterations = 0;
  std::vector<planner::IterationTiming> timings;  ///< one per iteration
  planner::MapMemory peak_memory;                 ///< largest over the run, per field
};

/// Called between two frames, after the sink took a step that did not end the loop, with the record so far (a
/// checkpoint is taken there, CKPT-3); Stop ends the loop as if the process had been interrupted.
using BetweenFrames = std::function<SinkVerdict(const LoopRecord& so_far)>;

/// Runs the policy on the source's frames until it finishes, the source ends or the sink stops the loop. Error
/// when the policy rejects a frame (its `where` names the frame's index in the loop), and in a build with the
/// report contract policy when a contract fails inside the policy (HARN-4: `where` also names the clause).
/// resumed: the record of the frames flown before a checkpoint (the loop goes on from its iteration count);
/// between, when given, is called between every two frames.
Result<LoopRecord> runExplorationLoop(FrameSource& source, planner::ExplorationPolicy& policy, CommandSink& sink,
                                      LoopRecord resumed = {}, const BetweenFrames& between = {});

}  // namespace omnitopo::harness
