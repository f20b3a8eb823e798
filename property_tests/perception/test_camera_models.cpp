// Camera-model properties (spec/perception.md CAM-*) for every model family: the projection domain, the round
// trip both ways, the Jacobian against central differences, and parameter checks.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "property_tests/perception/model_generators.h"

using namespace omnitopo;
using namespace omnitopo::perception;
using namespace omnitopo::perception::testing;

namespace {
constexpr double kPi = std::numbers::pi;

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }
}  // namespace

// spec: CAM-1 CAM-2
RC_GTEST_PROP(CameraModels, unprojectOfProjectIsTheDirection, ()) {
  const CameraModelPtr m = genAnyModel();
  const Vec3 p = genDirection(0.0, m->maxAngle());
  const std::optional<Vec2> uv = m->project(p);
  RC_ASSERT(uv.has_value());
  RC_ASSERT(uv->allFinite());
  const std::optional<Vec3> back = m->unproject(*uv);
  RC_ASSERT(back.has_value());
  RC_ASSERT(std::abs(back->norm() - 1.0) < 1e-12);
  RC_ASSERT(angleBetween(*back, p) < 1e-6);
}

// spec: CAM-2
RC_GTEST_PROP(CameraModels, projectOfUnprojectIsThePixel, ()) {
  const CameraModelPtr m = genAnyModel();
  const ImageSize s = m->imageSize();
  const Vec2 uv(*real(-0.5, s.width - 0.5), *real(-0.5, s.height - 0.5));
  const std::optional<Vec3> ray = m->unproject(uv);
  if (!ray) return;  // outside the field of view: nothing to round-trip (CAM-1 covers the domain)
  RC_ASSERT(angleFromAxis(*ray) <= m->maxAngle());
  const std::optional<Vec2> back = m->project(*ray);
  RC_ASSERT(back.has_value());
  RC_ASSERT((*back - uv).norm() < 1e-4);
}

// spec: CAM-1
RC_GTEST_PROP(CameraModels, directionsBeyondTheFieldOfViewDoNotProject, ()) {
  const CameraModelPtr m = genAnyModel();
  RC_PRE(m->maxAngle() < kPi - 1e-3);
  const Vec3 p = genDirection(m->maxAngle() + 1e-6, kPi);
  RC_ASSERT(!m->project(p).has_value());
  ProjectionJacobian J;
  RC_ASSERT(!m->project(p, J).has_value());
}

// spec: CAM-5
RC_GTEST_PROP(CameraModels, aScaledModelIsTheLensOnAResizedImage, ()) {
  const CameraModelPtr inner = genFamilyModel();
  const double s = *rc::gen::element(0.5, 2.0, 3.0);
  const Result<CameraModelPtr> made = ScaledModel::make(inner, s);
  const ImageSize is = inner->imageSize();
  if (s == 0.5 && (is.width % 2 || is.height % 2)) {
    RC_ASSERT(!made.ok());
    RC_ASSERT(made.error().where == "scale");
    return;
  }
  RC_ASSERT(made.ok());
  const CameraModel& m = *made.value();
  RC_ASSERT(m.imageSize() == (ImageSize{static_cast<int>(is.width * s), static_cast<int>(is.height * s)}));
  RC_ASSERT(m.maxAngle() == inner->maxAngle());
  const Vec3 p = genDirection(0.0, inner->maxAngle());
  ProjectionJacobian J, Ji;
  const std::optional<Vec2> uv = m.project(p, J), ui = inner->project(p, Ji);
  RC_ASSERT(uv.has_value() && ui.has_value());
  RC_ASSERT((*uv - ((*ui + Vec2(0.5, 0.5)) * s - Vec2(0.5, 0.5))).norm() < 1e-9 * (1.0 + uv->norm()));
  RC_ASSERT((J - s * Ji).norm() <= 1e-12 * (1.0 + J.norm()));
  // The image's corners are the scaled image's corners: the outer pixel edges map onto each other.
  const std::optional<Vec3> a = m.unproject(Vec2(-0.5, -0.5)), b = inner->unproject(Vec2(-0.5, -0.5));
  RC_ASSERT(a.has_value() == b.has_value());
  if (a) RC_ASSERT(angleBetween(*a, *b) < 1e-9);
}

TEST(CameraModels, scaledModelsRefuseBadScales) {
  const CameraModelPtr kb = KannalaBrandtModel::make({300, 300, 320, 240, 0, 0, 0, 0, {640, 480}, 200}).value();
  EXPECT_EQ(ScaledModel::make(kb, 0.0).error().where, "scale");
  EXPECT_EQ(ScaledModel::make(kb, 0.33).error().where, "scale");  // 211.2 x 158.4 pixels
  EXPECT_EQ(ScaledModel::make(nullptr, 1.0).error().where, "model");
  EXPECT_EQ(ScaledModel::make(kb, 0.25).value()->imageSize(), (ImageSize{160, 120}));
}

