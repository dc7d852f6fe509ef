// How geometry outputs are stored in 16-bit PNGs, shared with the POV-Ray exporter's geometry modes
// so that both renderers' images can be compared channel by channel (REFERENCE.md §1):
//   depth:  v = min(distance / depthMax, 1)
//   normal: v = (asin(n_i) / (pi/2) + 1) / 2 per channel, i.e. n_i = sin((2v - 1) pi/2)
//   mask:   v = covered fraction
// EXR outputs hold the raw values instead (distance, normal components).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/math/vecmath.h"
#include "core/render/image_io.h"

namespace zs {

inline float EncodeDepth(double distance, double depthMax) {
    return float(std::clamp(distance / depthMax, 0.0, 1.0));
}
inline double DecodeNormalChannel(double v) { return std::sin((2 * v - 1) * (kPi / 2)); }
inline float EncodeNormalChannel(double n) {
    return float((std::asin(std::clamp(n, -1.0, 1.0)) / (kPi / 2) + 1) / 2);
}

// Whole-image versions; pixels with mask 0 stay 0 (the background).
Image EncodeDepthImage(const Image &depth, const Image &mask, double depthMax);
Image EncodeNormalImage(const Image &normal, const Image &mask);

}  // namespace zs
