// Ray conditioning and solver plumbing shared by the implicit shapes: the ray polynomial is built
// from an origin moved next to the object, and the solver gets the tight segment of the ray inside
// the object's bounds, never [0, 1e7]. Both keep the coefficients and the roots of the order of the
// object's size, so their rounding errors are relative to it, not to the camera's distance.
#pragma once

#include <optional>
#include <span>

#include "core/math/vecmath.h"
#include "core/poly/polynomial.h"

namespace zs {

class RootSolver;

// The part of a ray a shape must search, and the parameter offset of the conditioned origin:
// t = shift + s, with the polynomial built at r(shift) and solved for s in [lo - shift, hi -
// shift].
struct RaySegment {
    double lo = 0, hi = 0;
    double shift = 0;
};

// How far an unbounded shape searches along a ray, in object-space units: surfaces beyond it are
// not seen (POV-Ray's own limit is 1e7; unbounded surfaces should be bounded by the scene).
inline constexpr double kUnboundedReach = 1e6;

// Clips (tMin, tMax) to `bounds` (may be infinite) and picks the conditioned origin: the entry
// point when the segment is finite at its start, else the point nearest to `center`.
// Returns false if the ray misses the bounds.
bool ConditionRay(const Ray &r, const Bounds3 &bounds, const Point3 &center, double tMin,
                  double tMax, RaySegment *seg);

// Narrows (tMin, tMax) to the ray's part in `bounds`, widened slightly so that crossings lying
// exactly on the bounds (a box face, a torus's rim) stay strictly inside. Infinite bounds leave the
// interval as it is. Returns false if the ray misses.
bool ClipToBounds(const Ray &r, const Bounds3 &bounds, double *tMin, double *tMax);

// Roots of p(s) (s = t - seg.shift) with tMin < t < tMax inside the segment, written as t,
// ascending. `tolerance`: the error in t the shape accepts (RootSolver's knob; an object's
// `accuracy`), 0 = full double precision.
int SolveSegment(const RootSolver &solver, const Polynomial &p, const RaySegment &seg, double tMin,
                 double *ts, int maxCount, double tolerance = 0);
// The smallest root t > tMin in the segment.
std::optional<double> SolveSegmentFirst(const RootSolver &solver, const Polynomial &p,
                                        const RaySegment &seg, double tMin, double tolerance = 0);

// Benchmarks record the polynomials the shapes hand to their solver (`zeroset bench solvers`): when
// this thread's recorder is set, SolveSegment and SolveSegmentFirst pass it each polynomial and its
// interval before solving. Off (nullptr, the default) it costs one thread-local load per solve.
class SolveRecorder {
  public:
    virtual ~SolveRecorder() = default;
    virtual void Record(std::span<const double> coef, double tMin, double tMax) = 0;
};
// Sets this thread's recorder (nullptr: none); returns the previous one.
SolveRecorder *SetThreadSolveRecorder(SolveRecorder *recorder);

// Distance bound from a residual: |F| (plus its rounding error) over |∇F|, doubled for safety and
// capped where the gradient vanishes (nodes), plus a few ulps of the coordinates.
double ResidualError(double absF, double evalErr, double gradLength, const Point3 &p);

}  // namespace zs
