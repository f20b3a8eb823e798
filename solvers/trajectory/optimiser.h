#pragma once
// One interface for the trajectory optimisers (spec/local.md LOCAL-5), two backends: NLopt (L-BFGS on the
// penalised problem) and Ipopt (interior point with the speed, acceleration and clearance constraints explicit).

#include <memory>
#include <string>
#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/solvers/trajectory/spline_problem.h"

namespace omnitopo::trajopt {

/// Which backend.
enum class Backend { NLopt, Ipopt };

/// "nlopt" or "ipopt".
std::string backendName(Backend b);

/// What a backend guarantees, as data.
struct OptimiserSpecs {
  std::string name;                   ///< "nlopt-lbfgs", "ipopt"
  bool explicit_constraints = false;  ///< true: constraints are handled as constraints, not as penalties
  bool deterministic = true;          ///< the same problem gives the same answer
};

/// Limits of one solve.
struct OptimiserOptions {
  int max_iterations = 100;  ///< NLopt: objective evaluations; Ipopt: iterations
  double tolerance = 1e-4;   ///< relative tolerance on the cost (NLopt), overall tolerance (Ipopt)
  /// Time budget of one solve, seconds: NLopt's maxtime (wall clock), Ipopt's max_cpu_time (process CPU time);
  /// the best point found is returned when it runs out (converged false). 0: none, the default, because a
  /// budget makes a run depend on the machine's speed and load (runs are bit for bit only without one).
  double max_seconds = 0.0;
  /// Names the bad field.
  Status validate() const;
};

/// What a solve produced. `converged` false still returns the best point found.
struct OptimiserResult {
  std::vector<Vec3> control;   ///< all N control points
  int iterations = 0;          ///< evaluations (NLopt) or iterations (Ipopt)
  double cost = 0.0;           ///< SplineCost::penalised at the result (comparable across backends)
  double max_violation = 0.0;  ///< largest constraint value at the result (≤ 0: feasible control polygon)
  bool converged = false;      ///< the backend reported success
};

/// A trajectory optimiser.
class TrajectoryOptimiser {
 public:
  virtual ~TrajectoryOptimiser() = default;
  /// Optimise from the problem's reference; Error when the problem is invalid or the backend cannot run.
  virtual Result<OptimiserResult> optimise(const SplineProblem& problem) = 0;
  /// What this backend is and guarantees (the conformance suite reads it).
  virtual OptimiserSpecs specs() const = 0;
};

/// A new optimiser of the given backend; precondition: options.validate() is ok.
std::unique_ptr<TrajectoryOptimiser> makeOptimiser(Backend backend, const OptimiserOptions& options);

}  // namespace omnitopo::trajopt
