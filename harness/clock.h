#pragma once
// The time source the edge gives the modules: they take a clock as a function (core and planner read no clock),
// and every program that runs them passes this one.

namespace omnitopo::harness {

/// Seconds on the steady (monotonic) clock from an arbitrary origin: for durations and latencies only.
double steadySeconds();

}  // namespace omnitopo::harness
