// The sRGB transfer curve (IEC 61966-2-1), both ways: what PNG writers encode with, what sRGB
// colours and images decode by. One definition, so every writer rounds alike.
#pragma once

#include <algorithm>
#include <cmath>

namespace zs {

// Linear light in [0, 1] (clamped) to its sRGB encoding, in single precision as the image
// writers compute it.
inline float LinearToSrgb(float v) {
    v = std::clamp(v, 0.f, 1.f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

// An sRGB-encoded value to linear light.
inline double SrgbToLinear(double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

}  // namespace zs
