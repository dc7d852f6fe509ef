// Real roots of univariate polynomials on an interval. coef[i] multiplies t^i.
//
// Every solver sits behind RootSolver, is registered by name, and is picked once per object at
// scene build time (never per ray). Contract shared by all implementations:
//  - Roots() writes the distinct real roots in [tMin, tMax] in ascending order and returns
//    their count (at most roots.size(); a double root is reported once). A root is real only if
//    it is confirmed on the original polynomial: a sign change across it, or |p| within the
//    evaluation error bound at a local extremum (a tangent ray touches the surface; it must
//    neither vanish nor be invented). tMin or tMax is reported only if p vanishes there within
//    its evaluation bound (a root within a few ulps) AND crosses or touches zero there
//    (solver_util.h, EndIsRoot): an end where p is merely small against its rounding noise is no
//    root.
//  - "reference" is the truth (certified_roots.h): the exact real roots of the double coefficients
//    taken as exact rationals, each rounded once to the nearest double (a root that rounds to an
//    end counts), proven by exact arithmetic. It reports no touches: where a tangent ray's exact
//    polynomial has a complex pair it reports nothing, where it has two close roots both. The other
//    solvers may report such a near-double root as one touch, within their evaluation bound. When
//    it gives up (a resource cap) it reports nothing and counts ThreadStats().referenceGaveUp.
//  - FirstRoot() returns the smallest such root; solvers override it to stop early.
//  - Leading coefficients that are zero (or negligible against the others) lower the degree.
//  - Nothing throws; NaN or infinite coefficients give no roots.
//  - `tolerance` is the absolute error in t the caller accepts on each root (Yuksel's xError,
//    POV-Ray's isosurface `accuracy`). 0, the default, is full double precision: each root within
//    a few conditioning limits. With tolerance > 0 refinement stops once a root's bracket or its
//    last Newton step is below the tolerance, so each root is within about `tolerance` (plus the
//    conditioning limit). It never changes which roots are found: isolation and confirmation stay
//    exact. Solvers without an iterative refinement ("reference") ignore it.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace zs {

class RootSolver {
  public:
    virtual ~RootSolver() = default;
    virtual std::string_view Name() const = 0;
    // Index in the registry: used for per-solver statistics (ThreadStats().solverCalls[Id()]).
    int Id() const { return id_; }

    virtual int Roots(std::span<const double> coef, double tMin, double tMax,
                      std::span<double> roots, double tolerance = kFullPrecision) const = 0;
    virtual std::optional<double> FirstRoot(std::span<const double> coef, double tMin, double tMax,
                                            double tolerance = kFullPrecision) const;

    // The default tolerance: full double precision.
    static constexpr double kFullPrecision = 0;

  private:
    friend class SolverRegistry;
    int id_ = 0;
};

// "auto" (the default), "closed-form", "laguerre", "sturm", "newton-bisection", ...
// Returns nullptr for an unknown name.
const RootSolver *FindRootSolver(std::string_view name);
// As FindRootSolver, but an unknown name is a programming error (asserts, falls back to auto).
const RootSolver &GetRootSolver(std::string_view name);
// Names of every registered solver, in registration order.
std::vector<std::string_view> RootSolverNames();

}  // namespace zs
