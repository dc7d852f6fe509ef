#include "core/math/stats.h"

namespace zs {

void Stats::Merge(const Stats &o) {
    cameraRays += o.cameraRays;
    shadowRays += o.shadowRays;
    reflectionRays += o.reflectionRays;
    transmittedRays += o.transmittedRays;
    hits += o.hits;
    nanMisses += o.nanMisses;
    isoLimitRays += o.isoLimitRays;
    referenceGaveUp += o.referenceGaveUp;
    for (int i = 0; i < kMaxSolvers; ++i) {
        solverCalls[i] += o.solverCalls[i];
        solverIterations[i] += o.solverIterations[i];
    }
}

Stats Stats::operator-(const Stats &o) const {
    Stats d = *this;
    d.cameraRays -= o.cameraRays;
    d.shadowRays -= o.shadowRays;
    d.reflectionRays -= o.reflectionRays;
    d.transmittedRays -= o.transmittedRays;
    d.hits -= o.hits;
    d.nanMisses -= o.nanMisses;
    d.isoLimitRays -= o.isoLimitRays;
    d.referenceGaveUp -= o.referenceGaveUp;
    for (int i = 0; i < kMaxSolvers; ++i) {
        d.solverCalls[i] -= o.solverCalls[i];
        d.solverIterations[i] -= o.solverIterations[i];
    }
    return d;
}

Stats &ThreadStats() {
    thread_local Stats stats;
    return stats;
}

}  // namespace zs
