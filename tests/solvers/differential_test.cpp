// Differential testing of every solver against the certified reference, and of the reference
// against an independent check (MPFR at 2000 bits: a Sturm count over rounding cells and a sign
// change across each root's cell), on random polynomials of degrees 1 to 16 at every magnitude:
// coefficients from the subnormal range to near the largest double, roots from 2^-50 to 2^50.
// Families: simple roots, clusters (relative gaps 1e-3 to 1e-12), exact double roots, near-double
// roots (gaps near sqrt(eps)), and complex pairs (imaginary parts down to 1e-8 of the scale), each
// with simple roots beside them.
//
// A solver's roots are matched one to one with the reference's, in order, each within a window no
// wider than half the gap to the neighbouring reference roots: a reference root left over is
// LOST, a solver root left over is INVENTED. The contract (root_solver.h) lets a solver report a
// touch (a near-double root, or a complex pair closer to the axis than the evaluation noise) as
// one root: an invented root where p is within its double evaluation bound of zero at an extremum
// is counted apart, as a touch. auto, newton-bisection and reference lose and invent nothing; the
// other solvers' counts are printed per family (docs/bench/differential.md:
// ZEROSET_DIFFERENTIAL_TABLE).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/solvers/certified_roots.h"
#include "core/solvers/root_solver.h"
#include "tests/solvers/mpfr_util.h"
#include "tests/solvers/solver_test_util.h"

