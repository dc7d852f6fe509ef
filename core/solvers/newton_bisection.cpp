// "newton-bisection": derivative isolation after Yuksel, "High-Performance Polynomial Root Finding
// for Graphics", HPG 2022. The roots of p' (found recursively) split [tMin, tMax] into intervals
// where p is monotone; an interval whose ends have opposite signs holds exactly one root, found by
// Newton's method safeguarded by bisection. Signs within the plain evaluation noise are decided by
// compensated Horner; a split point where even that is within its bound is a double root (a
// tangent ray), and an interval end is a root only if p crosses or touches zero there
// (EndIsRoot). Specialised on the degree by templates; nothing allocates.
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

// Ascending distinct roots of the quadratic c0 + c1 t + c2 t^2 (c2 != 0) in [a, b]. Stable form
// (q = -(b + sign(b) sqrt(disc)) / 2, t1 = q / c2, t2 = c0 / q); a vertex inside the noise band is
// a double root. touches = false (a derivative, whose roots only split intervals): no double root
// at the vertex.
int Quadratic(const double *c, double a, double b, double *roots, bool touches) {
    // A derivative's roots only split: the plain discriminant will do there (DifferenceOfProducts
    // is two std::fma calls, a libm call each without -mfma).
    double disc =
        touches ? DifferenceOfProducts(c[1], c[1], 4 * c[2], c[0]) : c[1] * c[1] - 4 * c[2] * c[0];
    double vertex = -c[1] / (2 * c[2]);
    int k = 0;
    if (!touches) {
        if (disc <= 0) return 0;
    } else if (disc <= 0 || NoisySign(c, 2, vertex) == 0) {
        if (vertex >= a && vertex <= b && NoisySign(c, 2, vertex) == 0) roots[k++] = vertex;
        return k;
    }
    double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
    double t1 = q / c[2], t2 = q != 0 ? c[0] / q : 0.0;
    if (t1 > t2) std::swap(t1, t2);
    if (t1 >= a && t1 <= b) roots[k++] = t1;
    if (t2 >= a && t2 <= b && (k == 0 || t2 != roots[0])) roots[k++] = t2;
    return k;
}

// Where the roots found at one level go, one at a time in ascending order: a derivative's roots to
// the level above (split points), the caller's roots to the output. Returning true stops the whole
// recursion. A plain function pointer and context, so that each degree is instantiated twice (top
// or derivative) rather than once per chain of callers.
struct Sink {
    bool (*fn)(void *self, double x);
    void *self;
    bool operator()(double x) const { return fn(self, x); }
};

// What one solve shares across its recursion.
struct Context {
    uint64_t iters = 0;
    double tolerance = 0;  // RootSolver's knob, for the caller's roots only
    // |p| above this is outside Higham's a-priori error bound anywhere on the interval: its sign
    // needs no running bound, which saves an EvalBound pass (its cost: docs/bench.md,
    // "Measurements cited by the code").
    double noise = 0;
};

