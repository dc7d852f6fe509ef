#include "core/render/aov.h"

namespace zs {

Image EncodeDepthImage(const Image &depth, const Image &mask, double depthMax) {
    Image out(depth.width, depth.height, 1);
    for (size_t i = 0; i < out.pixels.size(); ++i)
        out.pixels[i] = mask.pixels[i] > 0 ? EncodeDepth(depth.pixels[i], depthMax) : 0.f;
    return out;
}

Image EncodeNormalImage(const Image &normal, const Image &mask) {
    Image out(normal.width, normal.height, 3);
    for (size_t i = 0; i < mask.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c)
            out.pixels[i * 3 + c] =
                mask.pixels[i] > 0 ? EncodeNormalChannel(normal.pixels[i * 3 + c]) : 0.f;
    return out;
}

}  // namespace zs
