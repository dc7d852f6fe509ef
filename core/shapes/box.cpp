#include "core/shapes/box.h"

#include <cmath>

namespace zs {

// Slab test (Kay & Kajiya 1986), without pbrt's conservative widening: CSG needs the crossings
// themselves, not a culling interval.
bool Box::Crossings(const Ray &r, double *t0, double *t1) const {
    double lo = -kInf, hi = kInf;
    for (int i = 0; i < 3; ++i) {
        if (r.d[i] == 0) {
            if (r.o[i] < box_.pMin[i] || r.o[i] > box_.pMax[i]) return false;
            continue;
        }
        double inv = 1 / r.d[i];
        double tNear = (box_.pMin[i] - r.o[i]) * inv;
        double tFar = (box_.pMax[i] - r.o[i]) * inv;
        if (tNear > tFar) std::swap(tNear, tFar);
        lo = std::max(lo, tNear);
        hi = std::min(hi, tFar);
    }
    if (!(lo <= hi)) return false;
    *t0 = lo;
    *t1 = hi;
    return true;
}

int Box::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                             int maxCount) const {
    double t[2];
    if (!Crossings(r, &t[0], &t[1])) return 0;
    return KeepInRange(t, 2, tMin, tMax, ts, maxCount);
}

bool Box::ObjInside(const Point3 &p) const {
    return p.x > box_.pMin.x && p.x < box_.pMax.x && p.y > box_.pMin.y && p.y < box_.pMax.y &&
           p.z > box_.pMin.z && p.z < box_.pMax.z;
}

void Box::NearestFace(const Point3 &p, int *axis, int *side, double *dist) const {
    *dist = kInf;
    for (int i = 0; i < 3; ++i) {
        double dMin = std::abs(p[i] - box_.pMin[i]), dMax = std::abs(p[i] - box_.pMax[i]);
        if (dMin < *dist) *dist = dMin, *axis = i, *side = -1;
        if (dMax < *dist) *dist = dMax, *axis = i, *side = 1;
    }
}

void Box::ObjUv(const Point3 &p, const Point3 &, double *u, double *v) const {
    int axis = 0, side = 1;
    double dist;
    NearestFace(p, &axis, &side, &dist);
    const Vec3 size = box_.pMax - box_.pMin;
    const Vec3 q{(p.x - box_.pMin.x) / size.x, (p.y - box_.pMin.y) / size.y,
                 (p.z - box_.pMin.z) / size.z};
    // (u, v) on each face, POV-Ray's layout.
    if (axis == 0) {
        *u = side < 0 ? q.z / 4 : 3.0 / 4 - q.z / 4;
        *v = 1.0 / 3 + q.y / 3;
    } else if (axis == 1) {
        *u = 1.0 / 4 + q.x / 4;
        *v = side < 0 ? q.z / 3 : 1 - q.z / 3;
    } else {
        *u = side < 0 ? 1 - q.x / 4 : 1.0 / 4 + q.x / 4;
        *v = 1.0 / 3 + q.y / 3;
    }
}

Normal3 Box::ObjGradient(const Point3 &p) const {
    int axis = 0, side = 1;
    double dist;
    NearestFace(p, &axis, &side, &dist);
    Normal3 n;
    n[axis] = side;
    return n;
}

double Box::ObjError(const Point3 &p) const {
    int axis = 0, side = 1;
    double dist;
    NearestFace(p, &axis, &side, &dist);
    double ulps = Gamma(6) * (MaxComponent(Abs(p)) + MaxComponent(Abs(box_.pMin)) +
                              MaxComponent(Abs(box_.pMax)));
    return 2 * dist + ulps;
}

}  // namespace zs
