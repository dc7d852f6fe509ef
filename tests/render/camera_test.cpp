// The camera against POV-Ray 3.7's formulas (parse.cpp Parse_Camera, tracepixel.cpp
// CreateCameraRay).
#include "core/render/camera.h"

#include <gtest/gtest.h>

namespace zs {
namespace {

void ExpectVecNear(const Vec3 &a, const Vec3 &b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Camera, DefaultsLookAlongZWithSquarePixels) {
    CameraDesc d;
    Camera c(d, 400, 200);
    ExpectVecNear(c.Right(), {2, 0, 0});  // width / height
    ExpectVecNear(c.Up(), {0, 1, 0});
    // The centre of the image looks straight down +z.
    ExpectVecNear(c.GenerateRay(200, 100).d, {0, 0, 1});
    // Pixel centres: x0 = (x + 0.5)/W - 0.5, y0 = 0.5 - (y + 0.5)/H.
    Ray r = c.GenerateRay(0.5, 0.5);
    Vec3 expected = Normalize(Vec3{0, 0, 1} + Vec3{2, 0, 0} * (0.5 / 400 - 0.5) +
                              Vec3{0, 1, 0} * (0.5 - 0.5 / 200));
    ExpectVecNear(r.d, expected);
}

TEST(Camera, AngleSetsDirectionLengthFromRight) {
    CameraDesc d;
    d.angle = 90;
    d.right = Vec3{1.5, 0, 0};
    Camera c(d, 300, 200);
    // |direction| = |right| / (2 tan(angle / 2)).
    EXPECT_NEAR(Length(c.Direction()), 1.5 / 2, 1e-12);
    // So the left and right image edges are 45 degrees off axis.
    Ray edge = c.GenerateRay(300, 100);
    EXPECT_NEAR(Degrees(std::acos(Dot(edge.d, Vec3{0, 0, 1}))), 45, 1e-9);
}

TEST(Camera, LookAtKeepsLengthsAndSkyUp) {
    CameraDesc d;
    d.location = {0, 0, -5};
    d.lookAt = Point3{5, 0, -5};  // look along +x
    d.direction = {0, 0, 2};
    Camera c(d, 100, 100);
    ExpectVecNear(c.Direction(), {2, 0, 0});
    // right = sky x direction (left-handed: +x view, right is -z), up = direction x right.
    ExpectVecNear(Normalize(c.Right()), {0, 0, -1});
    ExpectVecNear(c.Up(), {0, 1, 0});
}

TEST(Camera, NegativeRightMirrorsTheImage) {
    CameraDesc d;
    d.right = Vec3{-1, 0, 0};
    d.lookAt = Point3{0, 0, 1};
    Camera c(d, 100, 100);
    ExpectVecNear(c.Right(), {-1, 0, 0});
    ExpectVecNear(c.Up(), {0, 1, 0});
}

TEST(Camera, OrthographicScalesToLookAtDistance) {
    CameraDesc d;
    d.type = CameraDesc::Type::Orthographic;
    d.location = {0, 0, -10};
    d.lookAt = Point3{0, 0, 0};
    Camera c(d, 200, 100);
    // Neither up nor right given: both are scaled by |look_at - location| / |direction| = 10.
    ExpectVecNear(c.Right(), {20, 0, 0});
    ExpectVecNear(c.Up(), {0, 10, 0});
    Ray r = c.GenerateRay(0, 50);
    ExpectVecNear(r.o, {-10, 0, -10});
    ExpectVecNear(r.d, {0, 0, 1});
}

TEST(Camera, DegenerateCamerasAreErrors) {
    CameraDesc d;
    d.lookAt = d.location;
    EXPECT_THROW(Camera(d, 10, 10), SceneError);
    CameraDesc e;
    e.angle = 180;
    EXPECT_THROW(Camera(e, 10, 10), SceneError);
}

}  // namespace
}  // namespace zs
