// "auto": the default solver; dispatches on the (trimmed) degree to the fastest solver that is accurate
// there, as measured by tests/bench/solver_bench.cpp (numbers in the solvers branch report).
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
            if (P.n <= kClosedFormMaxDegree)
                k = ClosedFormSolve(P.c, P.n, tMin, tMax, {tmp, size_t(P.n)}, iters);
            else
                k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, 1, true, iters);
            if (k > 0) r = tmp[0];
        }
        CountCall(*this, iters);
        return r;
    }

  private:
    // Measured policy (see the file comment): closed form up to this degree, newton-bisection above.
    static constexpr int kClosedFormMaxDegree = 2;
};

}  // namespace

const RootSolver &AutoSolverInstance() {
    static const AutoSolver solver;
    return solver;
}

}  // namespace zs::solver
