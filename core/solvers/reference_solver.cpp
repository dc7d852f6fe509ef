// "reference": the certified real roots of the given double polynomial (certified_roots.h), for
// arbitration and accuracy tables, not for rendering. The coefficients are taken as exact: the
// answer is the exact polynomial's distinct real roots in [tMin, tMax], each rounded once to the
// nearest double. It reports no "touch" (an extremum within the coefficients' rounding noise)
// unless the exact polynomial has a real root there. When the certified solve gives up (a resource
// cap) it reports no root and counts ThreadStats().referenceGaveUp, so that callers can tell
// "undecided" from "no root".
#include <algorithm>
#include <vector>

#include "core/math/stats.h"
#include "core/solvers/certified_roots.h"
#include "core/solvers/root_solver.h"

namespace zs {

namespace {

class ReferenceSolver final : public RootSolver {
  public:
    std::string_view Name() const override { return "reference"; }

    // Exact by construction: the tolerance is ignored.
    int Roots(std::span<const double> coef, double tMin, double tMax, std::span<double> roots,
              double /*tolerance*/) const override {
        Stats &stats = ThreadStats();
        ++stats.solverCalls[Id()];
        thread_local std::vector<double> found;
        if (CertifiedRoots(coef, tMin, tMax, found) == CertifiedStatus::kGaveUp) {
            ++stats.referenceGaveUp;
            return 0;
        }
        int k = std::min(int(found.size()), int(roots.size()));
        std::copy(found.begin(), found.begin() + k, roots.begin());
        return k;
    }
};

}  // namespace

namespace solver {
const RootSolver &ReferenceSolverInstance() {
    static const ReferenceSolver instance;
    return instance;
}
}  // namespace solver

}  // namespace zs
