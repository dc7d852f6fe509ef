// "laguerre": Laguerre's method in complex arithmetic (Press et al., Numerical Recipes, 9.5, "laguer"
// and "zroots"; REFERENCE.md section 3): forward deflation from the smallest root (start at 0),
// fractional steps every few iterations to break limit cycles, an iteration cap, and every root
// polished on the undeflated polynomial. Real vs complex is not decided by a threshold on the
// imaginary part alone: every root near the real axis is a candidate that must be confirmed on the
// original polynomial (sign change, or |p| within the Horner error bound at an extremum), which is what
// keeps near-double roots at silhouettes from being lost or invented.
#include <algorithm>
#include <cmath>
#include <complex>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

using Complex = std::complex<double>;

// Laguerre iteration from x on a (degree m, complex coefficients). Returns the number of iterations.
int Laguer(const Complex *a, int m, Complex &x) {
    constexpr int kMr = 8, kMt = 10, kMaxIt = kMt * kMr;
    static constexpr double kFrac[kMr + 1] = {0.0, 0.5, 0.25, 0.75, 0.13, 0.38, 0.62, 0.88, 1.0};
    for (int iter = 1; iter <= kMaxIt; ++iter) {
        Complex b = a[m], d = 0, f = 0;
        double err = std::abs(b), abx = std::abs(x);
        for (int j = m - 1; j >= 0; --j) {
            f = x * f + d;
            d = x * d + b;
            b = x * b + a[j];
            err = std::abs(b) + abx * err;
        }
        // Converged once |p| is within the rounding noise of Horner's rule.
        if (std::abs(b) <= 2 * kMachineEpsilon * err) return iter;
        Complex g = d / b, g2 = g * g, h = g2 - 2.0 * f / b;
        Complex sq = std::sqrt(double(m - 1) * (double(m) * h - g2));
        Complex gp = g + sq, gm = g - sq;
        double abp = std::abs(gp), abm = std::abs(gm);
        if (abp < abm) gp = gm;
        Complex dx = std::max(abp, abm) > 0 ? double(m) / gp
                                             : std::polar(1 + abx, double(iter));
        Complex x1 = x - dx;
        if (x == x1 || !std::isfinite(x1.real()) || !std::isfinite(x1.imag())) return iter;
        if (iter % kMt != 0) x = x1;
        else x -= kFrac[iter / kMt] * dx;
    }
    return kMaxIt;
}

class LaguerreSolver final : public RootSolver {
  public:
    std::string_view Name() const override { return "laguerre"; }

    int Roots(std::span<const double> coef, double tMin, double tMax,
              std::span<double> roots) const override {
        uint64_t iters = 0;
        Prepared P;
        int k = 0;
        if (Prepare(coef, tMin, tMax, P) && ClipToRootBound(P, tMin, tMax)) {
            int n = P.n;
            Complex a[kMaxDegree + 1], ad[kMaxDegree + 1], z[kMaxDegree];
            for (int i = 0; i <= n; ++i) a[i] = ad[i] = P.c[i];
            for (int j = n; j >= 1; --j) {
                Complex x = 0;
                iters += Laguer(ad, j, x);
                // Forward deflation by (t - x).
                Complex b = ad[j];
                for (int jj = j - 1; jj >= 0; --jj) {
                    Complex c = ad[jj];
                    ad[jj] = b;
                    b = x * b + c;
                }
                z[j - 1] = x;
            }
            // Polish on the undeflated polynomial; collect those near the real axis in range.
            double cand[kMaxDegree];
            int nc = 0;
            double slack = 1e-6 * std::max(std::abs(tMin), std::abs(tMax));
            for (int j = 0; j < n; ++j) {
                Complex x = z[j];
                iters += Laguer(a, n, x);
                // Generous on purpose: ConfirmRoots decides what is real.
                if (std::abs(x.imag()) > 1e-4 * std::abs(x) + 1e-300) continue;
                if (x.real() < tMin - slack || x.real() > tMax + slack) continue;
                cand[nc++] = x.real();
            }
            k = ConfirmRoots(P.c, n, cand, nc, tMin, tMax, roots, iters);
        }
        CountCall(*this, iters);
        return k;
    }
};

}  // namespace

const RootSolver &LaguerreSolverInstance() {
    static const LaguerreSolver solver;
    return solver;
}

}  // namespace zs::solver
