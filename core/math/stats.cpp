#include "core/math/stats.h"

namespace zs {

void Stats::Merge(const Stats &o) {
    cameraRays += o.cameraRays;
    shadowRays += o.shadowRays;
    reflectionRays += o.reflectionRays;
    hits += o.hits;
    nanMisses += o.nanMisses;
    for (int i = 0; i < kMaxSolvers; ++i) {
        solverCalls[i] += o.solverCalls[i];
        solverIterations[i] += o.solverIterations[i];
    }
}

Stats &ThreadStats() {
    thread_local Stats stats;
    return stats;
}

}  // namespace zs