// Emits the roots of c (degree N) in [a, b], ascending, lazily: the roots of p' are produced one
// by one (recursively, the same way) and each closes the next monotone piece of p, so the caller
// can stop after the first root without isolating the rest (Yuksel 2022, section 4; measured:
// docs/bench.md, "Measurements cited by the code").
// Top: the caller's polynomial (full accuracy, touches count); otherwise a derivative whose roots
// only split.
template <int N, bool Top>
bool ForEachRoot(const double *c, double a, double b, Sink emit, Context &ctx) {
    if constexpr (N == 1) {
        double x = -c[0] / c[1];
        // Rounding may put a root at an end just outside: it is moved to the end only from within
        // 4 ulps of the root itself, so a tiny root is not moved onto a distant end (an absolute
        // floor of 4 ulps of 1 would move a root of -2e-86 to an end at 3e-203).
        double tol = 4 * kMachineEpsilon * std::abs(x);
        if (x < a && x >= a - tol) x = a;
        if (x > b && x <= b + tol) x = b;
        return x >= a && x <= b && emit(x);
    } else if constexpr (N == 2) {
        double r[2];
        int k = Quadratic(c, a, b, r, Top);
        for (int i = 0; i < k; ++i)
            if (emit(r[i])) return true;
        return false;
    } else {
        // The monotone pieces of p, closed one at a time by the roots of p' (and finally by b).
        struct Walk {
            const double *c;
            Context *ctx;
            Sink emit;
            double end;  // b
            double xPrev, pPrev;
            int sPrev;
            // Touches matter only on the caller's polynomial: a derivative that touches zero
            // without changing sign leaves p monotone, so plain signs suffice there.
            // On the caller's polynomial a sign inside the plain evaluation noise is evaluated
            // again by compensated Horner (solver_util.h): only a value within that much tighter
            // bound is a root or a touch. A torus seen from 1e4 units has p within the plain
            // noise on its whole segment, so with plain signs every split point would be a root.
            int Sign(double x, double *v) const {
                *v = Eval(c, N, x);
                if constexpr (Top) {
                    if (!(std::abs(*v) > ctx->noise)) {
                        int s = NoisySign(c, N, x, v);
                        return s != 0 ? s : CompensatedSign(c, N, x, v);
                    }
                }
                return *v > 0 ? 1 : *v < 0 ? -1 : 0;
            }
            bool Close(double x, bool refined = false) {
                if (!(x > xPrev)) return false;  // a repeated split point
                double p;
                int s = Sign(x, &p);
                bool stop = false;
                if (Top && !refined && x != end && s != 0 && s == sPrev) {
                    // No sign change at an extremum of p: it may still touch zero (a tangent
                    // ray, or a horn torus's centre), or cross it twice between split points
                    // that are only accurate to 1e-9 of the interval. Where it can, the
                    // extremum is refined and walked as a split point of its own.
                    double xe;
                    if (MayTouch(x, p, s, &xe)) {
                        if (xe < x && Close(xe, true)) return true;
                        if (xe > x) {
                            if (Close(x, true)) return true;
                            return Close(xe, true);
                        }
                        s = Sign(x, &p);
                    }
                }
                if (Top && x == end) {
                    // The interval's end is a root only if p crosses or touches zero there (a
                    // root within its ulps, inside or just outside, is reported as the end).
                    if (!(std::abs(p) > 8 * ctx->noise) && EndIsRoot(c, N, x))
                        stop = emit(x);
                    else if (s != 0 && sPrev != 0 && s != sPrev)
                        stop = emit(NewtonBisect<N>(c, N, xPrev, x, pPrev, p, ctx->iters, Top,
                                                    ctx->tolerance, ctx->noise));
                } else if (s == 0) {
                    stop = emit(x);
                } else if (sPrev != 0 && s != sPrev) {
                    stop =
                        emit(NewtonBisect<N>(c, N, xPrev, x, pPrev, p, ctx->iters, Top,
                                             Top ? ctx->tolerance : 0.0, Top ? ctx->noise : 0.0));
                }
                xPrev = x;
                pPrev = p;
                sPrev = s;
                return stop;
            }
            // Can the extremum of p next to the split point x (p(x) = p, sign s) reach zero? The
            // split point is within about 1e-9 of the interval of the true extremum, so p there
            // differs from p(x) by at most ~1e-18 of the a-priori magnitude: only a p(x) within
            // 1e-10 of it is looked at (nothing for a ray that clearly misses). Then Newton on
            // p' gives the extremum *xe, if it stays next to x.
            bool MayTouch(double x, double p, int s, double *xe) const {
                const double magnitude = ctx->noise / (2 * Gamma(2 * N));
                if (!(std::abs(p) <= 1e-10 * magnitude)) return false;
                double v = c[N], d = 0, dd = 0;
                for (int i = N - 1; i >= 0; --i) {
                    dd = MulAdd(dd, x, d);
                    d = MulAdd(d, x, v);
                    v = MulAdd(v, x, c[i]);
                }
                // Toward zero only: a minimum above zero or a maximum below it.
                if (!(dd * s > 0)) return false;
                uint64_t iters = 0;
                *xe = ExtremumRefine(c, N, x, iters);
                ctx->iters += iters;
                const double reach = 1e-6 * (end - xPrev) + 4 * kMachineEpsilon * std::abs(x);
                return *xe != x && std::abs(*xe - x) <= reach && *xe > xPrev && *xe < end;
            }
            static bool Split(void *self, double x) { return static_cast<Walk *>(self)->Close(x); }
        };
        Walk w{c, &ctx, emit, b, a, 0, 0};
        w.sPrev = w.Sign(a, &w.pPrev);
        if constexpr (Top) {
            // A root at the start (within its ulps) is the first piece's only root. Above 8x the
            // a-priori noise no root is within 4 ulps (EndIsRoot's own test, for free here).
            if (!(std::abs(w.pPrev) > 8 * ctx.noise) && EndIsRoot(c, N, a)) {
                if (emit(a)) return true;
                w.sPrev = 0;
            }
        } else if (w.sPrev == 0 && emit(a)) {
            return true;
        }
        double d[N];
        for (int i = 0; i < N; ++i) d[i] = c[i + 1] * (i + 1);
        if (ForEachRoot<N - 1, false>(d, a, b, Sink{&Walk::Split, &w}, ctx)) return true;
        return w.Close(b);
    }
}

