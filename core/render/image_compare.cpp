#include "core/render/image_compare.h"

#include <algorithm>
#include <cmath>

#include "core/render/image_module.h"

namespace zs {

CompareStats CompareImages(const Image &a, const Image &b, float failThreshold, float warnThreshold) {
    CompareStats s;
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        s.error = true;
        return s;
    }
    return ImageModule().compareImages(a, b, failThreshold, warnThreshold);
}

Image DifferenceHeatMap(const Image &a, const Image &b, float saturate) {
    Image out(a.width, a.height, 3);
    int channels = std::min(a.channels, b.channels);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float d = 0;
            for (int c = 0; c < channels; ++c) d = std::max(d, std::abs(a.At(x, y)[c] - b.At(x, y)[c]));
            float v = std::clamp(d / saturate, 0.f, 1.f);
            float *p = out.At(x, y);
            p[0] = std::clamp(3 * v, 0.f, 1.f);
            p[1] = std::clamp(3 * v - 1, 0.f, 1.f);
            p[2] = std::clamp(3 * v - 2, 0.f, 1.f);
        }
    return out;
}

Image TakeChannels(const Image &img, int channels) {
    Image out(img.width, img.height, channels);
    for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
        for (int c = 0; c < channels; ++c)
            out.pixels[i * channels + c] = img.pixels[i * img.channels + std::min(c, img.channels - 1)];
    return out;
}

}  // namespace zs
