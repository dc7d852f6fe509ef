// Affine transforms as 4x4 matrices with their inverse, named destination-from-source
// (renderFromObject). POV-Ray's conventions: rotate angles in degrees, applied x, then y, then z;
// a list of transforms applies in the order written (the first one written acts first).
#pragma once

#include "core/math/vecmath.h"

namespace zs {

struct Matrix4 {
    double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

    static Matrix4 Identity() { return {}; }
    bool IsIdentity() const;
    Matrix4 Transposed() const;
    bool operator==(const Matrix4 &o) const;
};
Matrix4 operator*(const Matrix4 &a, const Matrix4 &b);
// Returns false (and leaves *inv unspecified) if m is singular.
bool Inverse(const Matrix4 &m, Matrix4 *inv);

class Transform {
  public:
    Transform() = default;
    // m must be invertible; use TryMake for user input.
    explicit Transform(const Matrix4 &m);
    Transform(const Matrix4 &m, const Matrix4 &mInv) : m_(m), mInv_(mInv) {}

    static Transform Translate(const Vec3 &d);
    static Transform Scale(const Vec3 &s);
    static Transform RotateX(double degrees);
    static Transform RotateY(double degrees);
    static Transform RotateZ(double degrees);
    // POV-Ray's `rotate <a, b, c>`: x first, then y, then z.
    static Transform RotateXYZ(const Vec3 &degrees);
    // Builds from the 12 numbers of POV-Ray's `matrix <...>` (row vectors: p' = p * M).
    static Transform FromPovMatrix(const double v[12]);

    const Matrix4 &GetMatrix() const { return m_; }
    const Matrix4 &GetInverseMatrix() const { return mInv_; }
    Transform Inverse() const { return Transform(mInv_, m_); }
    bool IsIdentity() const { return m_.IsIdentity(); }

    Point3 ApplyPoint(const Point3 &p) const;
    Vec3 ApplyVector(const Vec3 &v) const;
    // Normals transform by the inverse transpose; the result is not normalised.
    Normal3 ApplyNormal(const Normal3 &n) const;
    Ray ApplyRay(const Ray &r) const { return {ApplyPoint(r.o), ApplyVector(r.d)}; }
    // The inverse map, without building the inverse Transform (per-ray hot path).
    Point3 ApplyInversePoint(const Point3 &p) const;
    Vec3 ApplyInverseVector(const Vec3 &v) const;
    Ray ApplyInverseRay(const Ray &r) const {
        return {ApplyInversePoint(r.o), ApplyInverseVector(r.d)};
    }
    Bounds3 ApplyBounds(const Bounds3 &b) const;

    // (a * b) applies b first, then a.
    Transform operator*(const Transform &b) const;
    bool operator==(const Transform &o) const { return m_ == o.m_; }

  private:
    Matrix4 m_, mInv_;
};

}  // namespace zs
