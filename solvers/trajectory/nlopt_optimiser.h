#pragma once
// NLopt backend: L-BFGS on SplineCost::penalised (constraints as quadratic penalties).

#include "omnitopo/solvers/trajectory/optimiser.h"

namespace omnitopo::trajopt {

/// L-BFGS (NLopt LD_LBFGS) on the penalised cost.
class NloptOptimiser : public TrajectoryOptimiser {
 public:
  /// Options are not checked here (makeOptimiser checks them).
  explicit NloptOptimiser(const OptimiserOptions& options) : options_(options) {}
  Result<OptimiserResult> optimise(const SplineProblem& problem) override;
  /// "nlopt-lbfgs": constraints as penalties, deterministic.
  OptimiserSpecs specs() const override { return {"nlopt-lbfgs", false, true}; }

 private:
  OptimiserOptions options_;
};

}  // namespace omnitopo::trajopt
