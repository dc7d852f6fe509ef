// `zeroset bench solvers`: polynomial sets (generated with fixed seeds, or recorded from shapes),
// timing of every solver on them, and scoring against the "reference" solver.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

#include "core/format.h"
#include "core/math/transform.h"
#include "core/render/render.h"
#include "core/shapes/ray_condition.h"
#include "core/shapes/torus.h"
#include "core/solvers/root_solver.h"
#include "importers/native/native_importer.h"
#include "validate/bench.h"

namespace zs::bench {

namespace {

using Quad = __float128;

// ---- Generated sets ----

// scale * prod (t - r_i), expanded in __float128 and rounded once to double.
std::vector<double> FromRoots(const std::vector<double> &roots) {
    std::vector<Quad> c{Quad(1)};
    for (double r : roots) {
        std::vector<Quad> n(c.size() + 1, 0);
        for (size_t i = 0; i < c.size(); ++i) {
            n[i] -= c[i] * Quad(r);
            n[i + 1] += c[i];
        }
        c = n;
    }
    return std::vector<double>(c.begin(), c.end());
}

PolySet RootsSet(int degree, int count, uint64_t seed) {
    PolySet s{"roots01_d" + std::to_string(degree),
              "degree " + std::to_string(degree) + ", all roots uniform in [0, 1], on [0, 1]",
              {}};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < count; ++i) {
        std::vector<double> r(degree);
        for (double &x : r) x = u(rng);
        s.cases.push_back({FromRoots(r), 0, 1});
    }
    return s;
}

// All roots within a cluster of width 10^-U(1,3) around a centre in [0.1, 0.9].
PolySet ClusterSet(int degree, int count, uint64_t seed) {
    PolySet s{"cluster_d" + std::to_string(degree),
              "degree " + std::to_string(degree) +
                  ", all roots in a cluster of width 1e-3..1e-1 inside [0, 1], on [0, 1]",
              {}};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < count; ++i) {
        double centre = 0.1 + 0.8 * u(rng), width = std::pow(10.0, -1 - 2 * u(rng));
        std::vector<double> r(degree);
        for (double &x : r) x = centre + width * (u(rng) - 0.5);
        s.cases.push_back({FromRoots(r), 0, 1});
    }
    return s;
}

PolySet RandomSet(int degree, int count, uint64_t seed) {
    PolySet s{"random_d" + std::to_string(degree),
              "degree " + std::to_string(degree) + ", coefficients uniform in [-1, 1], on [-1, 1]",
              {}};
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < count; ++i) {
        std::vector<double> c(degree + 1);
        for (double &x : c) x = u(rng);
        s.cases.push_back({c, -1, 1});
    }
    return s;
}

// ---- Recorded sets ----

class Recorder : public SolveRecorder {
  public:
    void Record(std::span<const double> coef, double tMin, double tMax) override {
        cases.push_back({std::vector<double>(coef.begin(), coef.end()), tMin, tMax});
    }
    std::vector<PolyCase> cases;
};

// Keeps `count` cases spread evenly over the recording (deterministic).
std::vector<PolyCase> Thin(std::vector<PolyCase> all, int count) {
    if (int(all.size()) <= count) return all;
    std::vector<PolyCase> out;
    out.reserve(count);
    for (int i = 0; i < count; ++i) out.push_back(all[size_t(double(i) * all.size() / count)]);
    return out;
}

constexpr double kTorusR = 1, kTorusr = 0.25;

