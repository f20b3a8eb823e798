#pragma once
// Trajectories the vehicle flies: straight constant-acceleration arcs and cubic polynomial pieces. The
// reference local motion (paper IV-E before the optimised planner) goes through the corners of a node path with
// a time-optimal rest-to-rest profile under v_max and a_max; the local planner (planner/local) flies optimised
// cubic pieces. A trajectory can be cut at any time and brought to rest at a_max. Heading is fixed at 0.

#include <cstddef>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"

namespace omnitopo::planner {

/// Motion along a straight line at constant acceleration: p(τ) = origin + (v0 τ + ½ a τ²) u, 0 ≤ τ ≤ duration.
struct Arc {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  ///< unit vector
  double t_start = 0.0;            ///< seconds
  double duration = 0.0;           ///< seconds, ≥ 0
  double v0 = 0.0;                 ///< speed along direction at t_start, m/s, ≥ 0
  double a = 0.0;                  ///< signed acceleration along direction, m/s²
  double distance(double tau) const { return v0 * tau + 0.5 * a * tau * tau; }
  double speed(double tau) const { return v0 + a * tau; }
  Vec3 end() const { return origin + distance(duration) * direction; }
};

/// A cubic polynomial piece: p(τ) = Σ_k coeffs.col(k) τ^k, 0 ≤ τ ≤ duration (world frame, metres, seconds).
struct PolyPiece {
  double t_start = 0.0;                                                      ///< seconds
  double duration = 0.0;                                                     ///< seconds, > 0
  Eigen::Matrix<double, 3, 4> coeffs = Eigen::Matrix<double, 3, 4>::Zero();  ///< columns: τ⁰ .. τ³
  Vec3 position(double tau) const {
    return coeffs.col(0) + tau * (coeffs.col(1) + tau * (coeffs.col(2) + tau * coeffs.col(3)));
  }
  Vec3 velocity(double tau) const { return coeffs.col(1) + tau * (2.0 * coeffs.col(2) + 3.0 * tau * coeffs.col(3)); }
  Vec3 acceleration(double tau) const { return 2.0 * coeffs.col(2) + 6.0 * tau * coeffs.col(3); }
  Vec3 end() const { return position(duration); }
};

/// A time-parameterised path made of arcs and polynomial pieces (their time intervals follow each other without
/// overlap); before its start and after its end it rests at its ends.
class Trajectory {
 public:
  /// Resting at p from time t0 on.
  static Trajectory hold(const Vec3& p, double t0);
  /// The pieces in time order, each starting when and where the previous one ends (within 1e-9 s, 1e-6 m);
  /// starts at the first piece's start. Error when empty, not finite or not contiguous.
  static Result<Trajectory> fromPieces(const std::vector<PolyPiece>& pieces);
  /// From position p with velocity v at time t, braking at a_max (> 0) in a straight line to rest.
  static Trajectory stop(const Vec3& p, const Vec3& v, double t, double a_max);
  /// Through every point (≥ 1, finite) from rest to rest at each, from time t0; v_max, a_max > 0.
  static Result<Trajectory> restToRest(const std::vector<Vec3>& points, double t0, double v_max, double a_max);
  /// This trajectory up to time t, then braking at a_max along its direction of motion to rest.
  Trajectory brakeAt(double t, double a_max) const;
  /// This trajectory followed by `next`, which must start where and when this one ends (at rest, or with the
  /// velocity this one ends with).
  Trajectory then(const Trajectory& next) const;

  double startTime() const { return t0_; }
  double endTime() const;
  Vec3 startPosition() const { return start_; }
  Vec3 endPosition() const;
  Vec3 position(double t) const;
  Vec3 velocity(double t) const;
  Vec3 acceleration(double t) const;
  const std::vector<Arc>& arcs() const { return arcs_; }
  const std::vector<PolyPiece>& pieces() const { return pieces_; }
  /// Length of the path, metres (pieces integrated numerically, relative error below 1e-6 on smooth pieces).
  double length() const;
  std::size_t bytes() const { return arcs_.capacity() * sizeof(Arc) + pieces_.capacity() * sizeof(PolyPiece); }

 private:
  const Arc* arcAt(double t) const;
  const PolyPiece* pieceAt(double t) const;
  double t0_ = 0.0;
  Vec3 start_ = Vec3::Zero();
  std::vector<Arc> arcs_;
  std::vector<PolyPiece> pieces_;
};

}  // namespace omnitopo::planner
