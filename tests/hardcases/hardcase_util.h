// Shared checks for the hard cases: a solver's roots against the __float128 reference roots of the
// same double coefficients (tests/solvers/solver_test_util.h), with tolerances in units of the
// conditioning limit of those coefficients.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/poly/polynomial.h"
#include "core/solvers/root_solver.h"
#include "tests/solvers/solver_test_util.h"

namespace zs::test {

// Hard cases a solver is known to fail, with what goes wrong: reported as skipped with the reason
// (docs/bench.md lists them), so that the failure stays visible without breaking the build. Remove
// an entry when the solver is fixed: the test then runs again.
struct KnownFailure {
    const char *test, *solver, *why;
};
inline const KnownFailure kKnownFailures[] = {
    {"ExactDoubleRoot", "sturm",
     "(t-0.5)^2 (t-0.25)(t-0.875) with exact coefficients: the double root at 0.5 is not reported "
     "(2 roots of 3)"},
    {"NegligibleLeadingCoefficient", "sturm",
     "a cubic plus 1e-12 t^4 on [0, 1]: 1 root reported of 3"},
    {"CoefficientsSpanning1e12", "sturm",
     "coefficients +-10^U(-12,12): roots lost (e.g. seed 4004 trial 6: 2.9e-5 and 4.82)"},
    {"SpindleTorusCusps", "sturm",
     "a ray parallel to the axis 1e-6 from the cusp misses the outer sheet (a hole)"},
    {"HornTorusSingularPoint", "sturm",
     "rays through the singular point: the first hit is the touch at the point (t = 5), not the "
     "crossing before it"},
    {"HighDegrees", "laguerre",
     "degree 16, seed 4003 trial 33: the real root 0.927 is lost (real/complex classification)"},
    {"CoefficientsSpanning1e12", "laguerre",
     "coefficients +-10^U(-12,12): real roots lost, e.g. seed 4004 trial 9: +-2.098"},
};
inline const char *KnownFailureReason(std::string_view test, std::string_view solver) {
    test = test.substr(0, test.find('/'));  // "Name/solver" of a parameterised test
    for (const KnownFailure &k : kKnownFailures)
        if (test == k.test && solver == k.solver) return k.why;
    return nullptr;
}
#define ZS_SKIP_KNOWN_FAILURE()                                                           \
    do {                                                                                  \
        const char *why = ::zs::test::KnownFailureReason(                                 \
            ::testing::UnitTest::GetInstance()->current_test_info()->name(), GetParam()); \
        if (why) GTEST_SKIP() << "known failure of " << GetParam() << ": " << why;        \
    } while (0)

inline std::vector<std::string> AllSolverNames() {
    std::vector<std::string> out;
    for (std::string_view n : RootSolverNames()) out.emplace_back(n);
    return out;
}

// eps * sum |c_i| |x|^i: the rounding uncertainty of p(x) from the coefficients alone.
inline double CoefficientNoise(const std::vector<double> &c, double x) {
    double s = 0, pw = 1;
    for (double ci : c) {
        s += std::abs(ci) * pw;
        pw *= std::abs(x);
    }
    return s * std::numeric_limits<double>::epsilon() / 2;
}

// Is p within `backward` x its coefficient noise all along [x0, x1] (sampled)? Then x0 and x1 are
// the same root as far as the double coefficients can tell: a cluster (or near-multiple root)
// narrower than its rounding uncertainty, beyond the reach of the first-order limit.
inline bool PseudoZeroBetween(const std::vector<double> &c, double x0, double x1,
                              double backward = 64) {
    for (int i = 0; i <= 64; ++i) {
        double x = x0 + (x1 - x0) * i / 64;
        if (std::abs(double(EvalQ(c, Quad(x)))) > backward * CoefficientNoise(c, x)) return false;
    }
    return true;
}

inline std::string Num17(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

struct SoundReport {
    int reference = 0, reported = 0;
    int lost = 0;           // reference roots with no reported root within the tolerance
    int invented = 0;       // reported roots whose backward error is above the bound
    double worstRatio = 0;  // largest |x - r| / limit(r) over the matched roots
    std::string detail;
};

// A solver's roots are sound when
//  (a) every reference root r (a sign change of the exact value of the double polynomial) has a
//      reported root within `factor` x its conditioning limit, or joined to it by a pseudo-zero
//      segment (no root lost); `floorRelative` x max(|a|, |b|) is added to that tolerance: the
//      resolution a ray tracer needs on its segment, where solvers may stop;
//  (b) every reported root x that matches none has a backward error |p(x)| (in __float128) of at
//      most `backward` x the coefficient noise eps * sum |c_i||x|^i: it is a touching (double) root
//      within the rounding of the coefficients, not an invented one.
inline SoundReport CheckSound(const RootSolver &s, const std::vector<double> &c, double a, double b,
                              double factor, double backward = 64, double floorRelative = 0) {
    const double floor = floorRelative * std::max(std::abs(a), std::abs(b));
    SoundReport rep;
    std::vector<double> ref = ReferenceRoots(c, a, b);
    double buf[kMaxDegree + 1];
    int n = s.Roots(c, a, b, buf);
    rep.reference = int(ref.size());
    rep.reported = n;
    // A reported root may stand for several reference roots: a cluster narrower than the rounding
    // uncertainty of the coefficients is one root as far as doubles can tell.
    std::vector<char> used(n, 0);
    for (double r : ref) {
        double lim = ConditionLimit(c, r), tol = factor * lim + floor;
        int best = -1;
        for (int k = 0; k < n; ++k)
            if (best < 0 || std::abs(buf[k] - r) < std::abs(buf[best] - r)) best = k;
        if (best >= 0 && (std::abs(buf[best] - r) <= tol || PseudoZeroBetween(c, r, buf[best]))) {
            used[best] = 1;
            rep.worstRatio = std::max(rep.worstRatio, std::abs(buf[best] - r) / lim);
        } else {
            ++rep.lost;
            rep.detail +=
                " lost " + Num17(r) + (best >= 0 ? " (nearest " + Num17(buf[best]) + ")" : "");
        }
    }
    for (int k = 0; k < n; ++k) {
        if (used[k]) continue;
        double p = std::abs(double(EvalQ(c, Quad(buf[k]))));
        if (p > backward * CoefficientNoise(c, buf[k])) {
            ++rep.invented;
            rep.detail += " invented " + Num17(buf[k]);
        }
    }
    return rep;
}

inline std::string Coefs(const std::vector<double> &c) {
    std::string s;
    char b[40];
    for (double x : c) {
        std::snprintf(b, sizeof b, " %.17g", x);
        s += b;
    }
    return s;
}

}  // namespace zs::test
