// "auto": the default solver; dispatches on the (trimmed) degree to the fastest solver that is accurate
// there, measured with tests/bench/solver_bench.cpp (2-core machine, loaded; ns per solve):
//   Roots:     degree <= 4 closed-form (cubic 183 vs newton-bisection 321; torus quartic 309 vs 337;
//              quartic with 4 roots in [0,1] 279 vs 733), above newton-bisection (degree 5/6/10 random
//              coefficients 448/697/2493 vs laguerre 3887/4951/14732, sturm 707/872/3149).
//   FirstRoot: degree <= 2 closed-form; above newton-bisection, which stops at the first interval
//              with a root (cubic 150 vs 182, torus quartic 245 vs 311; the 4-roots quartic favours
//              closed-form, 282 vs 424, but ray quartics rarely have 4 roots in the segment).
// All of these are within ~2 conditioning limits on every bench case (--accuracy). Laguerre is faster
// only when all of a degree-10 polynomial's roots are real and in the interval (5210 vs 8344).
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
    // Measured policy (see the file comment): closed form up to these degrees, newton-bisection above.
    static constexpr int kClosedFormMaxDegree = 4;
    static constexpr int kClosedFormMaxDegreeFirst = 2;
};

}  // namespace

const RootSolver &AutoSolverInstance() {
    static const AutoSolver solver;
    return solver;
}

}  // namespace zs::solver