// The caller's roots, collected: all of them (up to max), or the first.
struct Collect {
    double *roots;
    int max, k = 0;
    bool firstOnly;
    static bool Add(void *self, double x) {
        Collect &o = *static_cast<Collect *>(self);
        if (o.k > 0 && o.roots[o.k - 1] == x) return false;
        o.roots[o.k++] = x;
        return o.firstOnly || o.k >= o.max;
    }
};

template <int... Ns>
int Dispatch(std::integer_sequence<int, Ns...>, const double *c, int n, double a, double b,
             Collect &out, Context &ctx) {
    Sink sink{&Collect::Add, &out};
    (void)((n == Ns + 1 ? (ForEachRoot<Ns + 1, true>(c, a, b, sink, ctx), true) : false) || ...);
    return out.k;
}

class NewtonBisectionSolver final : public PreparedSolver {
  public:
    std::string_view Name() const override { return "newton-bisection"; }

  private:
    int Solve(const Prepared &P, double tMin, double tMax, std::span<double> roots, bool firstOnly,
              double tolerance, uint64_t &iters) const override {
        double tmp[kMaxDegree + 1];
        int k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, int(roots.size()), firstOnly, iters,
                                     tolerance);
        std::copy(tmp, tmp + k, roots.begin());
        return k;
    }
};

}  // namespace

int NewtonBisectionSolve(const double *c, int n, double tMin, double tMax, double *roots,
                         int maxRoots, bool firstOnly, uint64_t &iters, double tolerance) {
    if (n < 1 || n > kMaxDegree || maxRoots < 1) return 0;
    Context ctx;
    ctx.tolerance = tolerance;
    // Higham's a-priori bound gamma(2n) sum |c_i| T^i, doubled: the running bound (NoisySign) is
    // never above it.
    double T = std::max(std::abs(tMin), std::abs(tMax)), s = 0;
    for (int i = n; i >= 0; --i) s = MulAdd(s, T, std::abs(c[i]));
    ctx.noise = 2 * Gamma(2 * n) * s;
    Collect out{roots, maxRoots, 0, firstOnly};
    int k = Dispatch(std::make_integer_sequence<int, kMaxDegree>{}, c, n, tMin, tMax, out, ctx);
    iters += ctx.iters;
    return k;
}

const RootSolver &NewtonBisectionSolverInstance() {
    static const NewtonBisectionSolver solver;
    return solver;
}

}  // namespace zs::solver
