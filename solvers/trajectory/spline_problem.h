#pragma once
// The trajectory optimisation problem both backends solve (spec/local.md LOCAL-5): a uniform cubic B-spline
// whose first three control points carry the start state and whose last ones put its end at p_end (at rest:
// the last three equal p_end; free velocity: the last one is eliminated so the curve ends at p_end exactly).
// The free control points are the variables. Objective: smoothness (∫|jerk|²), guide (distance of each
// control point to its reference), soft clearance (below clearance_safe). Constraints c ≤ 0 on the control
// polygon: speed and acceleration (convex hull, so they bound the whole curve) and hard clearance at samples.

#include <array>
#include <cstddef>
#include <vector>

#include "omnitopo/core/result.h"
#include "omnitopo/solvers/trajectory/bspline.h"
#include "omnitopo/solvers/trajectory/clearance_field.h"

namespace omnitopo::trajopt {

/// Weights of the cost terms; all ≥ 0.
struct Weights {
  double smoothness = 1.0;     ///< on Σ |jerk control point|² dt, (m/s³)² s
  double guide = 2.0;          ///< on Σ |Q_k - reference_k|², 1/m²
  double clearance = 200.0;    ///< on Σ max(0, clearance_safe - d)², 1/m²
  double feasibility = 500.0;  ///< penalty backends: on Σ max(0, c)² over the constraints
};

/// One optimisation problem.
struct SplineProblem {
  ///@{
  Vec3 p0 = Vec3::Zero(), v0 = Vec3::Zero(), a0 = Vec3::Zero();  ///< start state (world frame): m, m/s, m/s²
  ///@}
  Vec3 p_end = Vec3::Zero();    ///< where the curve ends
  bool end_at_rest = true;      ///< false: free end velocity
  double dt = 0.2;              ///< knot interval, seconds
  std::vector<Vec3> reference;  ///< one per control point (N ≥ 7): the guide, and the initial guess
  ///@{
  double v_max = 2.0, a_max = 2.0;  ///< limits the control polygon must meet, m/s and m/s²
  ///@}
  double clearance_safe = 0.4;  ///< metres: below this the soft clearance cost grows
  double clearance_hard = 0.2;  ///< metres: constraint at the samples
  int samples_per_span = 3;     ///< clearance samples per span (u = j / samples_per_span)
  /// Weights of the cost terms, all ≥ 0.
  Weights weights;
  const ClearanceField* field = nullptr;  ///< not owned; must outlive the solve
  /// Names the bad field.
  Status validate() const;
};

/// The problem as functions of the variable vector x (3 per free control point), shared by both backends.
class SplineCost {
 public:
  /// Precondition: problem.validate() is ok; the problem must outlive this object.
  explicit SplineCost(const SplineProblem& problem);
  /// Length of x: 3 per free control point (the first three points and the fixed or eliminated end points are not).
  std::size_t variables() const { return 3 * free_.size(); }
  /// Number of constraint values: speed, acceleration and clearance rows that depend on some variable.
  std::size_t constraints() const { return cons_.size(); }
  /// The variables of the reference control points (the initial guess).
  std::vector<double> initial() const;
  /// All N control points for variables x.
  std::vector<Vec3> controlPoints(const double* x) const;
  /// The spline for variables x, starting at t0.
  UniformBSpline spline(const double* x, double t0) const;
  /// Objective (smoothness + guide + soft clearance); grad (if not null) gets ∂/∂x, size variables().
  double objective(const double* x, double* grad) const;
  /// Constraint values c (size constraints(), c ≤ 0 is feasible); jac (if not null) gets the dense row-major
  /// Jacobian, constraints() x variables().
  void constraintValues(const double* x, double* c, double* jac) const;
  /// Gauss-Newton Hessian of obj_factor·objective + Σ_r lambda[r]·c_r (exact for the quadratic terms; the
  /// clearance field's curvature is dropped, so it is positive semi-definite for lambda ≥ 0), its lower
  /// triangle row by row ((0,0), (1,0), (1,1), (2,0), ...) into lower, variables()·(variables()+1)/2 values.
  void hessian(const double* x, double obj_factor, const double* lambda, double* lower) const;
  /// objective + weights.feasibility Σ max(0, c)²: what the penalty backend minimises and what both report.
  double penalised(const double* x, double* grad) const;
  /// The largest constraint value (≤ 0: feasible).
  double maxViolation(const double* x) const;

 private:
  enum class Kind { Speed, Acceleration, Clearance };
  struct Constraint {
    Kind kind;
    std::size_t first;  // first control point index
    double u;           // clearance sample position in its span
  };
  // Value of constraint r and its derivative by the (up to) four control points from cons_[r].first on.
  // For a clearance constraint, gap (if not null) gets clearance_safe minus the clearance.
  double constraintAt(std::size_t r, const std::vector<Vec3>& q, std::array<Vec3, 4>& d, double* gap = nullptr) const;
  // The objective, plus the feasibility penalty when with_penalty; one field query per sample.
  double evaluate(const double* x, double* grad, bool with_penalty) const;
  // d(value)/dQ for every control point, folded onto the variables (fixed points drop out, the eliminated end
  // point distributes onto the two before it).
  void fold(const std::vector<Vec3>& dQ, double* grad) const;

  const SplineProblem& p_;
  std::size_t n_ = 0;              // control points
  std::vector<int> var_of_;        // per control point: index of its variable block, or -1
  std::vector<std::size_t> free_;  // control point index of each variable block
  std::vector<Constraint> cons_;
};

}  // namespace omnitopo::trajopt
