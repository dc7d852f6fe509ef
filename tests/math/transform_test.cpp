#include "core/math/transform.h"

#include <gtest/gtest.h>

namespace zs {

static void ExpectNear(const Vec3 &a, const Vec3 &b, double tol = 1e-14) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

// POV-Ray: rotate <0, 90, 0> takes +z to +x; rotate <90, 0, 0> takes +y to +z; rotate <0, 0, 90>
// takes +x to +y (matrices.cpp, Compute_Rotation_Transform, row vectors).
TEST(Transform, RotationsMatchPovRay) {
    ExpectNear(Transform::RotateY(90).ApplyPoint({0, 0, 1}), {1, 0, 0});
    ExpectNear(Transform::RotateX(90).ApplyPoint({0, 1, 0}), {0, 0, 1});
    ExpectNear(Transform::RotateZ(90).ApplyPoint({1, 0, 0}), {0, 1, 0});
    // x first, then y: +y -> (rotate x 90) +z -> (rotate y 90) +x.
    ExpectNear(Transform::RotateXYZ({90, 90, 0}).ApplyPoint({0, 1, 0}), {1, 0, 0});
}

TEST(Transform, InverseAndNormals) {
    Transform t = Transform::Translate({1, 2, 3}) * Transform::RotateXYZ({10, 20, 30}) *
                  Transform::Scale({2, 0.5, 3});
    Point3 p{0.3, -0.7, 1.1};
    ExpectNear(t.Inverse().ApplyPoint(t.ApplyPoint(p)), p, 1e-13);
    // A normal stays perpendicular to transformed tangents.
    Vec3 n{0, 0, 1}, tangent{1, 1, 0};
    EXPECT_NEAR(Dot(t.ApplyNormal(n), t.ApplyVector(tangent)), 0, 1e-13);
    Matrix4 inv;
    ASSERT_TRUE(Inverse(t.GetMatrix(), &inv));
    Matrix4 id = t.GetMatrix() * inv;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(id.m[i][j], i == j ? 1 : 0, 1e-13);
}

TEST(Transform, SingularMatrixIsReported) {
    Matrix4 m;
    m.m[1][1] = 0;
    Matrix4 inv;
    EXPECT_FALSE(Inverse(m, &inv));
}

TEST(Transform, PovMatrixOrder) {
    // matrix <1,0,0, 0,1,0, 0,0,1, 4,5,6> is a translation by <4,5,6>.
    double v[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 4, 5, 6};
    ExpectNear(Transform::FromPovMatrix(v).ApplyPoint({0, 0, 0}), {4, 5, 6});
    // matrix <0,1,0, ...>: x' = v0 x + v3 y + v6 z, y' = v1 x + ...: so x maps to y.
    double w[12] = {0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0};
    ExpectNear(Transform::FromPovMatrix(w).ApplyPoint({1, 0, 0}), {0, 1, 0});
}

TEST(Bounds, SlabTestHandlesParallelRays) {
    Bounds3 b({-1, -1, -1}, {1, 1, 1});
    double t0 = 0, t1 = kInf;
    EXPECT_TRUE(b.IntersectP({{0, 0, -5}, {0, 0, 1}}, &t0, &t1));
    EXPECT_NEAR(t0, 4, 1e-12);
    EXPECT_NEAR(t1, 6, 1e-12);
    t0 = 0;
    t1 = kInf;
    EXPECT_FALSE(b.IntersectP({{2, 0, -5}, {0, 0, 1}}, &t0, &t1));
    t0 = 0;
    t1 = kInf;
    // On the box's face plane, parallel to it: inside the closed box.
    EXPECT_TRUE(b.IntersectP({{1, 0, -5}, {0, 0, 1}}, &t0, &t1));
}

}  // namespace zs