// Camera rays from a distance `dist` to random points of a ring torus's bounding box, as the torus
// shape conditions and solves them.
PolySet TorusCameraSet(const std::string &name, double dist, int count, uint64_t seed) {
    PolySet s{name,
              "ring torus R = 1, r = 0.25: rays from a camera " + std::to_string(int(dist)) +
                  " units away to random points of its box, as the shape solves them",
              {}};
    Torus torus(Transform(), nullptr, &GetRootSolver("auto"), kTorusR, kTorusr);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    Recorder rec;
    SolveRecorder *old = SetThreadSolveRecorder(&rec);
    while (int(rec.cases.size()) < count) {
        Vec3 dir(u(rng), 0.5 * u(rng), u(rng));
        if (Length(dir) < 1e-3) continue;
        Point3 o = Point3(0, 0, 0) + Normalize(dir) * dist;
        Point3 target(u(rng) * (kTorusR + kTorusr), u(rng) * kTorusr, u(rng) * (kTorusR + kTorusr));
        Ray r{o, Normalize(target - o)};
        (void)torus.Intersect(r, 0, std::numeric_limits<double>::infinity());
    }
    SetThreadSolveRecorder(old);
    s.cases = Thin(std::move(rec.cases), count);
    return s;
}

// Rays tangent to the torus at a random surface point, moved off it along the normal by
// ±10^U(-9,-3): half just miss (or cross twice very close), the silhouette cases.
PolySet TorusGrazingSet(const std::string &name, double dist, int count, uint64_t seed) {
    PolySet s{name,
              "ring torus: rays tangent to the surface offset by ±1e-9..1e-3 along the normal, "
              "camera " +
                  std::to_string(int(dist)) + " units away",
              {}};
    Torus torus(Transform(), nullptr, &GetRootSolver("auto"), kTorusR, kTorusr);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> g(0, 1);
    Recorder rec;
    SolveRecorder *old = SetThreadSolveRecorder(&rec);
    while (int(rec.cases.size()) < count) {
        double a = 2 * M_PI * u(rng), b = 2 * M_PI * u(rng);
        Vec3 n(std::cos(b) * std::cos(a), std::sin(b), std::cos(b) * std::sin(a));
        Point3 p(0, 0, 0);
        p = p + Vec3(std::cos(a), 0, std::sin(a)) * kTorusR + n * kTorusr;
        Vec3 w(g(rng), g(rng), g(rng));
        Vec3 d = w - n * Dot(w, n);
        if (Length(d) < 1e-3) continue;
        d = Normalize(d);
        double offset = std::pow(10.0, -9 + 6 * u(rng)) * (u(rng) < 0.5 ? -1 : 1);
        Point3 target = p + n * offset;
        Ray r{target - d * dist, d};
        (void)torus.Intersect(r, 0, std::numeric_limits<double>::infinity());
    }
    SetThreadSolveRecorder(old);
    s.cases = Thin(std::move(rec.cases), count);
    return s;
}

// Every polynomial a one-thread render of the scene solves (camera and shadow rays).
bool SceneSet(const std::string &path, const std::string &name, int size, int count, PolySet *s) {
    if (!std::filesystem::exists(path)) return false;
    SceneDesc scene = LoadNativeScene(path);
    RenderScene rs(scene, "auto", size, size);
    RenderOptions ro;
    ro.width = ro.height = size;
    ro.threads = 1;  // the recorder is per thread: render on this one
    ro.maxDepth = scene.settings.maxDepth;
    Recorder rec;
    SolveRecorder *old = SetThreadSolveRecorder(&rec);
    (void)rs.Render(ro);
    SetThreadSolveRecorder(old);
    s->name = name;
    s->description = "every polynomial solved while rendering " +
                     std::filesystem::path(path).filename().string() + " at " +
                     std::to_string(size) + "x" + std::to_string(size) +
                     " (camera and shadow rays)";
    s->cases = Thin(std::move(rec.cases), count);
    return !s->cases.empty();
}

// ---- Scoring ----

