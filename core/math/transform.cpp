#include "core/math/transform.h"

#include <cstring>

namespace zs {

bool Matrix4::IsIdentity() const { return *this == Matrix4{}; }

Matrix4 Matrix4::Transposed() const {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
    return r;
}

bool Matrix4::operator==(const Matrix4 &o) const {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (m[i][j] != o.m[i][j]) return false;
    return true;
}

Matrix4 operator*(const Matrix4 &a, const Matrix4 &b) {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a.m[i][k] * b.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

// Gauss-Jordan elimination with partial pivoting.
bool Inverse(const Matrix4 &m, Matrix4 *inv) {
    double a[4][8];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            a[i][j] = m.m[i][j];
            a[i][j + 4] = (i == j) ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; ++c) {
        int piv = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::abs(a[r][c]) > std::abs(a[piv][c])) piv = r;
        if (!(std::abs(a[piv][c]) > 1e-300)) return false;
        if (piv != c)
            for (int j = 0; j < 8; ++j) std::swap(a[c][j], a[piv][j]);
        double s = 1.0 / a[c][c];
        for (int j = 0; j < 8; ++j) a[c][j] *= s;
        for (int r = 0; r < 4; ++r) {
            if (r == c || a[r][c] == 0) continue;
            double f = a[r][c];
            for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
        }
    }
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) inv->m[i][j] = a[i][j + 4];
    return true;
}

Transform::Transform(const Matrix4 &m) : m_(m) {
    if (!zs::Inverse(m, &mInv_)) mInv_ = Matrix4{};  // callers validate invertibility first
}

Transform Transform::Translate(const Vec3 &d) {
    Matrix4 m, mi;
    m.m[0][3] = d.x;
    m.m[1][3] = d.y;
    m.m[2][3] = d.z;
    mi.m[0][3] = -d.x;
    mi.m[1][3] = -d.y;
    mi.m[2][3] = -d.z;
    return Transform(m, mi);
}

Transform Transform::Scale(const Vec3 &s) {
    Matrix4 m, mi;
    m.m[0][0] = s.x;
    m.m[1][1] = s.y;
    m.m[2][2] = s.z;
    mi.m[0][0] = 1 / s.x;
    mi.m[1][1] = 1 / s.y;
    mi.m[2][2] = 1 / s.z;
    return Transform(m, mi);
}

// Exact values at multiples of 90 degrees keep axis-aligned scenes exact.
static void SinCosDegrees(double deg, double *s, double *c) {
    double r = std::fmod(deg, 360.0);
    if (r < 0) r += 360.0;
    if (r == 0) {
        *s = 0;
        *c = 1;
        return;
    }
    if (r == 90) {
        *s = 1;
        *c = 0;
        return;
    }
    if (r == 180) {
        *s = 0;
        *c = -1;
        return;
    }
    if (r == 270) {
        *s = -1;
        *c = 0;
        return;
    }
    *s = std::sin(Radians(deg));
    *c = std::cos(Radians(deg));
}

// POV-Ray's rotation matrices (matrices.cpp, Compute_Rotation_Transform) act on row vectors; these
// are the same maps written for column vectors. Rotating +z by +90 degrees about y gives +x.
Transform Transform::RotateX(double degrees) {
    double s, c;
    SinCosDegrees(degrees, &s, &c);
    Matrix4 m;
    m.m[1][1] = c;
    m.m[1][2] = -s;
    m.m[2][1] = s;
    m.m[2][2] = c;
    return Transform(m, m.Transposed());
}

Transform Transform::RotateY(double degrees) {
    double s, c;
    SinCosDegrees(degrees, &s, &c);
    Matrix4 m;
    m.m[0][0] = c;
    m.m[0][2] = s;
    m.m[2][0] = -s;
    m.m[2][2] = c;
    return Transform(m, m.Transposed());
}

Transform Transform::RotateZ(double degrees) {
    double s, c;
    SinCosDegrees(degrees, &s, &c);
    Matrix4 m;
    m.m[0][0] = c;
    m.m[0][1] = -s;
    m.m[1][0] = s;
    m.m[1][1] = c;
    return Transform(m, m.Transposed());
}

Transform Transform::RotateXYZ(const Vec3 &deg) {
    return RotateZ(deg.z) * RotateY(deg.y) * RotateX(deg.x);
}

Transform Transform::FromPovMatrix(const double v[12]) {
    // POV-Ray: x' = v0 x + v3 y + v6 z + v9, and so on (row-vector convention).
    Matrix4 m;
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) m.m[row][col] = v[col * 3 + row];
    m.m[0][3] = v[9];
    m.m[1][3] = v[10];
    m.m[2][3] = v[11];
    return Transform(m);
}

namespace {

Point3 MulPoint(const Matrix4 &mat, const Point3 &p) {
    const auto &a = mat.m;
    double x = a[0][0] * p.x + a[0][1] * p.y + a[0][2] * p.z + a[0][3];
    double y = a[1][0] * p.x + a[1][1] * p.y + a[1][2] * p.z + a[1][3];
    double z = a[2][0] * p.x + a[2][1] * p.y + a[2][2] * p.z + a[2][3];
    double w = a[3][0] * p.x + a[3][1] * p.y + a[3][2] * p.z + a[3][3];
    if (w == 1) return {x, y, z};
    return Point3{x, y, z} / w;
}

Vec3 MulVector(const Matrix4 &mat, const Vec3 &v) {
    const auto &a = mat.m;
    return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z,
            a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
            a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
}

}  // namespace

Point3 Transform::ApplyPoint(const Point3 &p) const { return MulPoint(m_, p); }
Vec3 Transform::ApplyVector(const Vec3 &v) const { return MulVector(m_, v); }
Point3 Transform::ApplyInversePoint(const Point3 &p) const { return MulPoint(mInv_, p); }
Vec3 Transform::ApplyInverseVector(const Vec3 &v) const { return MulVector(mInv_, v); }

Normal3 Transform::ApplyNormal(const Normal3 &n) const {
    const auto &a = mInv_.m;
    return {a[0][0] * n.x + a[1][0] * n.y + a[2][0] * n.z,
            a[0][1] * n.x + a[1][1] * n.y + a[2][1] * n.z,
            a[0][2] * n.x + a[1][2] * n.y + a[2][2] * n.z};
}

Bounds3 Transform::ApplyBounds(const Bounds3 &b) const {
    if (b.IsEmpty()) return b;
    if (!b.IsFinite()) return Bounds3::Infinite();
    Bounds3 r;
    for (int i = 0; i < 8; ++i) r = Union(r, ApplyPoint(b.Corner(i)));
    return r;
}

Transform Transform::operator*(const Transform &b) const {
    return Transform(m_ * b.m_, b.mInv_ * mInv_);
}

}  // namespace zs
