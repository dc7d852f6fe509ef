// "auto": the default solver; dispatches on the (trimmed) degree to the fastest solver that is
// accurate there, as measured by `zeroset bench solvers` (docs/bench/solvers.md; the timings this
// choice was made on: docs/bench.md, "Measurements cited by the code"):
//   Roots:     degree 2 with well-separated roots straight from the coefficients (FastQuadratic
//              below, several times faster than the general path), the rest of degree <= 2 by the
//              closed form; above, newton-bisection, as for FirstRoot, so that both decide every
//              root alike (the closed form is faster for all roots at degree 3-4, but decides
//              near-double roots differently: kClosedFormMaxDegree). At degree 10 with random
//              coefficients newton-bisection is also faster than Laguerre.
//   FirstRoot: degree <= 2 as above; above, newton-bisection, which produces the roots of each
//              derivative lazily and stops at the first root: faster than the closed form at
//              degree 3-4 and than Laguerre at degree 10.
// All are within 2 conditioning limits on every bench case except the ill-posed clusters. Laguerre
// is faster for all roots when all are real and inside the interval, which ray polynomials rarely
// are. The tolerance knob (root_solver.h) goes to the solver picked.
#include <algorithm>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

// Degree 2 straight from the caller's coefficients, skipping Prepare and ConfirmRoots (most of the
// general path's time, docs/bench.md, "Solver targets"): the stable form is already within a few
// ulps when the two roots are well apart. Returns -1 whenever the general path has something to
// decide: non-finite input or magnitudes where products could over- or underflow, a leading
// coefficient near negligible, a near-double root (a tangent ray: the noise band decides), or a
// root near an end (clamping).
// A clear negative discriminant has no real root at all: p at the vertex is far outside the noise.
int FastQuadratic(std::span<const double> coef, double a, double b, double *r) {
    const double c0 = coef[0], c1 = coef[1], c2 = coef[2];
    const double m = std::max({std::abs(c0), std::abs(c1), std::abs(c2)});
    if (!(m > 0x1p-400 && m < 0x1p400) || !(a <= b)) return -1;
    const double T = std::max(std::abs(a), std::abs(b));
    if (!(T < 0x1p100)) return -1;
    if (!(std::abs(c2) * T * T > 1e-12 * (std::abs(c1) * T + std::abs(c0))) ||
        !(std::abs(c2) > 0x1p-60 * m))
        return -1;
    const double disc = c1 * c1 - 4 * c2 * c0, scale = c1 * c1 + std::abs(4 * c2 * c0);
    if (disc < -1e-10 * scale) return 0;
    if (disc <= 1e-10 * scale) return -1;
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    double t0 = q / c2, t1 = c0 / q;
    // Close roots: the discriminant's cancellation costs up to 1e5 ulps; one Newton step on p
    // brings them back to the conditioning limit.
    if (disc < 1e-4 * scale) {
        t0 -= ((c2 * t0 + c1) * t0 + c0) / (2 * c2 * t0 + c1);
        t1 -= ((c2 * t1 + c1) * t1 + c0) / (2 * c2 * t1 + c1);
    }
    if (t0 > t1) std::swap(t0, t1);
    int k = 0;
    for (double t : {t0, t1}) {
        const double margin = 1e-9 * std::max(std::abs(t), T);
        if (std::abs(t - a) <= margin || std::abs(t - b) <= margin) return -1;
        if (t > a && t < b) r[k++] = t;
    }
    return k;
}

class AutoSolver final : public PreparedSolver {
  public:
    std::string_view Name() const override { return "auto"; }

  protected:
    int Direct(std::span<const double> coef, double tMin, double tMax,
               std::span<double> roots) const override {
        if (coef.size() != 3) return -1;
        double r[2];
        int k = FastQuadratic(coef, tMin, tMax, r);
        if (k <= 0) return k;
        k = std::min(k, int(roots.size()));
        std::copy(r, r + k, roots.begin());
        return k;
    }

    int Solve(const Prepared &P, double tMin, double tMax, std::span<double> roots, bool firstOnly,
              double tolerance, uint64_t &iters) const override {
        double tmp[kMaxDegree + 1];
        int k;
        if (P.n <= kClosedFormMaxDegree) {
            if (!firstOnly) return ClosedFormSolve(P.c, P.n, tMin, tMax, roots, iters, tolerance);
            k = ClosedFormSolve(P.c, P.n, tMin, tMax, {tmp, size_t(P.n)}, iters, tolerance);
        } else {
            k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, firstOnly ? 1 : int(roots.size()),
                                     firstOnly, iters, tolerance);
        }
        k = std::min(k, int(roots.size()));
        std::copy(tmp, tmp + k, roots.begin());
        return k;
    }

  private:
    // Closed form up to this degree, newton-bisection above, for Roots() and FirstRoot() alike:
    // FirstRoot() must be the first of Roots(), so that a shape's Intersect() never skips a point
    // its AllIntersections() reports, and the two methods decide near-double roots (a tangent ray,
    // a horn torus's centre) differently.
    static constexpr int kClosedFormMaxDegree = 2;
};

}  // namespace

const RootSolver &AutoSolverInstance() {
    static const AutoSolver solver;
    return solver;
}

}  // namespace zs::solver
