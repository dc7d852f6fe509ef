#include "core/render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zs {

CompareStats CompareImages(const Image &a, const Image &b, float failThreshold,
                           float warnThreshold) {
    CompareStats s;
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        s.error = true;
        return s;
    }
    // OIIO's ImageBufAlgo::compare's numbers, computed here so that compare never loads the
    // image module (image_module.h): per sample the absolute difference in float, summed in
    // double for the mean and the RMS; the PSNR against the largest sample, at least 1; a pixel
    // warns or fails once, on its first channel over the threshold. Non-finite samples of the
    // same kind (both NaN, the same infinity) are equal; any other pair with one differs by
    // infinity. The module's compare is the reference the tests check this against
    // (tests/render/image_png_test.cpp).
    double total = 0, totalSquares = 0;
    float peak = 1;  // the PSNR's peak: the largest sample of either image, at least 1 (measured)
    const int nc = a.channels;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const float *pa = a.At(x, y), *pb = b.At(x, y);
            bool warned = false, failed = false;
            for (int c = 0; c < nc; ++c) {
                const float u = pa[c], v = pb[c];
                peak = std::max({peak, u, v});
                double d;  // in float, as OpenImageIO computes it (measured: the mean matches)
                if (std::isfinite(u) && std::isfinite(v))
                    d = std::abs(u - v);
                else if ((std::isnan(u) && std::isnan(v)) || u == v)
                    continue;
                else
                    d = std::numeric_limits<double>::infinity();
                total += d;
                totalSquares += d * d;
                if (d > s.maxError) {
                    s.maxError = d;
                    s.maxX = x;
                    s.maxY = y;
                    s.maxC = c;
                }
                if (!warned && d > warnThreshold) {
                    ++s.nWarn;
                    warned = true;
                }
                if (!failed && d > failThreshold) {
                    ++s.nFail;
                    failed = true;
                }
            }
        }
    const double n = double(a.width) * a.height * nc;
    s.meanError = n > 0 ? total / n : 0;
    s.rmsError = n > 0 ? std::sqrt(totalSquares / n) : 0;
    s.psnr = s.rmsError > 0 ? 20 * std::log10(peak / s.rmsError)
                            : std::numeric_limits<double>::infinity();
    return s;
}

Image DifferenceHeatMap(const Image &a, const Image &b, float saturate) {
    Image out(a.width, a.height, 3);
    int channels = std::min(a.channels, b.channels);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float d = 0;
            for (int c = 0; c < channels; ++c)
                d = std::max(d, std::abs(a.At(x, y)[c] - b.At(x, y)[c]));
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
            out.pixels[i * channels + c] =
                img.pixels[i * img.channels + std::min(c, img.channels - 1)];
    return out;
}

}  // namespace zs
