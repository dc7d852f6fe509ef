// "auto": the default solver; dispatches on the (trimmed) degree to the fastest solver that is
// accurate there, measured with tests/bench/solver_bench.cpp (2-core machine shared with other
// jobs; ns per solve, 1024 polynomials per case):
//   Roots:     degree <= 4 closed-form (cubic, 3 roots in [0,1]: 178 vs newton-bisection 321;
//              torus quartic: 318-321 vs 334-335; quartic, 4 roots in [0,1]: 278 vs 886); above,
//              newton-bisection (degree 5/6/10 random coefficients: 383/621/2297 vs laguerre
//              1501/1959/4442, sturm 670/940/2861).
//   FirstRoot: degree <= 2 closed-form; above, newton-bisection, which stops at the first interval
//              with a root (cubic 143 vs 183, torus quartic 240 vs 321; the 4-roots quartic
//              favours closed-form, 279 vs 384, but ray quartics rarely have 4 roots in a segment).
// All are within 2 conditioning limits on every bench case (--accuracy). Laguerre is faster only
// when all roots are real and inside the interval (degree 6: 1612 vs 1942; degree 10: 3283 vs
// 8309), which ray polynomials rarely are.
#include <algorithm>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

// Degree 2 straight from the caller's coefficients, skipping Prepare and ConfirmRoots (75-96 ns
// before, most of it there): the stable form is already within a few ulps when the two roots are
// well apart. Returns -1 whenever the general path has something to decide: non-finite input or
// magnitudes where products could over- or underflow, a leading coefficient near negligible, a
// near-double root (a tangent ray: the noise band decides), or a root near an end (clamping).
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
    if (t0 > t1) std::swap(t0, t1);
    int k = 0;
    for (double t : {t0, t1}) {
        const double margin = 1e-9 * std::max(std::abs(t), T);
        if (std::abs(t - a) <= margin || std::abs(t - b) <= margin) return -1;
        if (t > a && t < b) r[k++] = t;
    }
    return k;
}

class AutoSolver final : public RootSolver {
  public:
    std::string_view Name() const override { return "auto"; }

    int Roots(std::span<const double> coef, double tMin, double tMax, std::span<double> roots,
              double tolerance) const override {
        uint64_t iters = 0;
        int k = -1;
        if (coef.size() == 3) {
            double r[2];
            k = FastQuadratic(coef, tMin, tMax, r);
            if (k > 0) {
                k = std::min(k, int(roots.size()));
                std::copy(r, r + k, roots.begin());
            }
        }
        if (k < 0) {
            k = 0;
            Prepared P;
            if (Prepare(coef, tMin, tMax, P) && ClipToRootBound(P, tMin, tMax)) {
                if (P.n <= kClosedFormMaxDegree) {
                    k = ClosedFormSolve(P.c, P.n, tMin, tMax, roots, iters, tolerance);
                } else {
                    double tmp[kMaxDegree + 1];
                    k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, int(roots.size()), false,
                                             iters, tolerance);
                    std::copy(tmp, tmp + k, roots.begin());
                }
            }
        }
        CountCall(*this, iters);
        return k;
    }

    std::optional<double> FirstRoot(std::span<const double> coef, double tMin, double tMax,
                                    double tolerance) const override {
        uint64_t iters = 0;
        std::optional<double> r;
        int k = -1;
        double tmp[kMaxDegree + 1];
        if (coef.size() == 3) k = FastQuadratic(coef, tMin, tMax, tmp);
        if (k < 0) {
            k = 0;
            Prepared P;
            if (Prepare(coef, tMin, tMax, P) && ClipToRootBound(P, tMin, tMax)) {
                if (P.n <= kClosedFormMaxDegreeFirst)
                    k = ClosedFormSolve(P.c, P.n, tMin, tMax, {tmp, size_t(P.n)}, iters,
                                        tolerance);
                else
                    k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, 1, true, iters, tolerance);
            }
        }
        if (k > 0) r = tmp[0];
        CountCall(*this, iters);
        return r;
    }

  private:
    // Measured policy (see the file comment): closed form up to these degrees, newton-bisection
    // above.
    static constexpr int kClosedFormMaxDegree = 4;
    static constexpr int kClosedFormMaxDegreeFirst = 2;
};

}  // namespace

const RootSolver &AutoSolverInstance() {
    static const AutoSolver solver;
    return solver;
}

}  // namespace zs::solver
