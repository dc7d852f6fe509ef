// "closed-form": degrees 1-4 by formula, written for accuracy. Quadratic in the stable form
// (pbrt-v4, util/math.h); cubic by the depressed form, Cardano for one real root (cancellation-free
// choice of the cube root) and Viete's trigonometric form for three; quartic by Ferrari's method on
// the depressed quartic with the largest root of the resolvent cubic. Every candidate is polished
// by Newton on the ORIGINAL polynomial and confirmed there (solver_util.h, ConfirmRoots); real
// parts of complex pairs are candidates too, so a tangent ray's double root is kept when p touches
// zero there. Degree > 4 delegates to newton-bisection, and so does a cubic or quartic whose
// leading term is negligible on the interval (below 1e-6 of the others: a root far outside it).
#include <algorithm>
#include <cmath>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

// Candidates of c0 + c1 x + c2 x^2 (c2 != 0): both real roots, or the real part of the complex
// pair.
int QuadraticCandidates(double c0, double c1, double c2, double *out) {
    double disc = DifferenceOfProducts(c1, c1, 4 * c2, c0);
    if (disc < 0) {
        out[0] = -c1 / (2 * c2);
        return 1;
    }
    double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    if (q == 0) {
        out[0] = 0;
        return 1;
    }
    out[0] = q / c2;
    out[1] = c0 / q;
    return 2;
}

// Candidates of the monic cubic x^3 + A x^2 + B x + C.
int CubicCandidates(double A, double B, double C, double *out) {
    // Depressed: x = y - A/3, y^3 + p y + q.
    double a3 = A / 3;
    double p = B - A * a3;
    double q = C - a3 * B + 2 * a3 * a3 * a3;
    double p3 = p / 3, q2 = q / 2;
    double disc = q2 * q2 + p3 * p3 * p3;
    if (disc > 0) {
        // One real root; u^3 = -q/2 - sign(q) sqrt(disc) avoids cancellation, y = u - p / (3u).
        double u = std::cbrt(-q2 - std::copysign(std::sqrt(disc), q2));
        double y = u != 0 ? u - p3 / u : 0.0;
        out[0] = y - a3;
        out[1] = -0.5 * y - a3;  // real part of the complex pair (a near-double root)
        return 2;
    }
    // Three real roots (Viete): y_k = 2 sqrt(-p/3) cos(phi/3 - 2 pi k / 3).
    if (p3 >= 0) {
        out[0] = -a3;
        return 1;
    }
    double r = std::sqrt(-p3);
    double cosArg = std::clamp(-q2 / (r * r * r), -1.0, 1.0);
    double phi = std::acos(cosArg) / 3;
    for (int k = 0; k < 3; ++k) out[k] = 2 * r * std::cos(phi - 2 * kPi * k / 3) - a3;
    return 3;
}

// Largest real root of the monic cubic, polished by Newton on itself.
double CubicLargest(double A, double B, double C) {
    double cand[3];
    int n = CubicCandidates(A, B, C, cand);
    double x = cand[0];
    // out[1] of the one-real-root case is not a root.
    if (n == 3) x = std::max({cand[0], cand[1], cand[2]});
    for (int it = 0; it < 4; ++it) {
        double f = ((x + A) * x + B) * x + C;
        double df = (3 * x + 2 * A) * x + B;
        if (df == 0 || f == 0) break;
        double xn = x - f / df;
        if (!std::isfinite(xn) || std::abs(((xn + A) * xn + B) * xn + C) >= std::abs(f)) break;
        x = xn;
    }
    return x;
}

