#include "omnitopo/solvers/trajectory/bspline.h"

#include "omnitopo/core/contract.h"

namespace omnitopo::trajopt {

SpanCoefficients UniformBSpline::span(std::size_t i) const {
  OMNITOPO_EXPECTS("LOCAL-5", i < spans() && dt > 0.0);
  const Vec3& q0 = control[i];
  const Vec3& q1 = control[i + 1];
  const Vec3& q2 = control[i + 2];
  const Vec3& q3 = control[i + 3];
  // The cubic basis in u = τ/dt, then τ^k = u^k dt^k.
  SpanCoefficients c;
  c.col(0) = (q0 + 4.0 * q1 + q2) / 6.0;
  c.col(1) = (q2 - q0) / (2.0 * dt);
  c.col(2) = (q0 - 2.0 * q1 + q2) / (2.0 * dt * dt);
  c.col(3) = (q3 - q0 + 3.0 * (q1 - q2)) / (6.0 * dt * dt * dt);
  return c;
}

std::array<double, 4> basisWeights(double u) {
  const double v = 1.0 - u;
  return {v * v * v / 6.0, (3.0 * u * u * u - 6.0 * u * u + 4.0) / 6.0,
          (-3.0 * u * u * u + 3.0 * u * u + 3.0 * u + 1.0) / 6.0, u * u * u / 6.0};
}

std::array<Vec3, 3> startControlPoints(const Vec3& p, const Vec3& v, const Vec3& a, double dt) {
  const Vec3 a3 = a * (dt * dt / 3.0);
  return {p - dt * v + a3, p - 0.5 * a3, p + dt * v + a3};
}

}  // namespace omnitopo::trajopt
