// Root solver benchmarks: every registered solver on the same recorded polynomials (ns per solve =
// the "per_solve" counter). `zeroset_bench --accuracy` first prints, per case and solver,
// root-count mismatches and the error against a __float128 reference in units of the conditioning
// limit.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/poly/polynomial.h"
#include "core/solvers/root_solver.h"
#include "tests/solvers/solver_test_util.h"

namespace zs {
namespace {

struct Case {
    std::vector<double> coef;
    double tMin, tMax;
};

constexpr int kPolys = 1024;

struct Vec {
    double x, y, z;
};
double Dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Rays from a camera at distance `dist` towards random points of the bounding box of a ring torus
// (R = 1, r = 0.25, around y). The origin is moved along the ray to just before the torus (the
// conditioning every torus intersector does); the interval is the ray's bounding-sphere segment.
std::vector<Case> TorusCases(double dist, uint64_t seed) {
    constexpr double R = 1, r = 0.25, K = R * R + r * r, Rb = R + r;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Case> cases;
    while (int(cases.size()) < kPolys) {
        Vec dirc{u(rng), u(rng) * 0.5, u(rng)};
        double l = std::sqrt(Dot(dirc, dirc));
        if (l < 1e-3) continue;
        Vec o{dirc.x / l * dist, dirc.y / l * dist, dirc.z / l * dist};
        Vec target{u(rng) * Rb, u(rng) * r, u(rng) * Rb};
        Vec d{target.x - o.x, target.y - o.y, target.z - o.z};
        double dl = std::sqrt(Dot(d, d));
        d = {d.x / dl, d.y / dl, d.z / dl};
        // Bounding sphere of radius R + r.
        double b = Dot(o, d), c = Dot(o, o) - Rb * Rb, disc = b * b - c;
        if (disc <= 0) continue;
        double tc = -b;  // closest approach to the centre
        double half = std::sqrt(disc);
        // Shift the origin to the entry of the bounding sphere: s = t - t0.
        double t0 = tc - half;
        Vec p{o.x + t0 * d.x, o.y + t0 * d.y, o.z + t0 * d.z};
        double B = 2 * Dot(p, d), C = Dot(p, p) - K;
        // (s^2 + B s + C)^2 + 4 R^2 ((py + s dy)^2 - r^2)
        Case cs;
        cs.coef = {C * C + 4 * R * R * (p.y * p.y - r * r), 2 * B * C + 8 * R * R * p.y * d.y,
                   B * B + 2 * C + 4 * R * R * d.y * d.y, 2 * B, 1};
        cs.tMin = 0;
        cs.tMax = 2 * half;
        cases.push_back(cs);
    }
    return cases;
}

std::vector<Case> FromRoots(int degree, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Case> cases;
    for (int i = 0; i < kPolys; ++i) {
        test::Factors f;
        for (int k = 0; k < degree; ++k) f.real.push_back(u(rng));
        cases.push_back({test::BuildPolynomial(f), 0, 1});
    }
    return cases;
}

std::vector<Case> RandomCoefficients(int degree, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Case> cases;
    for (int i = 0; i < kPolys; ++i) {
        std::vector<double> c(degree + 1);
        for (double &x : c) x = u(rng);
        cases.push_back({c, -1, 1});
    }
    return cases;
}

struct NamedCases {
    std::string name;
    std::vector<Case> cases;
};

const std::vector<NamedCases> &AllCases() {
    static const std::vector<NamedCases> all = {
        {"torus_d5", TorusCases(5, 1)},
        {"torus_d100", TorusCases(100, 2)},
        {"cubic_3roots_01", FromRoots(3, 9)},
        {"quartic_4roots_01", FromRoots(4, 3)},
        {"deg6_roots", FromRoots(6, 4)},
        {"deg10_roots", FromRoots(10, 5)},
        {"deg5_random", RandomCoefficients(5, 6)},
        {"deg6_random", RandomCoefficients(6, 7)},
        {"deg10_random", RandomCoefficients(10, 8)},
    };
    return all;
}

void BenchRoots(benchmark::State &state, const RootSolver *solver, const std::vector<Case> *cases) {
    double roots[kMaxDegree + 1];
    for (auto _ : state) {
        for (const Case &c : *cases) {
            int n = solver->Roots(c.coef, c.tMin, c.tMax, roots);
            benchmark::DoNotOptimize(n);
            benchmark::DoNotOptimize(roots[0]);
        }
    }
    state.counters["per_solve"] =
        benchmark::Counter(double(cases->size()), benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

void BenchFirst(benchmark::State &state, const RootSolver *solver, const std::vector<Case> *cases) {
    for (auto _ : state) {
        for (const Case &c : *cases) {
            auto r = solver->FirstRoot(c.coef, c.tMin, c.tMax);
            benchmark::DoNotOptimize(r);
        }
    }
    state.counters["per_solve"] =
        benchmark::Counter(double(cases->size()), benchmark::Counter::kIsIterationInvariantRate |
                                                      benchmark::Counter::kInvert);
}

// Accuracy against the __float128 reference on the first `count` polynomials of every case.
void PrintAccuracy(int count) {
    // m_close: missing reference roots closer to a neighbour than 100 conditioning limits (pairs
    // that double precision cannot tell from a double root, which the contract reports once).
    std::printf("%-18s %-17s %8s %8s %8s %8s %12s %12s\n", "case", "solver", "roots", "missing",
                "m_close", "extra", "max_err/lim", "med_err/lim");
    for (const NamedCases &nc : AllCases()) {
        std::vector<std::vector<double>> refs;
        for (int i = 0; i < count; ++i)
            refs.push_back(
                test::ReferenceRoots(nc.cases[i].coef, nc.cases[i].tMin, nc.cases[i].tMax));
        for (std::string_view name : RootSolverNames()) {
            const RootSolver *s = FindRootSolver(name);
            int total = 0, missing = 0, missingClose = 0, extra = 0;
            std::vector<double> ratios;
            for (int i = 0; i < count; ++i) {
                const Case &c = nc.cases[i];
                double roots[kMaxDegree + 1];
                int n = s->Roots(c.coef, c.tMin, c.tMax, roots);
                std::vector<bool> used(n, false);
                total += int(refs[i].size());
                for (size_t j = 0; j < refs[i].size(); ++j) {
                    double ref = refs[i][j];
                    double lim = test::ConditionLimit(c.coef, ref);
                    auto near = [&](size_t k) {
                        double other = refs[i][k];
                        return std::abs(other - ref) <
                               100 * (lim + test::ConditionLimit(c.coef, other));
                    };
                    bool close = (j > 0 && near(j - 1)) || (j + 1 < refs[i].size() && near(j + 1));
                    // Matched if within 1000 conditioning limits (an unmatched root counts as
                    // missing; the error statistics cover the matched ones).
                    int best = -1;
                    for (int k = 0; k < n; ++k)
                        if (!used[k] &&
                            (best < 0 || std::abs(roots[k] - ref) < std::abs(roots[best] - ref)))
                            best = k;
                    if (best >= 0 && std::abs(roots[best] - ref) <= std::max(1000 * lim, 1e-12)) {
                        used[best] = true;
                        ratios.push_back(std::abs(roots[best] - ref) / lim);
                    } else {
                        ++(close ? missingClose : missing);
                    }
                }
                for (int k = 0; k < n; ++k) extra += !used[k];
            }
            std::sort(ratios.begin(), ratios.end());
            double mx = ratios.empty() ? 0 : ratios.back();
            double med = ratios.empty() ? 0 : ratios[ratios.size() / 2];
            std::printf("%-18s %-17s %8d %8d %8d %8d %12.3g %12.3g\n", nc.name.c_str(),
                        std::string(name).c_str(), total, missing, missingClose, extra, mx, med);
        }
    }
    std::fflush(stdout);
}

}  // namespace
}  // namespace zs

int main(int argc, char **argv) {
    using namespace zs;
    std::vector<char *> args;
    bool accuracy = false;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--accuracy") == 0)
            accuracy = true;
        else
            args.push_back(argv[i]);
    }
    if (accuracy) PrintAccuracy(kPolys);
    for (const NamedCases &nc : AllCases()) {
        for (std::string_view name : RootSolverNames()) {
            const RootSolver *s = FindRootSolver(name);
            benchmark::RegisterBenchmark((nc.name + "/all/" + std::string(name)).c_str(),
                                         BenchRoots, s, &nc.cases);
            benchmark::RegisterBenchmark((nc.name + "/first/" + std::string(name)).c_str(),
                                         BenchFirst, s, &nc.cases);
        }
    }
    int n = int(args.size());
    benchmark::Initialize(&n, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
