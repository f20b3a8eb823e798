#include "omnitopo/solvers/trajectory/ipopt_optimiser.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>

namespace omnitopo::trajopt {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// SplineCost seen through Ipopt's TNLP: variables unbounded, constraints c(x) ≤ 0.
class SplineTnlp : public Ipopt::TNLP {
 public:
  explicit SplineTnlp(const SplineCost& cost)
      : cost_(cost), n_(static_cast<Index>(cost.variables())), m_(static_cast<Index>(cost.constraints())) {}
  std::vector<double> x;  // the final (or last) point

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = n_;
    m = m_;
    nnz_jac_g = n_ * m_;
    nnz_h_lag = n_ * (n_ + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    std::fill(x_l, x_l + n, -1e19);
    std::fill(x_u, x_u + n, 1e19);
    std::fill(g_l, g_l + m, -1e19);
    std::fill(g_u, g_u + m, 0.0);
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x0, bool, Number*, Number*, Index, bool, Number*) override {
    const std::vector<double> init = cost_.initial();
    std::copy(init.begin(), init.begin() + n, x0);
    return true;
  }
  bool eval_f(Index, const Number* x0, bool, Number& f) override {
    f = cost_.objective(x0, nullptr);
    return true;
  }
  bool eval_grad_f(Index, const Number* x0, bool, Number* g) override {
    cost_.objective(x0, g);
    return true;
  }
  bool eval_g(Index, const Number* x0, bool, Index, Number* g) override {
    cost_.constraintValues(x0, g, nullptr);
    return true;
  }
  bool eval_jac_g(Index, const Number* x0, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      for (Index r = 0; r < m_; ++r)
        for (Index c = 0; c < n_; ++c) {
          rows[r * n_ + c] = r;
          cols[r * n_ + c] = c;
        }
      return true;
    }
    g_.resize(static_cast<std::size_t>(m_));
    cost_.constraintValues(x0, g_.data(), values);
    return true;
  }
  bool eval_h(Index, const Number* x0, bool, Number obj_factor, Index, const Number* lambda, bool, Index, Index* rows,
              Index* cols, Number* values) override {
    if (values == nullptr) {
      Index k = 0;
      for (Index r = 0; r < n_; ++r)
        for (Index c = 0; c <= r; ++c) {
          rows[k] = r;
          cols[k++] = c;
        }
      return true;
    }
    cost_.hessian(x0, obj_factor, lambda, values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x0, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x.assign(x0, x0 + n);
  }

 private:
  const SplineCost& cost_;
  Index n_, m_;
  std::vector<double> g_;
};

}  // namespace

struct IpoptOptimiser::App {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

IpoptOptimiser::IpoptOptimiser(const OptimiserOptions& options) : options_(options) {}

IpoptOptimiser::~IpoptOptimiser() = default;

Result<OptimiserResult> IpoptOptimiser::optimise(const SplineProblem& problem) {
  if (Status s = problem.validate(); !s) return s.error();
  const SplineCost cost(problem);
  if (!app_) {  // one application per optimiser: creating and initialising it costs more than a small solve
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", 0);
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    app->Options()->SetIntegerValue("max_iter", options_.max_iterations);
    app->Options()->SetNumericValue("tol", options_.tolerance);
    app->Options()->SetNumericValue("acceptable_tol", 10.0 * options_.tolerance);
    if (options_.max_seconds > 0.0) app->Options()->SetNumericValue("max_cpu_time", options_.max_seconds);
    if (app->Initialize() != Ipopt::Solve_Succeeded) return Error{"Ipopt failed to initialise", "optimiser.ipopt"};
    app_ = std::make_unique<App>(App{app});
  }
  Ipopt::IpoptApplication* app = Ipopt::GetRawPtr(app_->app);
  Ipopt::SmartPtr<SplineTnlp> nlp = new SplineTnlp(cost);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  OptimiserResult out;
  const std::vector<double> x = nlp->x.size() == cost.variables() ? nlp->x : cost.initial();
  out.control = cost.controlPoints(x.data());
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  out.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
  out.cost = cost.penalised(x.data(), nullptr);
  out.max_violation = cost.maxViolation(x.data());
  out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  return out;
}

}  // namespace omnitopo::trajopt
