// One conformance suite that every trajectory optimiser backend passes (spec/local.md LOCAL-5).

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ranges>

#include "omnitopo/solvers/trajectory/optimiser.h"

using namespace omnitopo;
using namespace omnitopo::trajopt;

namespace {

// Clearance to a set of spheres, exact, with its gradient.
struct SphereField : ClearanceField {
  std::vector<std::pair<Vec3, double>> spheres;
  double clearance(const Vec3& p, Vec3* grad) const override {
    double best = 10.0;
    Vec3 g = Vec3::Zero();
    for (const auto& [c, r] : spheres)
      if (const double d = (p - c).norm() - r; d < best) {
        best = d;
        g = (p - c).normalized();
      }
    if (grad) *grad = g;
    return best;
  }
};

Vec3 genVec(int range) {
  return Vec3(*rc::gen::inRange(-range, range), *rc::gen::inRange(-range, range), *rc::gen::inRange(-range, range)) /
         100.0;
}

// A straight reference from the start state's position to p_end, slow enough to be feasible.
SplineProblem genProblem(const ClearanceField& field) {
  SplineProblem p;
  p.p0 = genVec(100);
  p.v0 = genVec(60);
  p.a0 = genVec(60);
  const double yaw = *rc::gen::inRange(0, 628) / 100.0, L = *rc::gen::inRange(150, 300) / 100.0;
  p.p_end = p.p0 + L * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
  p.end_at_rest = *rc::gen::arbitrary<bool>();
  const int spans = *rc::gen::inRange(6, 14);
  const double T = L / 0.8 + 1.5;
  p.dt = T / spans;
  for (int k = 0; k < spans + 3; ++k) {
    const double s = std::clamp((k - 1.0) / spans, 0.0, 1.0);
    p.reference.push_back(p.p0 + s * (p.p_end - p.p0));
  }
  p.field = &field;
  return p;
}

double minClearanceAlong(const UniformBSpline& s, const ClearanceField& field) {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.spans(); ++i) {
    const SpanCoefficients c = s.span(i);
    for (int j = 0; j <= 20; ++j) {
      const double tau = s.dt * j / 20.0;
      const Vec3 p = c.col(0) + tau * (c.col(1) + tau * (c.col(2) + tau * c.col(3)));
      m = std::min(m, field.clearance(p, nullptr));
    }
  }
  return m;
}

class OptimiserConformance : public ::testing::TestWithParam<Backend> {
 protected:
  std::unique_ptr<TrajectoryOptimiser> make() const { return makeOptimiser(GetParam(), OptimiserOptions{}); }
};

}  // namespace

// spec: LOCAL-5
TEST_P(OptimiserConformance, keepsTheStartStateAndTheEnd) {
  EXPECT_TRUE(rc::check("start state and end", [&] {
    const SphereField empty;
    const SplineProblem prob = genProblem(empty);
    const auto r = make()->optimise(prob);
    RC_ASSERT(r.ok());
    const UniformBSpline s{0.0, prob.dt, r.value().control};
    RC_ASSERT(s.control.size() == prob.reference.size());
    const SpanCoefficients first = s.span(0), last = s.span(s.spans() - 1);
    RC_ASSERT((first.col(0) - prob.p0).norm() < 1e-9);
    RC_ASSERT((first.col(1) - prob.v0).norm() < 1e-9);
    RC_ASSERT((2.0 * first.col(2) - prob.a0).norm() < 1e-9);
    const double T = prob.dt;
    const Vec3 end = last.col(0) + T * (last.col(1) + T * (last.col(2) + T * last.col(3)));
    RC_ASSERT((end - prob.p_end).norm() < 1e-9);
    if (prob.end_at_rest) {
      RC_ASSERT((last.col(1) + T * (2.0 * last.col(2) + 3.0 * T * last.col(3))).norm() < 1e-9);
      RC_ASSERT((2.0 * last.col(2) + 6.0 * T * last.col(3)).norm() < 1e-9);
    }
  }));
}