// eps * sum |c_i| |r|^i / |p'(r)|, p' in __float128; at least half an ulp of r, and at least
// eps / 1024 of the interval's magnitude T (a root at exactly 0 would otherwise have limit 0).
double ConditionLimit(const std::vector<double> &c, double r, double T) {
    Quad d = 0, p = c.back();
    double s = 0, ar = std::abs(r), pw = 1;
    for (int i = int(c.size()) - 2; i >= 0; --i) {
        d = d * Quad(r) + p;
        p = p * Quad(r) + c[i];
    }
    for (double ci : c) {
        s += std::abs(ci) * pw;
        pw *= ar;
    }
    const double eps = std::numeric_limits<double>::epsilon() / 2;
    double ad = std::abs(double(d));
    double lim = ad > 0 ? eps * s / ad : std::numeric_limits<double>::infinity();
    return std::max({lim, eps * ar, eps * T / 1024});
}

double Median(std::vector<double> v) {
    if (v.empty()) return 0;
    size_t m = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + m, v.end());
    return v[m];
}
double Max(const std::vector<double> &v) {
    return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

struct Reference {
    std::vector<std::vector<double>> roots, limits;
};

// The reference costs up to milliseconds per polynomial (degree 10): two threads share the set.
Reference ComputeReference(const PolySet &set) {
    const RootSolver &ref = GetRootSolver("reference");
    Reference out;
    out.roots.resize(set.cases.size());
    out.limits.resize(set.cases.size());
    auto work = [&](size_t begin, size_t step) {
        double buf[kMaxDegree + 1];
        for (size_t k = begin; k < set.cases.size(); k += step) {
            const PolyCase &c = set.cases[k];
            int n = ref.Roots(c.coef, c.tMin, c.tMax, buf);
            out.roots[k].assign(buf, buf + n);
            const double T = std::max(std::abs(c.tMin), std::abs(c.tMax));
            for (int i = 0; i < n; ++i) out.limits[k].push_back(ConditionLimit(c.coef, buf[i], T));
        }
    };
    std::thread helper(work, 1, 2);
    work(0, 2);
    helper.join();
    return out;
}

// This thread's CPU time: the machine is shared, and time spent descheduled is not the solver's.
double ThreadSeconds() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// ns per solve over the whole set, repeated until `budget` CPU seconds have passed (at least once).
template <class F>
double TimeSet(const PolySet &set, double budget, F &&solve) {
    volatile double sink = 0;
    double acc = 0;
    // Warm-up (caches, branch predictors).
    for (const PolyCase &c : set.cases) acc += solve(c);
    long reps = 0;
    const double t0 = ThreadSeconds();
    double elapsed = 0;
    do {
        for (const PolyCase &c : set.cases) acc += solve(c);
        ++reps;
        elapsed = ThreadSeconds() - t0;
    } while (elapsed < budget);
    sink = acc;
    (void)sink;
    return elapsed * 1e9 / (double(reps) * double(set.cases.size()));
}

SolverRow Score(const PolySet &set, const Reference &ref, const RootSolver &solver,
                double tolerance) {
    SolverRow row;
    row.tolerance = tolerance;
    row.set = set.name;
    row.solver = std::string(solver.Name());
    row.polys = int(set.cases.size());
    std::vector<double> err, rel, lim;
    std::vector<double> firstRel, firstLim, firstErr;
    double buf[kMaxDegree + 1];
    for (size_t k = 0; k < set.cases.size(); ++k) {
        const PolyCase &c = set.cases[k];
        const std::vector<double> &r = ref.roots[k];
        row.refRoots += int(r.size());
        int n = solver.Roots(c.coef, c.tMin, c.tMax, buf, tolerance);
        if (n != int(r.size())) {
            ++row.countMismatch;
            if (n < int(r.size()))
                row.lost += int(r.size()) - n;
            else
                row.extra += n - int(r.size());
        } else {
            for (int i = 0; i < n; ++i) {
                double e = std::abs(buf[i] - r[i]);
                err.push_back(e);
                rel.push_back(e / std::max(1.0, std::abs(r[i])));
                lim.push_back(e / ref.limits[k][i]);
            }
        }
        std::optional<double> f = solver.FirstRoot(c.coef, c.tMin, c.tMax, tolerance);
        if (bool(f) != !r.empty()) {
            ++row.firstMismatch;
        } else if (f) {
            double e = std::abs(*f - r[0]);
            firstErr.push_back(e);
            firstRel.push_back(e / std::max(1.0, std::abs(r[0])));
            firstLim.push_back(e / ref.limits[k][0]);
        }
    }
    row.maxErr = Max(err);
    row.medErr = Median(err);
    row.maxRel = Max(rel);
    row.medRel = Median(rel);
    row.maxLim = Max(lim);
    row.medLim = Median(lim);
    row.firstMaxRel = Max(firstRel);
    row.firstMaxLim = Max(firstLim);
    row.firstMaxErr = Max(firstErr);
    return row;
}

// RootSolver tolerances the bench sweeps; 0 (full precision) is the main table.
constexpr double kToleranceSweep[] = {0, 1e-12, 1e-9, 1e-6, 1e-4, 1e-2};

// Sets drawn in the sweep panel of the plot (one curve per solver and set; all are in the CSV).
bool SweepPlotted(const std::string &set) {
    return set == "scene_chmutov" || set == "torus_near" || set == "roots01_d10";
}

}  // namespace

