#pragma once
// Generators of camera models for the properties: each model family over parameter ranges that real lenses
// span (the calibrations in data/fisheye lie inside them), fields of view from 90 to 230 degrees.

#include <numbers>
#include <string>

#include <rapidcheck.h>

#include "omnitopo/perception/double_sphere_model.h"
#include "omnitopo/perception/kannala_brandt_model.h"
#include "omnitopo/perception/mei_model.h"
#include "omnitopo/perception/ocam_model.h"
#include "omnitopo/perception/pinhole_model.h"
#include "omnitopo/perception/scaled_model.h"

namespace omnitopo::perception::testing {

/// A uniform double in [lo, hi) from rapidcheck's integers (shrinks towards lo).
inline rc::Gen<double> real(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1 << 20), [lo, hi](int i) { return lo + (hi - lo) * i / double(1 << 20); });
}

inline ImageSize genSize() {
  const int w = *rc::gen::inRange(160, 1600);
  const int h = *rc::gen::inRange(120, 1600);
  return ImageSize{w, h};
}

/// fov_lo: the smallest full field of view drawn, degrees.
inline CameraModelPtr genKannalaBrandt(double fov_lo = 90.0) {
  KannalaBrandtParams p;
  p.size = genSize();
  p.fx = *real(80.0, 600.0);
  p.fy = p.fx * *real(0.97, 1.03);
  p.cx = p.size.width / 2.0 + *real(-20.0, 20.0);
  p.cy = p.size.height / 2.0 + *real(-20.0, 20.0);
  p.k1 = *real(-0.05, 0.05);
  p.k2 = *real(-0.01, 0.01);
  p.k3 = *real(-0.002, 0.002);
  p.k4 = *real(-0.0005, 0.0005);
  p.max_fov_deg = *real(fov_lo, 230.0);
  Result<CameraModelPtr> m = KannalaBrandtModel::make(p);
  RC_PRE(m.ok());
  return m.value();
}

/// xi_lo: the smallest xi drawn; fov_lo: the smallest field-of-view cap drawn, degrees.
inline CameraModelPtr genMei(double xi_lo = 0.3, double fov_lo = 90.0) {
  MeiParams p;
  p.size = genSize();
  p.xi = *real(xi_lo, 3.0);
  p.fx = *real(150.0, 1500.0);
  p.fy = p.fx * *real(0.97, 1.03);
  p.cx = p.size.width / 2.0 + *real(-30.0, 30.0);
  p.cy = p.size.height / 2.0 + *real(-30.0, 30.0);
  p.distortion = RadTan{*real(-0.3, 0.1), *real(-0.2, 0.8), *real(-0.002, 0.002), *real(-0.002, 0.002)};
  if (*rc::gen::arbitrary<bool>()) p.max_fov_deg = *real(fov_lo, 230.0);
  Result<CameraModelPtr> m = MeiModel::make(p);
  RC_PRE(m.ok());
  return m.value();
}

inline CameraModelPtr genDoubleSphere() {
  DoubleSphereParams p;
  p.size = genSize();
  p.xi = *real(-0.4, 0.9);
  p.alpha = *real(0.3, 0.75);
  p.fx = *real(80.0, 500.0);
  p.fy = p.fx * *real(0.97, 1.03);
  p.cx = p.size.width / 2.0 + *real(-20.0, 20.0);
  p.cy = p.size.height / 2.0 + *real(-20.0, 20.0);
  if (*rc::gen::arbitrary<bool>()) p.max_fov_deg = *real(90.0, 230.0);
  Result<CameraModelPtr> m = DoubleSphereModel::make(p);
  RC_PRE(m.ok());
  return m.value();
}

/// OCam models: an equidistant-like lens of focal f (the series of -rho / tan(rho / f)) with perturbed higher
/// terms, an affine map near the identity, a crude inverse polynomial (Newton refines it).
inline CameraModelPtr genOCam() {
  OCamParams p;
  p.size = genSize();
  const double f = *real(100.0, 600.0);
  p.poly = {-f, 0.0, (1.0 + *real(-0.2, 0.2)) / (3.0 * f), 0.0, (1.0 + *real(-0.5, 0.5)) / (45.0 * f * f * f)};
  p.inv_poly = {f * std::numbers::pi / 2.0, f};
  p.center_row = p.size.height / 2.0 + *real(-20.0, 20.0);
  p.center_col = p.size.width / 2.0 + *real(-20.0, 20.0);
  p.c = 1.0 + *real(-0.01, 0.01);
  p.d = *real(-0.03, 0.03);
  p.e = *real(-0.03, 0.03);
  p.max_fov_deg = *real(90.0, 200.0);
  Result<CameraModelPtr> m = OCamModel::make(p);
  RC_PRE(m.ok());
  return m.value();
}

inline CameraModelPtr genPinhole() {
  PinholeParams p;
  p.size = genSize();
  p.fx = *real(80.0, 1500.0);
  p.fy = p.fx * *real(0.97, 1.03);
  p.cx = p.size.width / 2.0 + *real(-20.0, 20.0);
  p.cy = p.size.height / 2.0 + *real(-20.0, 20.0);
  p.distortion = RadTan{*real(-0.1, 0.1), *real(-0.05, 0.05), *real(-0.002, 0.002), *real(-0.002, 0.002)};
  Result<CameraModelPtr> m = PinholeModel::make(p);
  RC_PRE(m.ok());
  return m.value();
}

/// One of the five families.
inline CameraModelPtr genFamilyModel() {
  switch (*rc::gen::inRange(0, 5)) {
    case 0: return genKannalaBrandt();
    case 1: return genMei();
    case 2: return genDoubleSphere();
    case 3: return genOCam();
    default: return genPinhole();
  }
}

/// A model of one of the families at another resolution (0.5, 2 or 3 times).
inline CameraModelPtr genScaledModel() {
  const CameraModelPtr inner = genFamilyModel();
  Result<CameraModelPtr> m = ScaledModel::make(inner, *rc::gen::element(0.5, 2.0, 3.0));
  RC_PRE(m.ok());
  return m.value();
}

/// Any of the five families, or one of them scaled (one case in six).
inline CameraModelPtr genAnyModel() { return *rc::gen::inRange(0, 6) == 0 ? genScaledModel() : genFamilyModel(); }

/// A direction at angle theta in [lo, hi] from the axis, any azimuth, scaled by 0.01 to 100.
inline Vec3 genDirection(double lo, double hi) {
  const double theta = *real(lo, hi);
  const double psi = *real(0.0, 2.0 * std::numbers::pi);
  const double scale = std::pow(10.0, *real(-2.0, 2.0));
  return scale * Vec3(std::sin(theta) * std::cos(psi), std::sin(theta) * std::sin(psi), std::cos(theta));
}

}  // namespace omnitopo::perception::testing
