#pragma once
// Ipopt backend: interior point (Ipopt's C++ TNLP interface) with the objective of SplineCost and its speed,
// acceleration and clearance constraints explicit (c ≤ 0); the Gauss-Newton Hessian of SplineCost, dense Jacobian
// (a few dozen variables).

#include <memory>

#include "omnitopo/solvers/trajectory/optimiser.h"

namespace omnitopo::trajopt {

/// Ipopt on the constrained problem.
class IpoptOptimiser : public TrajectoryOptimiser {
 public:
  /// Options are not checked here (makeOptimiser checks them); the Ipopt application is created on the
  /// first optimise(), so construction is cheap and cannot fail.
  explicit IpoptOptimiser(const OptimiserOptions& options);
  ~IpoptOptimiser() override;
  /// Not copyable: a copy would share one Ipopt application, which is not safe to use from two threads.
  IpoptOptimiser(const IpoptOptimiser&) = delete;
  /// Not copyable (see the copy constructor).
  IpoptOptimiser& operator=(const IpoptOptimiser&) = delete;
  Result<OptimiserResult> optimise(const SplineProblem& problem) override;
  /// "ipopt": explicit constraints, deterministic.
  OptimiserSpecs specs() const override { return {"ipopt", true, true}; }

 private:
  OptimiserOptions options_;
  struct App;  // the Ipopt application, created on the first solve and reused
  std::unique_ptr<App> app_;
};

}  // namespace omnitopo::trajopt