bool ReadPolyFile(const std::string &path, PolySet *set, std::string *error) {
    std::ifstream in(path);
    if (!in) {
        *error = path + ": cannot open";
        return false;
    }
    set->name = "input:" + std::filesystem::path(path).filename().string();
    set->description = "polynomials from " + path;
    set->cases.clear();
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo) {
        size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream ss(line);
        std::vector<double> v;
        std::string tok;
        while (ss >> tok) {
            char *end = nullptr;
            double x = std::strtod(tok.c_str(), &end);
            if (end == tok.c_str() || *end != '\0') {
                *error = path + ":" + std::to_string(lineNo) + ": not a number: '" + tok + "'";
                return false;
            }
            v.push_back(x);
        }
        if (v.size() < 4) {
            *error = path + ":" + std::to_string(lineNo) +
                     ": expected tMin tMax c0 c1 ... cn with n >= 1 (got " +
                     std::to_string(v.size()) + " numbers)";
            return false;
        }
        if (v.size() - 2 > size_t(kMaxDegree + 1)) {
            *error = path + ":" + std::to_string(lineNo) + ": degree above " +
                     std::to_string(kMaxDegree);
            return false;
        }
        if (!(v[0] <= v[1])) {
            *error = path + ":" + std::to_string(lineNo) + ": tMin > tMax";
            return false;
        }
        set->cases.push_back({std::vector<double>(v.begin() + 2, v.end()), v[0], v[1]});
    }
    if (set->cases.empty()) {
        *error = path + ": no polynomials";
        return false;
    }
    return true;
}

std::vector<PolySet> MakeSolverSets(const SolverBenchOptions &o) {
    const int n = o.quick ? 200 : 2000;
    std::vector<PolySet> sets;
    // The reference needs milliseconds per polynomial above degree 6: half the count there.
    for (int d = 3; d <= 10; ++d) sets.push_back(RootsSet(d, d <= 6 ? n : n / 2, 100 + d));
    for (int d : {4, 6, 10}) sets.push_back(ClusterSet(d, n, 200 + d));
    for (int d : {5, 6, 10}) sets.push_back(RandomSet(d, n, 300 + d));
    sets.push_back(TorusCameraSet("torus_near", 5, n, 401));
    sets.push_back(TorusCameraSet("torus_far", 1000, n, 402));
    sets.push_back(TorusGrazingSet("torus_grazing", 5, n, 403));
    sets.push_back(TorusGrazingSet("torus_grazing_far", 1000, n, 404));
    struct SceneSpec {
        const char *file, *name;
    };
    for (SceneSpec sc :
         {SceneSpec{"kummer.yaml", "scene_kummer"}, SceneSpec{"barth_sextic.yaml", "scene_barth"},
          SceneSpec{"chmutov.yaml", "scene_chmutov"}}) {
        PolySet s;
        std::string path = (std::filesystem::path(o.scenesDir) / sc.file).string();
        if (SceneSet(path, sc.name, o.quick ? 40 : 120, n, &s))
            sets.push_back(std::move(s));
        else
            std::fprintf(stderr, "zeroset bench: %s not found, set %s skipped\n", path.c_str(),
                         sc.name);
    }
    if (!o.input.empty()) {
        PolySet s;
        std::string err;
        if (!ReadPolyFile(o.input, &s, &err)) throw std::runtime_error(err);
        sets.push_back(std::move(s));
    }
    return sets;
}

