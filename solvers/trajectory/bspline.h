#pragma once
// Uniform cubic B-splines: the trajectory representation the optimisers work on (EGO-Planner style). Control
// points Q_0 .. Q_{N-1} at knot interval dt; span i (0 ≤ i < N-3) uses Q_i .. Q_{i+3} and covers
// [t0 + i dt, t0 + (i+1) dt]. Velocity control points (Q_{i+1} - Q_i)/dt and acceleration control points
// (Q_{i+2} - 2 Q_{i+1} + Q_i)/dt² bound the curve's velocity and acceleration (convex hull property).

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "omnitopo/core/frame.h"

namespace omnitopo::trajopt {

/// Polynomial coefficients of one span in τ = t - span start: columns τ⁰ .. τ³.
using SpanCoefficients = Eigen::Matrix<double, 3, 4>;

/// A uniform cubic B-spline (world frame, metres, seconds).
struct UniformBSpline {
  double t0 = 0.0;            ///< start time, seconds
  double dt = 0.1;            ///< knot interval, seconds, > 0
  std::vector<Vec3> control;  ///< N ≥ 4 control points

  /// Number of spans, N - 3 (0 when N < 4).
  std::size_t spans() const { return control.size() < 4 ? 0 : control.size() - 3; }
  /// spans() * dt, seconds.
  double duration() const { return static_cast<double>(spans()) * dt; }
  /// The polynomial of span i (precondition: i < spans()).
  SpanCoefficients span(std::size_t i) const;
};

/// The four basis weights of a span at u ∈ [0, 1]: position = Σ_j w_j Q_{i+j}.
std::array<double, 4> basisWeights(double u);

/// The first three control points that give position p, velocity v and acceleration a at the spline's start.
std::array<Vec3, 3> startControlPoints(const Vec3& p, const Vec3& v, const Vec3& a, double dt);

}  // namespace omnitopo::trajopt
