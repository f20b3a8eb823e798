#pragma once
// Trajectories the vehicle flies: straight constant-acceleration arcs and cubic polynomial pieces. The
// reference local motion (paper IV-E before the optimised planner) goes through the corners of a node path with
// a time-optimal rest-to-rest profile under v_max and a_max; the local planner (planner/local) flies optimised
// cubic pieces. A trajectory can be cut at any time and brought to rest at a_max. Heading is fixed at 0.

#include <cstddef>
#include <vector>

#include "omnitopo/core/frame.h"
#include "omnitopo/core/result.h"
#include "omnitopo/core/state_bytes.h"

namespace omnitopo::planner {

/// Motion along a straight line at constant acceleration: p(τ) = origin + (v0 τ + ½ a τ²) u, 0 ≤ τ ≤ duration.
struct Arc {
  /// Position at τ = 0, world frame, metres.
  Vec3 origin = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  ///< unit vector
  double t_start = 0.0;            ///< seconds
  double duration = 0.0;           ///< seconds, ≥ 0
  double v0 = 0.0;                 ///< speed along direction at t_start, m/s, ≥ 0
  double a = 0.0;                  ///< signed acceleration along direction, m/s²
  /// Distance travelled along direction after τ seconds (τ = t − t_start), metres.
  double distance(double tau) const { return v0 * tau + 0.5 * a * tau * tau; }
  /// Signed speed along direction at τ, m/s (a braking arc may end a rounding error below 0).
  double speed(double tau) const { return v0 + a * tau; }
  /// Position at τ = duration, world frame.
  Vec3 end() const { return origin + distance(duration) * direction; }
};

/// A cubic polynomial piece: p(τ) = Σ_k coeffs.col(k) τ^k, 0 ≤ τ ≤ duration (world frame, metres, seconds).
struct PolyPiece {
  double t_start = 0.0;                                                      ///< seconds
  double duration = 0.0;                                                     ///< seconds, > 0
  Eigen::Matrix<double, 3, 4> coeffs = Eigen::Matrix<double, 3, 4>::Zero();  ///< columns: τ⁰ .. τ³
  /// Position at τ = t − t_start, world frame, metres.
  Vec3 position(double tau) const {
    return coeffs.col(0) + tau * (coeffs.col(1) + tau * (coeffs.col(2) + tau * coeffs.col(3)));
  }
  /// Velocity at τ, m/s.
  Vec3 velocity(double tau) const { return coeffs.col(1) + tau * (2.0 * coeffs.col(2) + 3.0 * tau * coeffs.col(3)); }
  /// Acceleration at τ, m/s².
  Vec3 acceleration(double tau) const { return 2.0 * coeffs.col(2) + 6.0 * tau * coeffs.col(3); }
  /// Position at τ = duration.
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

  /// When it starts, seconds; before it, position() is startPosition().
  double startTime() const { return t0_; }
  /// When its last arc or piece ends (startTime() when it holds none), seconds.
  double endTime() const;
  /// Where it starts (and rests before startTime()), world frame, metres.
  Vec3 startPosition() const { return start_; }
  /// Where its last-ending arc or piece ends (startPosition() when it holds none).
  Vec3 endPosition() const;
  /// Position at absolute time t, seconds: startPosition() up to startTime(), endPosition() from endTime() on.
  Vec3 position(double t) const;
  /// Velocity at time t, m/s; zero outside its arcs and pieces (before the start, after the end, at rest).
  Vec3 velocity(double t) const;
  /// Acceleration at time t, m/s²; zero outside its arcs and pieces.
  Vec3 acceleration(double t) const;
  /// The straight arcs, in time order (reference motion, braking).
  const std::vector<Arc>& arcs() const { return arcs_; }
  /// The cubic pieces, in time order (the local planner's trajectories).
  const std::vector<PolyPiece>& pieces() const { return pieces_; }
  /// Length of the path, metres (pieces integrated numerically, relative error below 1e-6 on smooth pieces).
  double length() const;
  /// Bytes held by the arcs and pieces (capacities).
  std::size_t bytes() const { return arcs_.capacity() * sizeof(Arc) + pieces_.capacity() * sizeof(PolyPiece); }
  /// Its exact state for a checkpoint (CKPT-3): start, arcs and pieces with their capacities.
  void saveState(StateWriter& out) const;
  /// Replaces it with saveState's bytes; a fault (cut short, a value not finite) is left in the reader.
  void loadState(StateReader& in);

 private:
  const Arc* arcAt(double t) const;
  const PolyPiece* pieceAt(double t) const;
  double t0_ = 0.0;
  Vec3 start_ = Vec3::Zero();
  std::vector<Arc> arcs_;
  std::vector<PolyPiece> pieces_;
};

}  // namespace omnitopo::planner
