#include "omnitopo/solvers/trajectory/optimiser.h"

#include <cmath>

#include "omnitopo/solvers/trajectory/ipopt_optimiser.h"
#include "omnitopo/solvers/trajectory/nlopt_optimiser.h"

namespace omnitopo::trajopt {

std::string backendName(Backend b) { return b == Backend::NLopt ? "nlopt" : "ipopt"; }

Status OptimiserOptions::validate() const {
  if (max_iterations < 1) return Error{"must be at least 1", "optimiser.max_iterations"};
  if (!(std::isfinite(tolerance) && tolerance > 0.0))
    return Error{"must be finite and positive", "optimiser.tolerance"};
  if (!(std::isfinite(max_seconds) && max_seconds >= 0.0))
    return Error{"must be finite and >= 0 (0: no budget)", "optimiser.max_seconds"};
  return Ok{};
}

std::unique_ptr<TrajectoryOptimiser> makeOptimiser(Backend backend, const OptimiserOptions& options) {
  OMNITOPO_EXPECTS("LOCAL-5", options.validate().ok());
  if (backend == Backend::NLopt) return std::make_unique<NloptOptimiser>(options);
  return std::make_unique<IpoptOptimiser>(options);
}

}  // namespace omnitopo::trajopt
