// Per-thread render statistics. Hot code increments the calling thread's counters (no atomics); the
// renderer merges every worker's counters when its tiles are done.
#pragma once

#include <array>
#include <cstdint>

namespace zs {

inline constexpr int kMaxSolvers = 16;

struct Stats {
    uint64_t cameraRays = 0, shadowRays = 0, reflectionRays = 0, transmittedRays = 0;
    uint64_t hits = 0;
    uint64_t nanMisses = 0;  // a shape produced a NaN t or normal: counted, treated as a miss
    // Ray-isosurface tests whose interval subdivision stopped at Limits::isoDepth or isoPieces
    // undecided: a thin feature may be missing there.
    uint64_t isoLimitRays = 0;
    std::array<uint64_t, kMaxSolvers> solverCalls{};
    std::array<uint64_t, kMaxSolvers> solverIterations{};
    // The certified "reference" solver hit a resource cap and reported nothing (undecided).
    uint64_t referenceGaveUp = 0;

    void Merge(const Stats &o);
    Stats operator-(const Stats &o) const;  // counts since an earlier snapshot o
};

// This thread's counters.
Stats &ThreadStats();

}  // namespace zs
