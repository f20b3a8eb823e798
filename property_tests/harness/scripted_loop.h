#pragma once
// A scripted exploration loop for the harness tests: a source of n empty frames, a policy that finishes, rejects
// a frame or breaks a contract at a chosen step, and a sink that counts and can stop the loop.

#include <optional>
#include <string>

#include "omnitopo/core/result.h"
#include "omnitopo/harness/exploration_loop.h"

namespace omnitopo::harness::test {

struct Frames : FrameSource {
  int left;
  int given = 0;
  explicit Frames(int n) : left(n) {}
  std::optional<Frame> next() override {
    if (left-- <= 0) return std::nullopt;
    Frame f;
    f.stamp_s = 0.1 * given++;
    return f;
  }
};

struct Scripted : planner::ExplorationPolicy {
  int finish_at = -1, fail_at = -1, violate_at = -1, steps = 0;
  Result<planner::Step> step(const Frame&) override {
    const int i = steps++;
    if (i == fail_at) return Error{"bad attitude", "frame.T_W_B"};
    if (i == violate_at) {
      const Result<int> bug = Error{"not there", "test"};
      (void)bug.value();  // a bug: the value of an Error (RESULT-1)
    }
    planner::Step s;
    s.command.trajectory = planner::Trajectory::hold(Vec3::Zero(), 0.0);
    s.command.finished = i == finish_at;
    s.timing.total_ms = i;
    s.memory.graph = static_cast<std::size_t>(10 * i);
    return s;
  }
  std::string name() const override { return "scripted"; }
};

struct Sink : CommandSink {
  int stop_at = -1, sent = 0;
  SinkVerdict send(const Frame&, const planner::Step&) override {
    return sent++ == stop_at ? SinkVerdict::Stop : SinkVerdict::Continue;
  }
};

}  // namespace omnitopo::harness::test