std::vector<SolverRow> RunSolverBench(const std::vector<PolySet> &sets,
                                      const SolverBenchOptions &o) {
    const double budget = o.quick ? 0.004 : 0.05;
    std::vector<const RootSolver *> solvers;
    for (std::string_view name : RootSolverNames())
        if (name != "reference") solvers.push_back(FindRootSolver(name));
    std::vector<SolverRow> rows;
    for (const PolySet &set : sets) {
        const double t0 = ThreadSeconds();
        Reference ref = ComputeReference(set);
        const double t1 = ThreadSeconds();
        // Full precision first (the main table), then the tolerance sweep (time against error).
        for (double tol : kToleranceSweep) {
            for (const RootSolver *s : solvers) {
                SolverRow row = Score(set, ref, *s, tol);
                double buf[kMaxDegree + 1];
                row.nsAll = TimeSet(set, budget, [&](const PolyCase &c) {
                    int k = s->Roots(c.coef, c.tMin, c.tMax, buf, tol);
                    return k > 0 ? buf[0] : 0.0;
                });
                row.nsFirst = TimeSet(set, budget, [&](const PolyCase &c) {
                    std::optional<double> f = s->FirstRoot(c.coef, c.tMin, c.tMax, tol);
                    return f ? *f : 0.0;
                });
                rows.push_back(row);
            }
        }
        std::fprintf(stderr,
                     "zeroset bench: %-18s %5zu polynomials, reference %.2f s, solvers %.2f s\n",
                     set.name.c_str(), set.cases.size(), t1 - t0, ThreadSeconds() - t1);
    }
    return rows;
}

std::string SolverTableMarkdown(const std::vector<SolverRow> &rows,
                                const std::vector<PolySet> &sets) {
    std::ostringstream o;
    o << "| set | solver | polys | roots | ns all | ns first | count≠ | lost | extra | first≠ | "
         "max err | med err | max rel | max err/lim | med err/lim | first max rel | first "
         "max/lim |\n";
    o << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SolverRow &r : rows) {
        if (r.tolerance != 0) continue;
        o << "| " << r.set << " | " << r.solver << " | " << r.polys << " | " << r.refRoots << " | "
          << StringPrintf("%.0f", r.nsAll) << " | " << StringPrintf("%.0f", r.nsFirst) << " | "
          << r.countMismatch << " | " << r.lost << " | " << r.extra << " | " << r.firstMismatch
          << " | " << StringPrintf("%.2g", r.maxErr) << " | " << StringPrintf("%.2g", r.medErr)
          << " | " << StringPrintf("%.2g", r.maxRel) << " | " << StringPrintf("%.3g", r.maxLim)
          << " | " << StringPrintf("%.3g", r.medLim) << " | " << StringPrintf("%.2g", r.firstMaxRel)
          << " | " << StringPrintf("%.3g", r.firstMaxLim) << " |\n";
    }
    o << "\nTolerance sweep (RootSolver's `tolerance`, the error in t a caller accepts): ns per "
         "solve and max absolute error against the reference, all roots and first root.\n\n";
    o << "| set | solver | tolerance | ns all | ns first | count≠ | first≠ | max err | first max "
         "err |\n";
    o << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SolverRow &r : rows) {
        o << "| " << r.set << " | " << r.solver << " | " << StringPrintf("%.0e", r.tolerance)
          << " | " << StringPrintf("%.0f", r.nsAll) << " | " << StringPrintf("%.0f", r.nsFirst)
          << " | " << r.countMismatch << " | " << r.firstMismatch << " | "
          << StringPrintf("%.2g", r.maxErr) << " | " << StringPrintf("%.2g", r.firstMaxErr)
          << " |\n";
    }
    o << "\nSets:\n\n";
    for (const PolySet &s : sets)
        o << "- `" << s.name << "` (" << s.cases.size() << "): " << s.description << "\n";
    return o.str();
}