// Candidates of the monic quartic x^4 + A x^3 + B x^2 + C x + D.
int QuarticCandidates(double A, double B, double C, double D, double *out) {
    // Depressed: x = y - A/4, y^4 + p y^2 + q y + r.
    double a4 = A / 4, a42 = a4 * a4;
    double p = B - 6 * a42;
    double q = C - 2 * B * a4 + 8 * a42 * a4;
    double r = D - C * a4 + B * a42 - 3 * a42 * a42;
    int k = 0;
    // Resolvent: (y^2 + p/2 + m)^2 = 2m (y - q/(4m))^2 needs
    // 8m^3 + 8p m^2 + (2p^2 - 8r) m - q^2 = 0.
    double m = CubicLargest(p, p * p / 4 - r, -q * q / 8);
    if (!(m > 0) || std::abs(q) <= 1e-14 * (std::abs(p) * std::abs(p) + std::abs(r) + 1e-300)) {
        // Biquadratic (q ~ 0): z = y^2 solves z^2 + p z + r.
        double z[2];
        int nz = QuadraticCandidates(r, p, 1, z);
        for (int i = 0; i < nz; ++i) {
            double s = std::sqrt(std::max(z[i], 0.0));
            out[k++] = s - a4;
            out[k++] = -s - a4;
        }
        // With q tiny but not zero the Ferrari split below adds its candidates as well.
        if (!(m > 0)) return k;
    }
    double s = std::sqrt(2 * m);
    double t = q / (2 * s);
    // y^2 + s y + (p/2 + m - t) and y^2 - s y + (p/2 + m + t).
    double y[2];
    int n1 = QuadraticCandidates(p / 2 + m - t, s, 1, y);
    for (int i = 0; i < n1; ++i) out[k++] = y[i] - a4;
    int n2 = QuadraticCandidates(p / 2 + m + t, -s, 1, y);
    for (int i = 0; i < n2; ++i) out[k++] = y[i] - a4;
    return k;
}

class ClosedFormSolver final : public RootSolver {
  public:
    std::string_view Name() const override { return "closed-form"; }

    int Roots(std::span<const double> coef, double tMin, double tMax, std::span<double> roots,
              double tolerance) const override {
        uint64_t iters = 0;
        Prepared P;
        int k = 0;
        if (Prepare(coef, tMin, tMax, P))
            k = Unscale(
                P, roots.data(),
                ClosedFormSolve(P.c, P.n, tMin, tMax, roots, iters, ScaledTolerance(P, tolerance)));
        CountCall(*this, iters);
        return k;
    }
};

}  // namespace

int ClosedFormSolve(const double *c, int n, double tMin, double tMax, std::span<double> roots,
                    uint64_t &iters, double tolerance) {
    double cand[8];
    int nc = 0;
    // A leading term far below the others on the interval means a root far outside it; dividing by
    // that coefficient (the formulas are monic) would drown the roots inside: isolate them instead.
    if (n >= 3) {
        double T = std::max(std::abs(tMin), std::abs(tMax)), low = 0, lead = std::abs(c[n]);
        for (int i = n - 1; i >= 0; --i) low = low * T + std::abs(c[i]);
        for (int i = 0; i < n; ++i) lead *= T;
        if (!(lead > 1e-6 * low)) n = -n;  // marks the fallback below
    }
    switch (n) {
        case 1:
            cand[nc++] = -c[0] / c[1];
            break;
        case 2:
            nc = QuadraticCandidates(c[0], c[1], c[2], cand);
            break;
        case 3:
            nc = CubicCandidates(c[2] / c[3], c[1] / c[3], c[0] / c[3], cand);
            break;
        case 4:
            nc = QuarticCandidates(c[3] / c[4], c[2] / c[4], c[1] / c[4], c[0] / c[4], cand);
            break;
        default: {
            n = std::abs(n);
            double tmp[kMaxDegree + 1];
            int k = NewtonBisectionSolve(c, n, tMin, tMax, tmp, int(roots.size()), false, iters,
                                         tolerance);
            std::copy(tmp, tmp + k, roots.begin());
            return k;
        }
    }
    return ConfirmRoots(c, n, cand, nc, tMin, tMax, roots, iters, tolerance);
}

const RootSolver &ClosedFormSolverInstance() {
    static const ClosedFormSolver solver;
    return solver;
}

}  // namespace zs::solver
