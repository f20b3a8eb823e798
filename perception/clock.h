#pragma once
// A clock passed in by the caller: perception/ reads none itself, so stage timings are measured only when the
// edge hands one over.

namespace omnitopo::perception {

/// A monotonic time source for stage timings; perception/ never reads a clock of its own.
class Clock {
 public:
  virtual ~Clock() = default;
  /// Monotonic time, seconds.
  virtual double seconds() const = 0;
};

}  // namespace omnitopo::perception
