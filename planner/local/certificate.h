#pragma once
// The certificate (spec/local.md LOCAL-4): a trajectory is checked before it is flown, independently of the
// optimiser that made it, by dense sampling of the Trajectory itself (not of control points): speed, acceleration
// and clearance in the local grid, and that it stays inside the grid's window.

#include <cstddef>

#include "omnitopo/core/result.h"
#include "omnitopo/planner/local/local_grid.h"
#include "omnitopo/planner/trajectory.h"

namespace omnitopo::planner {

/// Limits the certificate checks.
struct CertificateConfig {
  double v_max = 2.0;       ///< m/s
  double a_max = 2.0;       ///< m/s²
  double sample_dt = 0.01;  ///< seconds between samples, at most
  /// min_clearance_m is exact when below this (and never below the vehicle radius's verdict); above it, a lower
  /// bound on the samples' least clearanceBound that is itself at least this.
  double exact_clearance_m = 0.3;
  /// Names the bad field.
  Status validate() const;
};

/// What the samples showed.
struct Certificate {
  double max_speed = 0.0;  ///< m/s over the samples
  double max_acc = 0.0;    ///< m/s² over the samples
  /// Least LocalGrid::clearanceBound over the samples (negative: left the window) when that is below
  /// CertificateConfig::exact_clearance_m; otherwise a lower bound on it of at least exact_clearance_m.
  double min_clearance_m = 0.0;
  /// Samples taken, both ends included (1 for a trajectory with nothing left after from_t).
  std::size_t samples = 0;
  std::size_t reads = 0;       ///< samples whose clearanceBound was read (the others were bounded by a nearby one)
  bool inside_window = false;  ///< every sample inside the grid's window
  /// All limits met: every sample finite and inside the window, max_speed ≤ v_max, max_acc ≤ a_max (both within a
  /// relative 1e-9), min_clearance_m ≥ the vehicle radius.
  bool ok = false;
};

/// Samples traj from max(from_t, start) to its end every ≤ cfg.sample_dt (both ends included); precondition:
/// cfg.validate() is ok and from_t is finite.
Certificate certify(const Trajectory& traj, const LocalGrid& grid, const CertificateConfig& cfg, double from_t);

}  // namespace omnitopo::planner
