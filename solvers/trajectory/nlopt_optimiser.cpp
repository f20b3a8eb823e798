#include "omnitopo/solvers/trajectory/nlopt_optimiser.h"

#include <nlopt.h>

#include <algorithm>
#include <memory>

namespace omnitopo::trajopt {

namespace {
// The penalised cost divided by its value at the reference: L-BFGS's line search fails on costs of 1e5.
struct Scaled {
  const SplineCost* cost;
  double scale;
};

double penalisedCost(unsigned n, const double* x, double* grad, void* data) {
  const auto* s = static_cast<const Scaled*>(data);
  const double f = s->cost->penalised(x, grad);
  if (grad)
    for (unsigned i = 0; i < n; ++i) grad[i] *= s->scale;
  return f * s->scale;
}
}  // namespace

Result<OptimiserResult> NloptOptimiser::optimise(const SplineProblem& problem) {
  if (Status s = problem.validate(); !s) return s.error();
  const SplineCost cost(problem);
  std::vector<double> x = cost.initial();
  const std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(
      nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(x.size())), &nlopt_destroy);
  if (!opt) return Error{"nlopt_create failed", "optimiser.nlopt"};
  Scaled scaled{&cost, 1.0 / std::max(1.0, cost.penalised(x.data(), nullptr))};
  nlopt_set_min_objective(opt.get(), &penalisedCost, &scaled);
  nlopt_set_maxeval(opt.get(), options_.max_iterations);
  nlopt_set_ftol_rel(opt.get(), options_.tolerance);
  if (options_.max_seconds > 0.0) nlopt_set_maxtime(opt.get(), options_.max_seconds);
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(opt.get(), x.data(), &f);
  OptimiserResult out;
  out.control = cost.controlPoints(x.data());
  out.iterations = nlopt_get_numevals(opt.get());
  out.cost = cost.penalised(x.data(), nullptr);
  out.max_violation = cost.maxViolation(x.data());
  // MAXEVAL_REACHED and ROUNDOFF_LIMITED still leave the best point in x; the certificate judges it.
  out.converged = r > 0 && r != NLOPT_MAXEVAL_REACHED && r != NLOPT_MAXTIME_REACHED;
  return out;
}

}  // namespace omnitopo::trajopt