std::string SolverCsv(const std::vector<SolverRow> &rows) {
    std::ostringstream o;
    o << "set,solver,tolerance,polys,ref_roots,ns_all,ns_first,count_mismatch,lost,extra,"
         "first_mismatch,max_err,med_err,max_rel,med_rel,max_err_over_limit,med_err_over_limit,"
         "first_max_rel,first_max_over_limit,first_max_err\n";
    for (const SolverRow &r : rows)
        o << r.set << "," << r.solver << "," << StringPrintf("%.0e", r.tolerance) << "," << r.polys
          << "," << r.refRoots << "," << StringPrintf("%.1f", r.nsAll) << ","
          << StringPrintf("%.1f", r.nsFirst) << "," << r.countMismatch << "," << r.lost << ","
          << r.extra << "," << r.firstMismatch << "," << StringPrintf("%.3e", r.maxErr) << ","
          << StringPrintf("%.3e", r.medErr) << "," << StringPrintf("%.3e", r.maxRel) << ","
          << StringPrintf("%.3e", r.medRel) << "," << StringPrintf("%.3e", r.maxLim) << ","
          << StringPrintf("%.3e", r.medLim) << "," << StringPrintf("%.3e", r.firstMaxRel) << ","
          << StringPrintf("%.3e", r.firstMaxLim) << "," << StringPrintf("%.3e", r.firstMaxErr)
          << "\n";
    return o.str();
}

std::string SolverSvg(const std::vector<SolverRow> &rows) {
    PlotPanel rel{"max relative error of all roots",
                  "ns per solve (all roots)",
                  "max |x - r| / max(1, |r|)",
                  1e-17,
                  {}};
    PlotPanel lim{"max error / conditioning limit",
                  "ns per solve (all roots)",
                  "max error / (eps Σ|c_i||r|^i / |p'(r)|)",
                  1e-3,
                  {}};
    PlotPanel sweep{"tolerance sweep: first root",
                    "ns per solve (first root)",
                    "max |x - r| (first root)",
                    1e-17,
                    {}};
    sweep.connect = true;
    for (const SolverRow &r : rows) {
        if (SweepPlotted(r.set)) {
            std::string name = r.solver + " " + r.set;
            auto it = std::find_if(sweep.series.begin(), sweep.series.end(),
                                   [&](const PlotSeries &s) { return s.name == name; });
            if (it == sweep.series.end()) {
                sweep.series.push_back({name, {}});
                it = sweep.series.end() - 1;
            }
            it->points.push_back(
                {r.nsFirst, r.firstMaxErr,
                 r.tolerance == 0 ? std::string("0") : StringPrintf("%.0e", r.tolerance)});
        }
        if (r.tolerance != 0) continue;
        auto add = [&](PlotPanel &p, double y) {
            auto it = std::find_if(p.series.begin(), p.series.end(),
                                   [&](const PlotSeries &s) { return s.name == r.solver; });
            if (it == p.series.end()) {
                p.series.push_back({r.solver, {}});
                it = p.series.end() - 1;
            }
            it->points.push_back({r.nsAll, y, r.set});
        };
        add(rel, r.maxRel);
        add(lim, r.maxLim);
    }
    return LogLogSvg({rel, lim, sweep});
}

}  // namespace zs::bench
