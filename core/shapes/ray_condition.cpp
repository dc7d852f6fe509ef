#include "core/shapes/ray_condition.h"

#include <algorithm>
#include <cmath>

#include "core/solvers/root_solver.h"

namespace zs {

namespace {
thread_local SolveRecorder *tlRecorder = nullptr;
}  // namespace

SolveRecorder *SetThreadSolveRecorder(SolveRecorder *recorder) {
    SolveRecorder *old = tlRecorder;
    tlRecorder = recorder;
    return old;
}

bool ClipToBounds(const Ray &r, const Bounds3 &bounds, double *tMin, double *tMax) {
    if (bounds.IsEmpty()) return false;
    if (!bounds.IsFinite()) return *tMin < *tMax;
    double lo = *tMin, hi = *tMax;
    if (!bounds.IntersectP(r, &lo, &hi)) return false;
    double margin = 1e-9 * (hi - lo) + 4 * Gamma(3) * std::max(std::abs(lo), std::abs(hi));
    *tMin = std::max(*tMin, lo - margin);
    *tMax = std::min(*tMax, hi + margin);
    return *tMin < *tMax;
}

bool ConditionRay(const Ray &r, const Bounds3 &bounds, const Point3 &center, double tMin,
                  double tMax, RaySegment *seg) {
    double lo = tMin, hi = tMax;
    if (bounds.IsEmpty()) return false;
    // A surface touching its bounds (a torus, an ellipsoid) has a root exactly at the entry; the
    // widening keeps it away from the solver's endpoint.
    if (bounds.IsFinite() && !ClipToBounds(r, bounds, &lo, &hi)) return false;
    if (!(lo <= hi)) return false;
    double dd = Dot(r.d, r.d);
    if (!(dd > 0) || !std::isfinite(dd)) return false;
    // The point of the ray nearest to the centre (Mitsuba's trick), used when no finite entry
    // exists.
    double tc = -Dot(r.o - center, r.d) / dd;
    double reach = (kUnboundedReach + Length(r.o - center)) / std::sqrt(dd);
    if (!std::isfinite(lo)) lo = std::max(lo, tc - reach);
    if (!std::isfinite(hi)) hi = std::min(hi, std::max(lo, tc) + reach);
    if (!(lo <= hi)) return false;
    seg->lo = lo;
    seg->hi = hi;
    // The entry point is the best origin for a bounded shape; for an unbounded one the entry is
    // artificial (tMin), and the point nearest the centre keeps coordinates small.
    bool bounded = bounds.IsFinite();
    seg->shift = bounded ? lo : std::clamp(tc, lo, hi);
    return true;
}

int SolveSegment(const RootSolver &solver, const Polynomial &p, const RaySegment &seg, double tMin,
                 double *ts, int maxCount, double tolerance) {
    double roots[kMaxDegree + 1];
    if (tlRecorder) [[unlikely]]
        tlRecorder->Record(p.Coefs(), seg.lo - seg.shift, seg.hi - seg.shift);
    int n = solver.Roots(p.Coefs(), seg.lo - seg.shift, seg.hi - seg.shift,
                         std::span<double>(roots, kMaxDegree + 1), tolerance);
    int m = 0;
    for (int i = 0; i < n && m < maxCount; ++i) {
        double t = roots[i] + seg.shift;
        if (t > tMin && t >= seg.lo && t <= seg.hi) ts[m++] = t;
    }
    return m;
}

std::optional<double> SolveSegmentFirst(const RootSolver &solver, const Polynomial &p,
                                        const RaySegment &seg, double tMin, double tolerance) {
    if (tlRecorder) [[unlikely]]
        tlRecorder->Record(p.Coefs(), seg.lo - seg.shift, seg.hi - seg.shift);
    std::optional<double> s =
        solver.FirstRoot(p.Coefs(), seg.lo - seg.shift, seg.hi - seg.shift, tolerance);
    if (!s) return std::nullopt;
    double t = *s + seg.shift;
    if (t > tMin) return t;
    // A root exactly at tMin is excluded by the open interval: look for the next one.
    double ts[kMaxDegree + 1];
    int n = SolveSegment(solver, p, seg, tMin, ts, kMaxDegree + 1, tolerance);
    if (n == 0) return std::nullopt;
    return ts[0];
}

double ResidualError(double absF, double evalErr, double gradLength, const Point3 &p) {
    double scale = std::max(1.0, MaxComponent(Abs(p)));
    double ulps = Gamma(8) * scale;
    double cap = 1e-4 * scale;
    if (!(gradLength > 0) || !std::isfinite(gradLength)) return cap;
    double e = 2 * (absF + evalErr) / gradLength;
    if (!std::isfinite(e)) return cap;
    return std::min(e, cap) + ulps;
}

}  // namespace zs