// spec: LOCAL-5
TEST_P(OptimiserConformance, improvesTheCostAndIsFeasibleWhenThereIsTime) {
  EXPECT_TRUE(rc::check("feasible and no worse", [&] {
    const SphereField empty;
    SplineProblem prob = genProblem(empty);
    prob.v0 = prob.v0.cwiseMin(0.3).cwiseMax(-0.3);
    prob.a0 = Vec3::Zero();
    const SplineCost cost(prob);
    const auto x0 = cost.initial();
    const auto r = make()->optimise(prob).value();
    RC_ASSERT(r.cost <= cost.penalised(x0.data(), nullptr) + 1e-9);
    RC_ASSERT(r.max_violation <= 1e-3);
    RC_ASSERT(r.iterations >= 1);
  }));
}

// spec: LOCAL-5
TEST_P(OptimiserConformance, keepsClearOfASphereTheReferenceGoesAround) {
  EXPECT_TRUE(rc::check("around a sphere", [&] {
    SphereField field;
    SplineProblem prob = genProblem(field);
    prob.v0 = Vec3::Zero();
    prob.a0 = Vec3::Zero();
    // The reference (as the front end gives it) bends around a sphere on the straight line.
    const Vec3 mid = 0.5 * (prob.p0 + prob.p_end);
    const Vec3 side = Vec3(-(prob.p_end - prob.p0).y(), (prob.p_end - prob.p0).x(), 0).normalized();
    field.spheres.push_back({mid + side * (*rc::gen::inRange(-10, 10) / 100.0), 0.3});
    const Vec3 via = mid + 0.7 * side;
    const std::size_t n = prob.reference.size();
    for (std::size_t k = 0; k < n; ++k) {
      const double s = std::clamp((static_cast<double>(k) - 1.0) / static_cast<double>(n - 3), 0.0, 1.0);
      prob.reference[k] =
          s < 0.5 ? Vec3(prob.p0 + 2 * s * (via - prob.p0)) : Vec3(via + (2 * s - 1) * (prob.p_end - via));
    }
    const auto r = make()->optimise(prob).value();
    RC_ASSERT(minClearanceAlong({0.0, prob.dt, r.control}, field) >= 0.15);
  }));
}

// spec: LOCAL-5
TEST_P(OptimiserConformance, isDeterministic) {
  EXPECT_TRUE(rc::check("same problem, same answer", [&] {
    SphereField field;
    field.spheres.push_back({genVec(200), 0.4});
    const SplineProblem prob = genProblem(field);
    const auto a = make()->optimise(prob).value();
    auto opt = make();
    (void)opt->optimise(genProblem(field));  // a reused optimiser answers the same as a fresh one
    const auto b = opt->optimise(prob).value();
    RC_ASSERT(a.control == b.control);
    RC_ASSERT(a.iterations == b.iterations);
  }));
}

// A field that takes at least 0.2 ms of the CPU per query: a solve made slow, so that a budget runs out.
struct SlowField : SphereField {
  double clearance(const Vec3& p, Vec3* grad) const override {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
    while (std::chrono::steady_clock::now() < until) {
    }
    return SphereField::clearance(p, grad);
  }
};

// spec: LOCAL-5
TEST_P(OptimiserConformance, aTimeBudgetEndsTheSolveWithTheStartAndTheEndKept) {
  SlowField field;
  field.spheres.push_back({Vec3(1.0, 0.3, 0.0), 0.3});
  SplineProblem prob;
  prob.p_end = Vec3(2.5, 0.0, 0.0);
  prob.dt = 0.4;
  for (int k = 0; k < 13; ++k) prob.reference.push_back(std::clamp((k - 1.0) / 10.0, 0.0, 1.0) * prob.p_end);
  prob.field = &field;
  OptimiserOptions options;
  options.max_iterations = 8;
  const auto unbounded = makeOptimiser(GetParam(), options)->optimise(prob).value();
  options.max_seconds = 1e-3;  // less than one objective evaluation (tens of field queries)
  const auto bounded = makeOptimiser(GetParam(), options)->optimise(prob).value();
  EXPECT_GT(unbounded.iterations, 3);
  EXPECT_LE(bounded.iterations, 2);
  EXPECT_FALSE(bounded.converged);
  const UniformBSpline s{0.0, prob.dt, bounded.control};
  EXPECT_LT((s.span(0).col(0) - prob.p0).norm(), 1e-9);
  const SpanCoefficients last = s.span(s.spans() - 1);
  EXPECT_LT(
      (last.col(0) + prob.dt * (last.col(1) + prob.dt * (last.col(2) + prob.dt * last.col(3))) - prob.p_end).norm(),
      1e-9);
  options.max_seconds = -1.0;
  EXPECT_EQ(options.validate().error().where, "optimiser.max_seconds");
}