// spec: CAM-1
TEST(CameraModels, zeroAndNonFiniteInputsAreRefused) {
  KannalaBrandtParams p{300, 300, 320, 240, 0, 0, 0, 0, {640, 480}, 200};
  const CameraModelPtr m = KannalaBrandtModel::make(p).value();
  EXPECT_FALSE(m->project(Vec3::Zero()));
  EXPECT_FALSE(m->project(Vec3(NAN, 0, 1)));
  EXPECT_FALSE(m->project(Vec3(0, INFINITY, 1)));
  EXPECT_FALSE(m->unproject(Vec2(NAN, 3)));
  // 200 degrees: a direction 95 degrees off the axis (behind the image plane) projects, 101 does not.
  EXPECT_TRUE(m->project(Vec3(std::sin(95 * kPi / 180), 0, std::cos(95 * kPi / 180))));
  EXPECT_FALSE(m->project(Vec3(std::sin(101 * kPi / 180), 0, std::cos(101 * kPi / 180))));
}

// spec: CAM-3
RC_GTEST_PROP(CameraModels, jacobianMatchesCentralDifferences, ()) {
  const CameraModelPtr m = genAnyModel();
  const Vec3 p = genDirection(0.0, m->maxAngle() - 1e-3);
  ProjectionJacobian J;
  const std::optional<Vec2> uv = m->project(p, J);
  RC_ASSERT(uv.has_value());
  RC_ASSERT((*uv - *m->project(p)).norm() == 0.0);
  const double h = 1e-5 * p.norm();
  ProjectionJacobian fd;
  for (int k = 0; k < 3; ++k) {
    Vec3 dp = Vec3::Zero();
    dp[k] = h;
    const std::optional<Vec2> a = m->project(p + dp), b = m->project(p - dp);
    RC_PRE(a && b);  // the step may leave the field of view at its edge
    fd.col(k) = (*a - *b) / (2.0 * h);
  }
  RC_ASSERT((J - fd).norm() <= 1e-5 * J.norm() + 1e-9);
  RC_ASSERT((J * p).norm() <= 1e-6 * J.norm() * p.norm());
}

// spec: CAM-4
TEST(CameraModels, makeNamesTheBadParameter) {
  KannalaBrandtParams kb{300, 300, 320, 240, 0, 0, 0, 0, {640, 480}, 200};
  kb.fx = -1;
  EXPECT_EQ(KannalaBrandtModel::make(kb).error().where, "intrinsics");
  kb.fx = 300;
  kb.k1 = -0.5;  // the radius turns back before 100 degrees
  EXPECT_EQ(KannalaBrandtModel::make(kb).error().where, "distortion_coeffs");
  kb.k1 = 0;
  kb.size.width = 0;
  EXPECT_EQ(KannalaBrandtModel::make(kb).error().where, "resolution");

  MeiParams mei;
  mei.xi = 2.0;
  mei.fx = mei.fy = 1100;
  mei.cx = 640;
  mei.cy = 360;
  mei.size = {1280, 720};
  EXPECT_TRUE(MeiModel::make(mei).ok());
  // Unconstrained, xi = 2 is one to one up to acos(-1/2) = 120 degrees from the axis (less a margin).
  EXPECT_NEAR(MeiModel::make(mei).value()->maxAngle(), 119.0 * kPi / 180.0, 1e-3);
  mei.distortion.k1 = NAN;
  EXPECT_EQ(MeiModel::make(mei).error().where, "distortion_coeffs");

  OCamParams oc;
  oc.poly = {300.0, 0.0, 1e-3};  // positive constant term: the axis would point backwards
  oc.inv_poly = {1.0};
  oc.size = {640, 480};
  EXPECT_EQ(OCamModel::make(oc).error().where, "poly");
  oc.poly = {-300.0, 0.0, 1.0 / 900.0};
  oc.c = 0.0;
  oc.d = 1.0;
  oc.e = 0.0;  // c - d e = 0: not invertible
  EXPECT_EQ(OCamModel::make(oc).error().where, "affine");

  DoubleSphereParams ds{0.5, 1.2, 300, 300, 320, 240, {640, 480}, std::nullopt};
  EXPECT_EQ(DoubleSphereModel::make(ds).error().where, "intrinsics");
}

// spec: CAM-4
RC_GTEST_PROP(CameraModels, imageRadiusGrowsWithAngleWithinTheFieldOfView, ()) {
  const CameraModelPtr m = genAnyModel();
  const double psi = *real(0.0, 2.0 * kPi);
  const Vec2 c = *m->project(Vec3(0, 0, 1));
  double prev = -1.0;
  // maxAngle() itself is where the radius stops growing, located only to its search's precision: sample below.
  for (int i = 0; i < 200; ++i) {
    const double theta = m->maxAngle() * i / 200.0;
    const std::optional<Vec2> uv =
        m->project(Vec3(std::sin(theta) * std::cos(psi), std::sin(theta) * std::sin(psi), std::cos(theta)));
    RC_ASSERT(uv.has_value());
    const double r = (*uv - c).norm();
    // Strictly growing up to rounding: near maxAngle() a model's radius flattens (CAM-1 stops where it would
    // turn back), so neighbouring samples may agree to the last bits.
    RC_ASSERT(i == 0 || r > prev - 1e-9 * (1.0 + prev));
    prev = r;
  }
}