namespace zs {
namespace {

using namespace test;

enum class Family { kSimple, kClustered, kDouble, kNearDouble, kComplex };
const char *kFamilyNames[] = {"simple", "clustered", "double", "near-double", "complex pairs"};

struct Case {
    std::vector<double> c;
    double tMin, tMax, scale;
    Family family;
    std::string where;
};

// A dyadic number near x with at most 12 significant bits, so that exact double roots stay exact.
double Short(double x) {
    int e;
    double m = std::frexp(x, &e);
    return std::ldexp(std::round(m * 4096) / 4096, e);
}

Case MakeCase(Family family, int degree, int rootExp, int coefExp, std::mt19937_64 &rng,
              const std::string &where) {
    std::uniform_real_distribution<double> u(-2, 2), u01(0, 1);
    const double s = std::ldexp(1.0, rootExp);
    Factors f;
    int left = degree;
    auto simple = [&](int n) {
        for (int i = 0; i < n; ++i) f.real.push_back(u(rng) * s);
    };
    switch (family) {
        case Family::kSimple:
            simple(left);
            left = 0;
            break;
        case Family::kClustered: {
            const double gaps[] = {1e-3, 1e-6, 1e-9, 1e-12};
            const double g = gaps[rng() % 4], r = u(rng) * s;
            const int k = std::min(left, 2 + int(rng() % 3));
            for (int i = 0; i < k; ++i) f.real.push_back(r * (1 + i * g));
            left -= k;
            break;
        }
        case Family::kDouble:
            if (left >= 2) {
                const double r = Short(u(rng)) * s;
                f.real.push_back(r);
                f.real.push_back(r);
                left -= 2;
            }
            break;
        case Family::kNearDouble:
            if (left >= 2) {
                const double r = u(rng) * s, g = (u01(rng) < 0.5 ? 1e-7 : 1e-8) * s;
                f.real.push_back(r);
                f.real.push_back(r + g);
                left -= 2;
            }
            break;
        case Family::kComplex:
            while (left >= 2 && (f.complex.empty() || u01(rng) < 0.5)) {
                const double bs[] = {1e-1, 1e-4, 1e-8};
                f.complex.push_back({u(rng) * s, bs[rng() % 3] * s});
                left -= 2;
            }
            break;
    }
    simple(left);
    f.scale = std::ldexp(1.0 + u01(rng), coefExp) * (rng() % 2 ? 1 : -1);
    Case cs;
    cs.c = BuildPolynomial(f);
    cs.tMin = -3 * s;
    cs.tMax = 3 * s;
    if (rng() % 8 == 0) cs.tMin = -INFINITY, cs.tMax = INFINITY;
    cs.scale = s;
    cs.family = family;
    cs.where = where;
    return cs;
}

// Every coefficient finite and the largest below the overflow range.
bool Representable(const std::vector<double> &c) {
    double big = 0;
    for (double x : c) {
        if (!std::isfinite(x)) return false;
        big = std::max(big, std::abs(x));
    }
    return big > 0 && big < 1e300;
}

// The independent check of the reference's answer: the MPFR Sturm count over the rounding cells of
// [tMin, tMax] (clipped as the reference clips an infinite interval), and a sign change of the
// exact polynomial across each reported root's cell, or a zero at it.
bool ReferenceAgreesWithMpfr(const Case &cs, const std::vector<double> &ref, std::string *why) {
    MpPoly p = ToMp(cs.c);
    if (p.size() < 2) return ref.empty();
    const std::vector<MpPoly> seq = MpSturm(p);
    double a = cs.tMin, b = cs.tMax;
    if (!std::isfinite(a) || !std::isfinite(b)) {
        // Cauchy's bound, as the reference takes it: every root is inside.
        double k = 0;
        for (size_t i = 0; i + 1 < cs.c.size(); ++i)
            if (cs.c[i] != 0)
                k = std::max(k, double(std::ilogb(cs.c[i]) - std::ilogb(cs.c.back()) + 1));
        const double bound = std::ldexp(1.0, int(k) + 1);
        a = std::max(a, -bound);
        b = std::min(b, bound);
    }
    const int count = Variations(seq, CellLow(a)) - Variations(seq, CellHigh(b));
    if (count != int(ref.size())) {
        *why = "MPFR counts " + std::to_string(count) + " roots, the reference " +
               std::to_string(ref.size());
        return false;
    }
    for (double r : ref) {
        const int lo = SignAt(p, CellLow(r)), hi = SignAt(p, CellHigh(r));
        // A root of even multiplicity has no sign change: p vanishes at r itself then.
        if (!(lo * hi < 0 || SignAt(p, Mp(r)) == 0 || lo == 0 || hi == 0)) {
            // Multiplicity 2 at a root that is not a double: a tiny touch inside the cell.
            Mp m(r);
            if (SignAt(p, m) * lo > 0 && SignAt(p, m) * hi > 0) {
                std::ostringstream o;
                o.precision(17);
                o << "no sign change across the cell of " << r;
                *why = o.str();
                return false;
            }
        }
    }
    return true;
}

// |p(t)| within the double Horner evaluation bound (what a double-precision solver can see).
bool WithinEvaluationNoise(const std::vector<double> &c, double t) {
    Quad v = 0, mag = 0, at = t < 0 ? -Quad(t) : Quad(t);
    for (size_t i = c.size(); i-- > 0;) {
        v = v * t + c[i];
        mag = mag * at + (c[i] < 0 ? -Quad(c[i]) : Quad(c[i]));
    }
    const Quad bound = Quad(4.0 * (2 * c.size() + 2) * 0x1p-53) * mag + Quad(0x1p-1070) * mag;
    return (v < 0 ? -v : v) <= bound;
}

struct Tally {
    int cases = 0, roots = 0, lost = 0, invented = 0, touches = 0, merged = 0;
    std::string firstLost, firstInvented;
};

// One-to-one matching of the solver's roots with the reference's, in ascending order.
void Match(const Case &cs, const std::vector<double> &ref, const std::vector<double> &got,
           Tally &t) {
    auto window = [&](size_t i) {
        double w = 1e-6 * std::max(std::abs(ref[i]), cs.scale);
        if (i > 0) w = std::min(w, 0.5 * (ref[i] - ref[i - 1]));
        if (i + 1 < ref.size()) w = std::min(w, 0.5 * (ref[i + 1] - ref[i]));
        // At least the cell: ulp-level roots are one double apart.
        return std::max(w, 4 * (std::nextafter(std::abs(ref[i]), INFINITY) - std::abs(ref[i])));
    };
    std::vector<bool> used(got.size(), false), matched(ref.size(), false);
    t.roots += int(ref.size());
    for (size_t i = 0; i < ref.size(); ++i) {
        const double w = window(i);
        size_t best = got.size();
        for (size_t j = 0; j < got.size(); ++j)
            if (!used[j] && std::abs(got[j] - ref[i]) <= w &&
                (best == got.size() || std::abs(got[j] - ref[i]) < std::abs(got[best] - ref[i])))
                best = j;
        if (best < got.size()) used[best] = matched[i] = true;
    }
    // Reference roots so close that p stays within its double evaluation noise between them (a
    // near-double root, a cluster): the contract lets a double solver report them once, as one
    // root between them. A root left over beside such a neighbour, with one solver root in the
    // span, is merged, not lost.
    auto spanned = [&](size_t a, size_t b) {
        for (size_t j = 0; j < got.size(); ++j)
            if (got[j] >= ref[a] - window(a) && got[j] <= ref[b] + window(b)) return true;
        return false;
    };
    for (size_t i = 0; i < ref.size(); ++i) {
        if (matched[i]) continue;
        bool merged = false;
        for (size_t k : {i - 1, i + 1}) {
            if (k >= ref.size()) continue;  // i - 1 wraps at 0
            const size_t a = std::min(i, k), b = std::max(i, k);
            if (WithinEvaluationNoise(cs.c, 0.5 * (ref[a] + ref[b])) && spanned(a, b))
                merged = true;
        }
        if (merged) {
            ++t.merged;
        } else {
            ++t.lost;
            if (t.firstLost.empty()) {
                std::ostringstream o;
                o.precision(17);
                o << cs.where << ": lost " << ref[i] << " of";
                for (double r : ref) o << " " << r;
                o << "; got";
                for (double g : got) o << " " << g;
                o << "; T " << cs.tMin << " " << cs.tMax << " coef";
                char buf[40];
                for (double c : cs.c) {
                    std::snprintf(buf, sizeof buf, " %a", c);
                    o << buf;
                }
                t.firstLost = o.str();
            }
        }
    }
    for (size_t j = 0; j < got.size(); ++j) {
        if (used[j]) continue;
        // A touch: p within its evaluation noise there (a near-double root or a complex pair
        // hugging the axis), which the contract allows a double-precision solver to report once.
        if (WithinEvaluationNoise(cs.c, got[j])) {
            ++t.touches;
            continue;
        }
        ++t.invented;
        if (t.firstInvented.empty()) {
            std::ostringstream o;
            o.precision(17);
            o << cs.where << ": invented " << got[j];
            t.firstInvented = o.str();
        }
    }
}

TEST(SolverDifferential, EverySolverAgainstTheReferenceAtEveryMagnitude) {
    const uint64_t seed = 20261223;
    std::mt19937_64 rng(seed);
    const std::vector<std::string_view> solvers = RootSolverNames();
    std::map<std::pair<std::string, int>, Tally> tally;  // (solver, family)
    int cases = 0, gaveUp = 0;
    const int rootExps[] = {-50, -20, -4, 0, 4, 20, 50};
    for (int degree = 1; degree <= 16; ++degree)
        for (int rootExp : rootExps)
            for (int fam = 0; fam < 5; ++fam) {
                // Coefficient scales from near the subnormal range to near the top: the largest
                // coefficient is about 2^(coefExp + degree·max(rootExp, 0)).
                const int top = degree * std::max(rootExp, 0),
                          bottom = degree * std::min(rootExp, 0);
                const int coefExps[] = {-1040 - bottom, 0, 1000 - top};
                for (int coefExp : coefExps) {
                    std::ostringstream where;
                    where << "seed " << seed << " degree " << degree << " roots 2^" << rootExp
                          << " coefficients 2^" << coefExp << " " << kFamilyNames[fam];
                    Case cs = MakeCase(Family(fam), degree, rootExp, coefExp, rng, where.str());
                    if (!Representable(cs.c)) continue;
                    std::vector<double> ref;
                    if (CertifiedRoots(cs.c, cs.tMin, cs.tMax, ref) == CertifiedStatus::kGaveUp) {
                        ++gaveUp;
                        continue;
                    }
                    std::string why;
                    ASSERT_TRUE(ReferenceAgreesWithMpfr(cs, ref, &why)) << cs.where << ": " << why;
                    ++cases;
                    for (std::string_view name : solvers) {
                        std::vector<double> got(64);
                        const int n = FindRootSolver(name)->Roots(cs.c, cs.tMin, cs.tMax, got);
                        got.resize(size_t(std::max(n, 0)));
                        Tally &t = tally[{std::string(name), fam}];
                        ++t.cases;
                        Match(cs, ref, got, t);
                    }
                }
            }
    EXPECT_GT(cases, 1200);
    EXPECT_EQ(gaveUp, 0);
    // The table: lost / invented (touches) per solver and family.
    std::ostringstream md;
    md << "| solver | roots | ";
    for (const char *f : kFamilyNames) md << f << " | ";
    md << "\n|---|---|";
    for (size_t i = 0; i < std::size(kFamilyNames); ++i) md << "---|";
    md << "\n";
    for (std::string_view name : solvers) {
        int roots = 0;
        for (int fam = 0; fam < 5; ++fam) roots += tally[{std::string(name), fam}].roots;
        md << "| " << name << " | " << roots << " | ";
        for (int fam = 0; fam < 5; ++fam) {
            const Tally &t = tally[{std::string(name), fam}];
            md << t.lost << " lost, " << t.invented << " invented";
            if (t.merged || t.touches)
                md << " (" << t.merged << " merged, " << t.touches << " touches)";
            md << " | ";
        }
        md << "\n";
    }
    std::printf("%d polynomials (seed %llu)\n%s", cases, (unsigned long long)seed,
                md.str().c_str());
    for (const auto &[key, t] : tally)
        if (!t.firstLost.empty() && std::getenv("ZEROSET_DIFFERENTIAL_VERBOSE"))
            std::printf("%s %s: %s\n", key.first.c_str(), kFamilyNames[key.second],
                        t.firstLost.c_str());
    if (const char *path = std::getenv("ZEROSET_DIFFERENTIAL_TABLE"))
        std::ofstream(path)
            << "# Every solver against the certified reference\n\n"
               "Written by `ZEROSET_DIFFERENTIAL_TABLE=docs/bench/differential.md "
               "build/zeroset_tests --gtest_filter=SolverDifferential.*` "
               "(tests/solvers/differential_test.cpp, which says how the polynomials are made and "
               "matched). "
            << cases << " polynomials, seed " << seed
            << ", degrees 1 to 16, roots at scales 2^-50 to 2^50, coefficients from near the "
               "subnormal range to near the largest double; the reference itself is checked "
               "against MPFR at 2000 bits on every one. Per family: the reference's roots a "
               "solver lost, the roots it invented, and, in parentheses, the near-double roots it "
               "merged into one (p within its double evaluation noise between them) and the "
               "touches it reported (p within that noise at an extremum), which the solver "
               "contract allows.\n\n"
            << md.str();
    for (const char *name : {"auto", "newton-bisection", "reference"})
        for (int fam = 0; fam < 5; ++fam) {
            const Tally &t = tally[{name, fam}];
            EXPECT_EQ(t.lost, 0) << name << " " << kFamilyNames[fam] << ": " << t.firstLost;
            EXPECT_EQ(t.invented, 0) << name << " " << kFamilyNames[fam] << ": " << t.firstInvented;
        }
}

}  // namespace
}  // namespace zs