// spec: LOCAL-5
TEST_P(OptimiserConformance, refusesABadProblem) {
  const SphereField empty;
  SplineProblem prob;
  prob.field = &empty;
  prob.reference.assign(6, Vec3::Zero());
  EXPECT_EQ(make()->optimise(prob).error().where, "spline.reference");
  prob.reference.assign(8, Vec3::Zero());
  prob.field = nullptr;
  EXPECT_EQ(make()->optimise(prob).error().where, "spline.field");
  prob.field = &empty;
  prob.dt = -1;
  EXPECT_EQ(make()->optimise(prob).error().where, "spline.dt");
  EXPECT_EQ(make()->specs().explicit_constraints, GetParam() == Backend::Ipopt);
  EXPECT_TRUE(make()->specs().deterministic);
}

// spec: LOCAL-5
TEST(SplineCost, gradientsAndJacobianMatchFiniteDifferences) {
  EXPECT_TRUE(rc::check("derivatives", [] {
    SphereField field;
    field.spheres.push_back({genVec(150), 0.3});
    SplineProblem prob = genProblem(field);
    const SplineCost cost(prob);
    std::vector<double> x = cost.initial();
    for (double& v : x) v += *rc::gen::inRange(-20, 20) / 100.0;
    const std::size_t n = x.size(), m = cost.constraints();
    std::vector<double> g(n), gp(n), jac(m * n), c(m), cp(m), cm(m);
    cost.objective(x.data(), g.data());
    cost.penalised(x.data(), gp.data());
    cost.constraintValues(x.data(), c.data(), jac.data());
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> xp = x, xm = x;
      xp[i] += 1e-6;
      xm[i] -= 1e-6;
      cost.constraintValues(xp.data(), cp.data(), nullptr);
      cost.constraintValues(xm.data(), cm.data(), nullptr);
      // The costs are C1 but not C2 where a constraint crosses 0 (the penalty's hinge) or a clearance value
      // crosses -1 (clearance_safe, the soft term's hinge): a central difference straddling one is off by
      // O(step), so this coordinate's cost gradients are not compared there.
      const bool straddles = std::ranges::any_of(std::views::iota(std::size_t{0}, m), [&](std::size_t r) {
        return (cp[r] > 0.0) != (cm[r] > 0.0) || (cp[r] > -1.0) != (cm[r] > -1.0);
      });
      const double fo = (cost.objective(xp.data(), nullptr) - cost.objective(xm.data(), nullptr)) / 2e-6;
      const double fp = (cost.penalised(xp.data(), nullptr) - cost.penalised(xm.data(), nullptr)) / 2e-6;
      RC_ASSERT(straddles || std::abs(fo - g[i]) <= 1e-4 * (1.0 + std::abs(g[i])));
      RC_ASSERT(straddles || std::abs(fp - gp[i]) <= 1e-4 * (1.0 + std::abs(gp[i])));
      for (std::size_t r = 0; r < m; ++r)
        RC_ASSERT(std::abs((cp[r] - cm[r]) / 2e-6 - jac[r * n + i]) <= 1e-4 * (1.0 + std::abs(jac[r * n + i])));
    }
  }));
}

INSTANTIATE_TEST_SUITE_P(Backends, OptimiserConformance, ::testing::Values(Backend::NLopt, Backend::Ipopt),
                         [](const ::testing::TestParamInfo<Backend>& p) { return backendName(p.param); });
