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

class AutoSolver final : public RootSolver {
  public:
    std::string_view Name() const override { return "auto"; }

    int Roots(std::span<const double> coef, double tMin, double tMax,
              std::span<double> roots) const override {
        uint64_t iters = 0;
        Prepared P;
        int k = 0;
        if (Prepare(coef, tMin, tMax, P) && ClipToRootBound(P, tMin, tMax)) {
            if (P.n <= kClosedFormMaxDegree) {
                k = ClosedFormSolve(P.c, P.n, tMin, tMax, roots, iters);
            } else {
                double tmp[kMaxDegree + 1];
                k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, int(roots.size()), false,
                                         iters);
                std::copy(tmp, tmp + k, roots.begin());
            }
        }
        CountCall(*this, iters);
        return k;
    }

    std::optional<double> FirstRoot(std::span<const double> coef, double tMin,
                                    double tMax) const override {
        uint64_t iters = 0;
        Prepared P;
        std::optional<double> r;
        if (Prepare(coef, tMin, tMax, P) && ClipToRootBound(P, tMin, tMax)) {
            double tmp[kMaxDegree + 1];
            int k;
            if (P.n <= kClosedFormMaxDegreeFirst)
                k = ClosedFormSolve(P.c, P.n, tMin, tMax, {tmp, size_t(P.n)}, iters);
            else
                k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, 1, true, iters);
            if (k > 0) r = tmp[0];
        }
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
