#pragma once
// A clock passed in by the caller: perception/ reads none itself, so stage timings are measured only when the
// edge hands one over.

namespace omnitopo::perception {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Monotonic time, seconds.
  virtual double seconds() const = 0;
};

}  // namespace omnitopo::perception
