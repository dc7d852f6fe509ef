// "laguerre": Laguerre's method in complex arithmetic (Press et al., Numerical Recipes, 9.5,
// "laguer" and "zroots"): forward deflation from the smallest root (start at 0), fractional steps
// every few iterations to break limit cycles, an iteration cap, and every root near the real axis
// polished on the undeflated polynomial (complex Laguerre, then real Newton). Real vs complex is
// not decided by a threshold on the imaginary part alone: every root near the real axis is a
// candidate that must be confirmed on the original polynomial (sign change, or |p| within the
// Horner error bound at an extremum), which is what keeps near-double roots at silhouettes from
// being lost or invented.
#include <algorithm>
#include <cmath>
#include <complex>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

using Complex = std::complex<double>;

// Plain complex products: std::complex's operator* calls __muldc3 (C99 Annex G NaN recovery) unless
// -fcx-limited-range, several times slower in this inner loop. Inputs here are finite.
inline Complex Mul(Complex a, Complex b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}
inline Complex Div(Complex a, Complex b) {
    double d = std::norm(b);
    return {(a.real() * b.real() + a.imag() * b.imag()) / d,
            (a.imag() * b.real() - a.real() * b.imag()) / d};
}
// |z| within a factor sqrt(2), without hypot: enough for stopping tests.
inline double Abs1(Complex z) { return std::abs(z.real()) + std::abs(z.imag()); }

// Laguerre iteration from x on a (degree m, complex coefficients). Returns the number of
// iterations. Stops after a step below `tolerance` (0: at the rounding noise).
int Laguer(const Complex *a, int m, Complex &x, double tolerance = 0) {
    constexpr int kMr = 8, kMt = 10, kMaxIt = kMt * kMr;
    static constexpr double kFrac[kMr + 1] = {0.0, 0.5, 0.25, 0.75, 0.13, 0.38, 0.62, 0.88, 1.0};
    for (int iter = 1; iter <= kMaxIt; ++iter) {
        Complex b = a[m], d = 0, f = 0;
        double err = Abs1(b), abx = Abs1(x);
        for (int j = m - 1; j >= 0; --j) {
            f = Mul(x, f) + d;
            d = Mul(x, d) + b;
            b = Mul(x, b) + a[j];
            err = Abs1(b) + abx * err;
        }
        // Converged once |p| is within the rounding noise of Horner's rule.
        if (Abs1(b) <= 2 * kMachineEpsilon * err) return iter;
        Complex g = Div(d, b), g2 = Mul(g, g), h = g2 - 2.0 * Div(f, b);
        Complex sq = std::sqrt(double(m - 1) * (double(m) * h - g2));
        Complex gp = g + sq, gm = g - sq;
        double abp = std::norm(gp), abm = std::norm(gm);
        if (abp < abm) gp = gm;
        Complex dx = std::max(abp, abm) > 0 ? Div(Complex(double(m)), gp)
                                            : std::polar(1 + std::abs(x), double(iter));
        Complex x1 = x - dx;
        if (x == x1 || !std::isfinite(x1.real()) || !std::isfinite(x1.imag())) return iter;
        if (Abs1(dx) <= tolerance) {
            x = x1;
            return iter;
        }
        if (iter % kMt != 0)
            x = x1;
        else
            x -= kFrac[iter / kMt] * dx;
    }
    return kMaxIt;
}

class LaguerreSolver final : public RootSolver {
  public:
    std::string_view Name() const override { return "laguerre"; }

    int Roots(std::span<const double> coef, double tMin, double tMax, std::span<double> roots,
              double tolerance) const override {
        uint64_t iters = 0;
        Prepared P;
        int k = 0;
        if (Prepare(coef, tMin, tMax, P)) {
            tolerance = ScaledTolerance(P, tolerance);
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
                    b = Mul(x, b) + c;
                }
                z[j - 1] = x;
            }
            // Polish on the undeflated polynomial; collect those near the real axis in range.
            double cand[kMaxDegree];
            int nc = 0;
            double slack = 1e-6 * std::max(std::abs(tMin), std::abs(tMax));
            for (int j = 0; j < n; ++j) {
                Complex x = z[j];
                // Roots far from the real axis cannot become real candidates: skip their polish.
                if (std::abs(x.imag()) > 1e-2 * std::abs(x)) continue;
                // The deflation above stays exact (its errors feed the next roots); the
                // polish on the original polynomial may stop at the tolerance.
                iters += Laguer(a, n, x, tolerance);
                // Generous on purpose: ConfirmRoots decides what is real.
                if (std::abs(x.imag()) > 1e-4 * std::abs(x) + 1e-300) continue;
                if (x.real() < tMin - slack || x.real() > tMax + slack) continue;
                cand[nc++] = x.real();
            }
            k = Unscale(P, roots.data(),
                        ConfirmRoots(P.c, n, cand, nc, tMin, tMax, roots, iters, tolerance));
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
