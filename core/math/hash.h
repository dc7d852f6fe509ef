// Deterministic "random" bits for the renderer (area-light jitter, crand, antialiasing jitter):
// the same on every run and thread count.
#pragma once

#include <cstdint>

namespace zs {

// MurmurHash3's 64-bit finaliser without its last shift: the high bits depend on every input bit.
inline uint64_t MixRounds(uint64_t h) {
    h = (h ^ (h >> 33)) * 0xff51afd7ed558ccdull;
    return (h ^ (h >> 33)) * 0xc4ceb9fe1a85ec53ull;
}

// The whole finaliser: every output bit depends on every input bit.
inline uint64_t MixBits(uint64_t h) {
    h = MixRounds(h);
    return h ^ (h >> 33);
}

}  // namespace zs
