#pragma once
// Bearing → sector index, exactly (the definition, DESC-1) and fast (a polynomial arctangent with a proven
// error bound, falling back to the exact rule near sector borders, DESC-2). Internal to core/.

#include <cmath>
#include <numbers>

namespace omnitopo::sector_math {

/// DESC-1: sector of bearing atan2(y, x) wrapped to [0, 2π), width 2π/n; a bearing that rounds to n wraps to 0.
inline int exactSector(double x, double y, int n) {
  double a = std::atan2(y, x);
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  int j = static_cast<int>(std::floor(a / (2.0 * std::numbers::pi / n)));
  if (j >= n) j = 0;
  return j;
}

/// arctan(t) for t in [0, 1], Abramowitz & Stegun 4.4.49: absolute error below 1e-5 rad (checked by test).
inline double atanUnit(double t) {
  const double t2 = t * t;
  return t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
}

/// Bound on |atanUnit(t) − atan(t)| assumed by FastSector, with a wide safety factor over the 1e-5 bound.
inline constexpr double kAtanErrorBound = 1e-4;

/// The fast sector rule for a fixed n: equal to exactSector for every (x, y) ≠ (0, 0).
class FastSector {
 public:
  /// The rule for n ≥ 1 sectors; the border margin is kAtanErrorBound expressed in sectors.
  explicit FastSector(int n)
      : n_(n), inv_width_(n / (2.0 * std::numbers::pi)), margin_(kAtanErrorBound * n / (2.0 * std::numbers::pi)) {}

  /// DESC-2: the sector of (x, y) ≠ (0, 0), the same as exactSector(x, y, n); bearings within the margin of a
  /// border (or a result outside [0, n)) take the exact rule.
  int sector(double x, double y) const {
    const double ax = std::abs(x), ay = std::abs(y);
    double a = ax >= ay ? atanUnit(ay / ax) : std::numbers::pi / 2 - atanUnit(ax / ay);
    if (x < 0.0) a = std::numbers::pi - a;
    if (y < 0.0) a = 2.0 * std::numbers::pi - a;
    const double q = a * inv_width_;
    const double fl = std::floor(q);
    const double frac = q - fl;
    const int j = static_cast<int>(fl);
    if (frac < margin_ || frac > 1.0 - margin_ || j >= n_ || j < 0) return exactSector(x, y, n_);
    return j;
  }

 private:
  int n_;
  double inv_width_;
  double margin_;
};

}  // namespace omnitopo::sector_math
