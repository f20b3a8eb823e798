#include "omnitopo/solvers/trajectory/spline_problem.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Dense>

namespace omnitopo::trajopt {

namespace {
bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }
bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

Status SplineProblem::validate() const {
  if (!(p0.allFinite() && v0.allFinite() && a0.allFinite())) return Error{"must be finite", "spline.start"};
  if (!p_end.allFinite()) return Error{"must be finite", "spline.p_end"};
  if (!finitePositive(dt)) return Error{"must be finite and positive", "spline.dt"};
  if (reference.size() < 7) return Error{"needs at least 7 control points (4 spans)", "spline.reference"};
  for (std::size_t k = 0; k < reference.size(); ++k)
    if (!reference[k].allFinite()) return Error{"is not finite", "spline.reference[" + std::to_string(k) + "]"};
  if (!finitePositive(v_max)) return Error{"must be finite and positive", "spline.v_max"};
  if (!finitePositive(a_max)) return Error{"must be finite and positive", "spline.a_max"};
  if (!finitePositive(clearance_hard)) return Error{"must be finite and positive", "spline.clearance_hard"};
  if (!(std::isfinite(clearance_safe) && clearance_safe >= clearance_hard))
    return Error{"must be finite and ≥ clearance_hard", "spline.clearance_safe"};
  if (samples_per_span < 1) return Error{"must be at least 1", "spline.samples_per_span"};
  if (!(finiteNonNegative(weights.smoothness) && finiteNonNegative(weights.guide) &&
        finiteNonNegative(weights.clearance) && finiteNonNegative(weights.feasibility)))
    return Error{"must be finite and ≥ 0", "spline.weights"};
  if (field == nullptr) return Error{"a clearance field is needed", "spline.field"};
  return Ok{};
}

SplineCost::SplineCost(const SplineProblem& problem) : p_(problem), n_(problem.reference.size()) {
  OMNITOPO_EXPECTS("LOCAL-5", problem.validate().ok());
  const std::size_t last_free = p_.end_at_rest ? n_ - 4 : n_ - 2;
  var_of_.assign(n_, -1);
  for (std::size_t k = 3; k <= last_free; ++k) {
    var_of_[k] = static_cast<int>(free_.size());
    free_.push_back(k);
  }
  // A control point moves with x when it is a variable or the eliminated end point.
  auto moves = [&](std::size_t k) { return var_of_[k] >= 0 || (!p_.end_at_rest && k == n_ - 1); };
  for (std::size_t i = 0; i + 1 < n_; ++i)
    if (moves(i) || moves(i + 1)) cons_.push_back({Kind::Speed, i, 0.0});
  for (std::size_t i = 0; i + 2 < n_; ++i)
    if (moves(i) || moves(i + 1) || moves(i + 2)) cons_.push_back({Kind::Acceleration, i, 0.0});
  for (std::size_t i = 0; i + 3 < n_; ++i)
    for (int j = 0; j < p_.samples_per_span; ++j) {
      const double u = static_cast<double>(j) / p_.samples_per_span;
      const auto w = basisWeights(u);
      bool varies = false;
      for (std::size_t m = 0; m < 4; ++m) varies |= w[m] > 0.0 && moves(i + m);
      if (varies) cons_.push_back({Kind::Clearance, i, u});
    }
}

std::vector<double> SplineCost::initial() const {
  std::vector<double> x(variables());
  for (std::size_t b = 0; b < free_.size(); ++b)
    for (int d = 0; d < 3; ++d) x[3 * b + d] = p_.reference[free_[b]][d];
  return x;
}

std::vector<Vec3> SplineCost::controlPoints(const double* x) const {
  std::vector<Vec3> q(n_, p_.p_end);
  const auto start = startControlPoints(p_.p0, p_.v0, p_.a0, p_.dt);
  std::copy(start.begin(), start.end(), q.begin());
  for (std::size_t b = 0; b < free_.size(); ++b) q[free_[b]] = Vec3(x[3 * b], x[3 * b + 1], x[3 * b + 2]);
  if (!p_.end_at_rest) q[n_ - 1] = 6.0 * p_.p_end - q[n_ - 3] - 4.0 * q[n_ - 2];
  return q;
}

UniformBSpline SplineCost::spline(const double* x, double t0) const { return {t0, p_.dt, controlPoints(x)}; }

void SplineCost::fold(const std::vector<Vec3>& dQ, double* grad) const {
  std::fill(grad, grad + variables(), 0.0);
  auto add = [&](std::size_t k, const Vec3& g) {
    if (var_of_[k] < 0) return;
    for (int d = 0; d < 3; ++d) grad[3 * var_of_[k] + d] += g[d];
  };
  for (std::size_t k = 0; k < n_; ++k) add(k, dQ[k]);
  if (!p_.end_at_rest) {
    add(n_ - 3, -dQ[n_ - 1]);
    add(n_ - 2, -4.0 * dQ[n_ - 1]);
  }
}

double SplineCost::objective(const double* x, double* grad) const { return evaluate(x, grad, false); }

double SplineCost::penalised(const double* x, double* grad) const { return evaluate(x, grad, true); }

double SplineCost::evaluate(const double* x, double* grad, bool with_penalty) const {
  const std::vector<Vec3> q = controlPoints(x);
  std::vector<Vec3> dQ(n_, Vec3::Zero());
  double cost = 0.0;
  const double dt = p_.dt, dt3 = dt * dt * dt;
  for (std::size_t i = 0; i + 3 < n_; ++i) {
    const Vec3 jerk = (q[i + 3] - 3.0 * q[i + 2] + 3.0 * q[i + 1] - q[i]) / dt3;
    cost += p_.weights.smoothness * jerk.squaredNorm() * dt;
    const Vec3 g = 2.0 * p_.weights.smoothness * dt / dt3 * jerk;
    dQ[i + 3] += g;
    dQ[i + 2] -= 3.0 * g;
    dQ[i + 1] += 3.0 * g;
    dQ[i] -= g;
  }
  for (std::size_t k = 3; k < n_; ++k) {
    const Vec3 e = q[k] - p_.reference[k];
    cost += p_.weights.guide * e.squaredNorm();
    dQ[k] += 2.0 * p_.weights.guide * e;
  }
  std::array<Vec3, 4> d;
  for (std::size_t r = 0; r < cons_.size(); ++r) {
    const Constraint& c = cons_[r];
    double gap = 0.0;  // soft clearance: how far below clearance_safe
    const double value = constraintAt(r, q, d, &gap);
    if (c.kind == Kind::Clearance && gap > 0.0) {
      // d holds -w_m ∇clearance / clearance_hard: the soft term's derivative is that times -2 w gap hard.
      cost += p_.weights.clearance * gap * gap;
      for (std::size_t m = 0; m < 4; ++m)
        dQ[c.first + m] += 2.0 * p_.weights.clearance * gap * p_.clearance_hard * d[m];
    }
    if (!with_penalty || value <= 0.0) continue;
    cost += p_.weights.feasibility * value * value;
    for (std::size_t m = 0; m < 4 && c.first + m < n_; ++m)
      dQ[c.first + m] += 2.0 * p_.weights.feasibility * value * d[m];
  }
  if (grad) fold(dQ, grad);
  return cost;
}

double SplineCost::constraintAt(std::size_t r, const std::vector<Vec3>& q, std::array<Vec3, 4>& d, double* gap) const {
  const Constraint& k = cons_[r];
  const double dt = p_.dt;
  d.fill(Vec3::Zero());
  if (k.kind == Kind::Speed) {
    const Vec3 v = (q[k.first + 1] - q[k.first]) / dt;
    d[1] = 2.0 * v / (p_.v_max * p_.v_max * dt);
    d[0] = -d[1];
    return v.squaredNorm() / (p_.v_max * p_.v_max) - 1.0;
  }
  if (k.kind == Kind::Acceleration) {
    const Vec3 a = (q[k.first] - 2.0 * q[k.first + 1] + q[k.first + 2]) / (dt * dt);
    d[0] = 2.0 * a / (p_.a_max * p_.a_max * dt * dt);
    d[1] = -2.0 * d[0];
    d[2] = d[0];
    return a.squaredNorm() / (p_.a_max * p_.a_max) - 1.0;
  }
  const auto w = basisWeights(k.u);
  Vec3 pos = Vec3::Zero();
  for (std::size_t m = 0; m < 4; ++m) pos += w[m] * q[k.first + m];
  Vec3 g;
  const double clearance = p_.field->clearance(pos, &g);
  if (gap) *gap = p_.clearance_safe - clearance;
  for (std::size_t m = 0; m < 4; ++m) d[m] = -w[m] / p_.clearance_hard * g;
  return (p_.clearance_hard - clearance) / p_.clearance_hard;
}

void SplineCost::constraintValues(const double* x, double* c, double* jac) const {
  const std::vector<Vec3> q = controlPoints(x);
  std::vector<Vec3> dQ;
  std::array<Vec3, 4> d;
  for (std::size_t r = 0; r < cons_.size(); ++r) {
    c[r] = constraintAt(r, q, d);
    if (!jac) continue;
    dQ.assign(n_, Vec3::Zero());
    for (std::size_t m = 0; m < 4 && cons_[r].first + m < n_; ++m) dQ[cons_[r].first + m] = d[m];
    fold(dQ, jac + r * variables());
  }
}

void SplineCost::hessian(const double* x, double obj_factor, const double* lambda, double* lower) const {
  const std::vector<Vec3> q = controlPoints(x);
  const auto N = static_cast<Eigen::Index>(n_);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(N, N);          // isotropic terms: H ⊗ I3
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3 * N, 3 * N);  // the rest, per coordinate
  const double dt = p_.dt;
  const std::array<double, 4> jerk{-1.0, 3.0, -3.0, 1.0};
  const double ws = obj_factor * 2.0 * p_.weights.smoothness * dt / std::pow(dt, 6);
  for (Eigen::Index i = 0; i + 3 < N; ++i)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) H(i + a, i + b) += ws * jerk[a] * jerk[b];
  for (Eigen::Index k = 3; k < N; ++k) H(k, k) += obj_factor * 2.0 * p_.weights.guide;
  for (std::size_t r = 0; r < cons_.size(); ++r) {
    const Constraint& c = cons_[r];
    const auto i = static_cast<Eigen::Index>(c.first);
    if (c.kind == Kind::Speed) {
      const double w = lambda[r] * 2.0 / (p_.v_max * p_.v_max * dt * dt);
      H(i, i) += w;
      H(i + 1, i + 1) += w;
      H(i, i + 1) -= w;
      H(i + 1, i) -= w;
    } else if (c.kind == Kind::Acceleration) {
      const std::array<double, 3> acc{1.0, -2.0, 1.0};
      const double w = lambda[r] * 2.0 / (p_.a_max * p_.a_max * std::pow(dt, 4));
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) H(i + a, i + b) += w * acc[a] * acc[b];
    } else {
      const auto wb = basisWeights(c.u);
      Vec3 pos = Vec3::Zero();
      for (std::size_t m = 0; m < 4; ++m) pos += wb[m] * q[c.first + m];
      Vec3 g;
      const double gap = p_.clearance_safe - p_.field->clearance(pos, &g);
      if (gap <= 0.0) continue;
      const Eigen::Matrix3d ggt = obj_factor * 2.0 * p_.weights.clearance * g * g.transpose();
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) G.block<3, 3>(3 * (i + a), 3 * (i + b)) += wb[a] * wb[b] * ggt;
    }
  }
  for (Eigen::Index a = 0; a < N; ++a)
    for (Eigen::Index b = 0; b < N; ++b)
      if (H(a, b) != 0.0) G.block<3, 3>(3 * a, 3 * b).diagonal().array() += H(a, b);
  // Variables to control points: Q = P x + constant.
  const auto nv = static_cast<Eigen::Index>(variables());
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(3 * N, nv);
  for (Eigen::Index k = 0; k < N; ++k)
    if (var_of_[k] >= 0) P.block<3, 3>(3 * k, 3 * var_of_[k]).setIdentity();
  if (!p_.end_at_rest) {
    P.block<3, 3>(3 * (N - 1), 3 * var_of_[n_ - 3]).diagonal().setConstant(-1.0);
    P.block<3, 3>(3 * (N - 1), 3 * var_of_[n_ - 2]).diagonal().setConstant(-4.0);
  }
  const Eigen::MatrixXd Hx = P.transpose() * G * P;
  std::size_t n = 0;
  for (Eigen::Index r = 0; r < nv; ++r)
    for (Eigen::Index c = 0; c <= r; ++c) lower[n++] = Hx(r, c);
}

double SplineCost::maxViolation(const double* x) const {
  std::vector<double> c(constraints());
  constraintValues(x, c.data(), nullptr);
  return c.empty() ? -1.0 : *std::max_element(c.begin(), c.end());
}

}  // namespace omnitopo::trajopt
