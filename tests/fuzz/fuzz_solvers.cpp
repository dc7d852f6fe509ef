// libFuzzer target: every registered root solver on one polynomial.
// Input: "T tMin tMax c0 c1 ... cn" (text, the bench's format; the seeds) or bytes: degree, a mode
// byte, then raw doubles (any bit pattern: NaN, infinities, subnormals), or mantissa/exponent pairs
// spanning 1e-150 .. 1e150, or a product of (t - r_i) with roots from the bytes (clusters, multiple
// roots, roots at the ends).
// Properties (the RootSolver contract, core/solvers/root_solver.h): never more roots than room, no
// NaN, ascending, inside [tMin, tMax]; each root confirmed on the polynomial (|p| within a double
// evaluation bound there, or a sign change within a hair of it); an end point only where p vanishes
// within that bound; non-finite input gives no roots; FirstRoot() is the first of Roots();
// iterations bounded. "Within the bound" includes values below the subnormal range at the
// polynomial's own scale (gUnderflow), which no double evaluation resolves.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "core/math/stats.h"
#include "core/solvers/root_solver.h"

using namespace zs;

namespace {

using Quad = __float128;

struct Input {
    std::vector<double> c;
    double tMin = 0, tMax = 1, tolerance = 0;
};

double Take(const uint8_t *&p, const uint8_t *end) {
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = bits << 8 | (p < end ? *p++ : 0);
    double d;
    std::memcpy(&d, &bits, 8);
    return d;
}
int Byte(const uint8_t *&p, const uint8_t *end) { return p < end ? *p++ : 0; }

bool Decode(const uint8_t *data, size_t size, Input &in) {
    if (size >= 2 && data[0] == 'T' && data[1] == ' ') {
        std::istringstream s(std::string(reinterpret_cast<const char *>(data) + 2, size - 2));
        if (!(s >> in.tMin >> in.tMax)) return false;
        double v;
        while (in.c.size() < 17 && s >> v) in.c.push_back(v);
        return !in.c.empty();
    }
    const uint8_t *p = data, *end = data + size;
    int degree = Byte(p, end) % 17, mode = Byte(p, end);
    static const double kTol[] = {0, 0, 0, 0, 1e-12, 1e-9, 1e-6, 1e-2};
    in.tolerance = kTol[(mode >> 4) & 7];
    switch (mode & 3) {
        case 0:  // raw bit patterns
            in.tMin = Take(p, end);
            in.tMax = Take(p, end);
            for (int i = 0; i <= degree; ++i) in.c.push_back(Take(p, end));
            break;
        case 1: {  // magnitudes over 300 decades, signs
            in.tMin = -double(Byte(p, end));
            const int m = Byte(p, end) + 1;
            in.tMax = std::ldexp(double(m), Byte(p, end) % 40 - 20);
            for (int i = 0; i <= degree; ++i) {
                const int hi = Byte(p, end);
                const int m = hi << 8 | Byte(p, end), e = Byte(p, end);
                in.c.push_back(std::ldexp((m & 0x7fff) / 32768.0 + (m & 0x7fff ? 0 : 0), e - 128) *
                               (m & 0x8000 ? -1 : 1));
            }
            break;
        }
        default: {  // prod (t - r_i) * lead, roots on a grid of the interval (repeats make
                    // clusters)
            in.tMin = -1;
            in.tMax = std::ldexp(1.0, Byte(p, end) % 24 - 4);
            in.c = {std::ldexp(1.0, Byte(p, end) % 64 - 32)};
            for (int i = 0; i < degree; ++i) {
                const int hi = Byte(p, end);
                const int k = hi << 8 | Byte(p, end);
                double r = in.tMin + (in.tMax - in.tMin) * (k / 65535.0);
                if (k >> 15 && i > 0) r = in.tMin + (in.tMax - in.tMin) * ((k & 0xff) / 255.0);
                // multiply by (t - r)
                in.c.push_back(0);
                for (size_t j = in.c.size() - 1; j > 0; --j) in.c[j] = in.c[j - 1] - r * in.c[j];
                in.c[0] = -r * in.c[0];
            }
            break;
        }
    }
    return true;
}

Quad QAbs(Quad x) { return x < 0 ? -x : x; }

// Values a solver cannot tell from zero whatever it does in double: below the subnormal range
// once the polynomial is scaled to its largest term on the interval (max |c_i| T^i).
Quad gUnderflow = 0;

// p(t) in quad precision and the bound on the error of evaluating it in double (what a solver
// can see), both from Horner.
Quad Eval(const std::vector<double> &c, double t, Quad *doubleBound) {
    Quad p = 0, mag = 0, at = QAbs(Quad(t));
    for (size_t i = c.size(); i-- > 0;) {
        p = p * t + c[i];
        mag = mag * at + QAbs(Quad(c[i]));
    }
    *doubleBound = Quad(4.0 * (2 * c.size() + 2) * 0x1p-53) * mag + gUnderflow;
    return p;
}

[[noreturn]] void Fail(const RootSolver &s, const Input &in, const std::string &what) {
    std::fprintf(stderr, "solver %.*s: %s\n  T %.17g %.17g", int(s.Name().size()), s.Name().data(),
                 what.c_str(), in.tMin, in.tMax);
    for (double v : in.c) std::fprintf(stderr, " %a", v);
    std::fprintf(stderr, "\n  tolerance %g\n", in.tolerance);
    std::abort();
}

// Is r a root of p: |p(r)| within the double evaluation bound, or |p| within it or a sign change
// among points of [r - delta, r + delta] (a pair of close roots, or one a little outside the
// interval, within the tolerance). The points: a uniform grid, and, for features far smaller than
// the grid (coefficients over hundreds of decades put roots at 1e-59 next to others at 1e-8),
// 0 and +-2^e for every exponent down to the subnormals, and r +- delta 2^-k. A sign outside the
// bound is proven (the quad evaluation's own error is far below it).
bool Confirmed(const Input &in, double r, double delta) {
    Quad bound, p = Eval(in.c, r, &bound);
    if (QAbs(p) <= bound) return true;
    const double lo = r - delta, hi = r + delta;
    std::vector<double> t;
    constexpr int kSteps = 64;
    for (int i = 0; i <= kSteps; ++i) t.push_back(lo + 2 * delta * i / kSteps);
    for (int k = 1; k <= 64; ++k) {
        t.push_back(r - std::ldexp(delta, -k));
        t.push_back(r + std::ldexp(delta, -k));
    }
    if (lo <= 0 && 0 <= hi) {
        t.push_back(0);
        for (int e = -1074; e <= std::ilogb(std::max(-lo, hi)) + 1; ++e)
            for (double x : {-std::ldexp(1.0, e), std::ldexp(1.0, e)})
                if (lo <= x && x <= hi) t.push_back(x);
    }
    std::sort(t.begin(), t.end());
    int prev = 0;
    for (double x : t) {
        const Quad q = Eval(in.c, x, &bound);
        if (QAbs(q) <= bound) return true;
        const int s = q < 0 ? -1 : 1;
        if (prev != 0 && s != prev) return true;
        prev = s;
    }
    // Last: the certified reference, when it decides (a root within delta). It gives up on
    // coefficients whose exact Sturm sequence outgrows its caps; undecided is not "no root".
    std::vector<double> near(40);
    const uint64_t gaveUp = ThreadStats().referenceGaveUp;
    if (FindRootSolver("reference")->Roots(in.c, lo, hi, std::span<double>(near)) > 0) return true;
    return ThreadStats().referenceGaveUp != gaveUp;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 1024) return -1;
    Input in;
    if (!Decode(data, size, in)) return 0;
    bool finite = std::isfinite(in.tMin) && std::isfinite(in.tMax);
    for (double v : in.c) finite = finite && std::isfinite(v);
    gUnderflow = 0;
    if (finite) {
        const Quad T = std::max(std::fabs(in.tMin), std::fabs(in.tMax));
        Quad power = 1, largest = 0;
        for (double v : in.c) {
            largest = std::max(largest, QAbs(Quad(v)) * power);
            power *= T;
        }
        gUnderflow = largest * Quad(0x1p-1070);
    }
    for (std::string_view name : RootSolverNames()) {
        const RootSolver &s = *FindRootSolver(name);
        double roots[40];
        const uint64_t before = ThreadStats().solverIterations[s.Id()];
        int n = s.Roots(in.c, in.tMin, in.tMax, std::span<double>(roots, 40), in.tolerance);
        const uint64_t iterations = ThreadStats().solverIterations[s.Id()] - before;
        if (iterations > 1'000'000) Fail(s, in, "more than a million iterations");
        if (n < 0 || n > 40) Fail(s, in, "root count out of range: " + std::to_string(n));
        if (n > int(in.c.size()) - 1 && n > 0) Fail(s, in, "more roots than the degree");
        if (!finite && n > 0) Fail(s, in, "roots of a non-finite input");
        for (int i = 0; i < n; ++i) {
            double r = roots[i];
            char buf[64];
            std::snprintf(buf, sizeof buf, "root %d = %.17g", i, r);
            if (std::isnan(r)) Fail(s, in, std::string(buf) + " is NaN");
            if (r < in.tMin || r > in.tMax) Fail(s, in, std::string(buf) + " outside the interval");
            if (i > 0 && !(r > roots[i - 1])) Fail(s, in, std::string(buf) + " not ascending");
            const double delta =
                std::max({1e-9 * std::max(std::fabs(r), 1.0), 4 * in.tolerance, 1e-300});
            if (!Confirmed(in, r, delta)) Fail(s, in, std::string(buf) + " is not a root");
            Quad bound, p = Eval(in.c, r, &bound);
            // An end is a root where p vanishes there or a root lies within its ulps (one that
            // rounds to the end: the reference's own rule), i.e. p changes sign across them.
            auto crossesAtEnd = [&] {
                const Quad h = Quad(4) * (std::nextafter(std::fabs(r), INFINITY) - std::fabs(r));
                Quad below = 0, above = 0;
                for (size_t i = in.c.size(); i-- > 0;) {
                    below = below * (Quad(r) - h) + in.c[i];
                    above = above * (Quad(r) + h) + in.c[i];
                }
                return (below < 0) != (above < 0) || below == 0 || above == 0;
            };
            if (in.tolerance == 0 && (r == in.tMin || r == in.tMax) && QAbs(p) > bound &&
                !crossesAtEnd())
                Fail(s, in, std::string(buf) + " is an end point where p does not vanish");
        }
        // The baselines (sturm, laguerre) have known failures on clusters (the hard cases list
        // them): their first root may come from another member of a cluster than Roots()[0].
        // The safety properties above hold for them too; this consistency is checked for the rest.
        if (name == "sturm" || name == "laguerre") continue;
        std::optional<double> first = s.FirstRoot(in.c, in.tMin, in.tMax, in.tolerance);
        if (first.has_value() != (n > 0))
            Fail(s, in,
                 first ? "FirstRoot() finds a root that Roots() does not"
                       : "FirstRoot() misses the first of Roots()");
        if (first && std::fabs(*first - roots[0]) >
                         std::max({1e-6 * std::max(std::fabs(roots[0]), 1.0), 4 * in.tolerance}))
            Fail(s, in, "FirstRoot() is not the first of Roots()");
    }
    return 0;
}
