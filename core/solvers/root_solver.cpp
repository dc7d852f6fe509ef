// The solver registry: a function-local static table (no self-registering globals, which a static
// library's linker may drop), ids assigned in registration order.
#include "core/solvers/root_solver.h"

#include <array>
#include <cassert>

#include "core/solvers/solver_util.h"

namespace zs {

std::optional<double> RootSolver::FirstRoot(std::span<const double> coef, double tMin, double tMax,
                                            double tolerance) const {
    double roots[kMaxDegree + 1];
    if (Roots(coef, tMin, tMax, roots, tolerance) == 0) return std::nullopt;
    return roots[0];
}

class SolverRegistry {
  public:
    static const SolverRegistry &Get() {
        static const SolverRegistry registry;
        return registry;
    }
    std::span<const RootSolver *const> Solvers() const { return {solvers_.data(), count_}; }

  private:
    SolverRegistry() {
        Add(solver::AutoSolverInstance());
        Add(solver::ClosedFormSolverInstance());
        Add(solver::LaguerreSolverInstance());
        Add(solver::SturmSolverInstance());
        Add(solver::NewtonBisectionSolverInstance());
        Add(solver::ReferenceSolverInstance());
    }
    void Add(const RootSolver &s) {
        assert(count_ < solvers_.size());
        // The instances are ours: their id is set once, here, before any use.
        const_cast<RootSolver &>(s).id_ = int(count_);
        solvers_[count_++] = &s;
    }
    std::array<const RootSolver *, kMaxSolvers> solvers_{};
    size_t count_ = 0;
};

const RootSolver *FindRootSolver(std::string_view name) {
    for (const RootSolver *s : SolverRegistry::Get().Solvers())
        if (s->Name() == name) return s;
    return nullptr;
}

const RootSolver &GetRootSolver(std::string_view name) {
    const RootSolver *s = FindRootSolver(name);
    assert(s && "unknown root solver");
    return s ? *s : *FindRootSolver("auto");
}

std::vector<std::string_view> RootSolverNames() {
    std::vector<std::string_view> names;
    for (const RootSolver *s : SolverRegistry::Get().Solvers()) names.push_back(s->Name());
    return names;
}

}  // namespace zs
