// Real roots of univariate polynomials on an interval. coef[i] multiplies t^i.
//
// Every solver sits behind RootSolver, is registered by name, and is picked once per object at scene
// build time (never per ray). Contract shared by all implementations:
//  - Roots() writes the distinct real roots in [tMin, tMax] in ascending order and returns their count
//    (at most roots.size(); a double root is reported once). A root is real only if it is confirmed on
//    the original polynomial: a sign change across it, or |p| within the evaluation error bound
//    at a local extremum (a tangent ray touches the surface; it must neither vanish nor be invented).
//  - FirstRoot() returns the smallest such root; solvers override it to stop early.
//  - Leading coefficients that are zero (or negligible against the others) lower the degree.
//  - Nothing throws; NaN or infinite coefficients give no roots.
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
                      std::span<double> roots) const = 0;
    virtual std::optional<double> FirstRoot(std::span<const double> coef, double tMin,
                                            double tMax) const;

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
