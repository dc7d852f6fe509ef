// How geometry outputs are stored in 16-bit PNGs, shared with the POV-Ray exporter's geometry modes
// so that both renderers' images can be compared channel by channel (docs/commands.md, `--aov`):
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

// Depth as POV-Ray renders it for `zeroset compare`: three fogs of distances D_j, one per channel
// (fog j has colour e_j), over black surfaces, so channel j = 1 − exp(−d / D_j), with d the
// distance along the camera ray from its origin (POV-Ray's fog depth: the camera location for a
// perspective camera, the ray's point on the image plane for an orthographic one). Fog depends on
// the ray's depth only, whatever textures and transforms the scene has, so the same encoding works
// for an exported scene and for a user's original .pov with its textures replaced. Read back from a
// 16-bit image, a channel resolves d to a step of D_j exp(d / D_j) / 65535: e·2^-16 ≈ 4.2e-5 of d
// at d = D_j, and below 1e-4 of d from 0.07 D to 8 D for D_j = D / 2.5, D, 2.5 D.
struct DepthFog {
    double distance[3] = {0.4, 1, 2.5};
    // The three fogs for depths around d.
    static DepthFog Around(double d) { return {{d / 2.5, d, d * 2.5}}; }
};
inline float EncodeFogChannel(double distance, double fogDistance) {
    return float(1 - std::exp(-distance / fogDistance));
}
// The distance a pixel's three channels (16-bit values) encode, from the channel with the
// smallest step there; *step gets that step (infinite if every channel is saturated, as for a
// miss, and then the distance is infinite too).
inline double DecodeFogDepth(const float *rgb, const DepthFog &fog, double *step) {
    constexpr double kStep = 1.0 / 65535;
    double best = INFINITY, bestStep = INFINITY;
    for (int j = 0; j < 3; ++j) {
        const double v = rgb[j];
        if (!(v < 1 - kStep)) continue;  // saturated: no resolution left
        const double d = -fog.distance[j] * std::log1p(-std::max(v, 0.0));
        const double s = fog.distance[j] * std::exp(d / fog.distance[j]) * kStep;
        if (s < bestStep) best = d, bestStep = s;
    }
    *step = bestStep;
    return best;
}

// Whole-image versions; pixels with mask 0 stay 0 (the background).
Image EncodeDepthImage(const Image &depth, const Image &mask, double depthMax);
Image EncodeNormalImage(const Image &normal, const Image &mask);

}  // namespace zs
