// POV-Ray 3.7's antialiasing, +A<threshold> +AM1/+AM2 +R<depth> +J<jitter>: which pixels get
// more samples and where the samples go, for any sampler. The behaviour is POV-Ray's (its
// render/tracetask.cpp, read for it and written anew here); the jitter is zeroset's own
// deterministic offsets, not POV-Ray's table, so jittered images differ from POV-Ray's in the
// supersampled pixels (compare runs both without jitter).
//
// Coordinates are POV-Ray's pixel coordinates: the sample at (x, y) is the ray through the
// centre of pixel (x, y), Camera::GenerateRay(x + 0.5, y + 0.5); y grows downward.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/math/hash.h"
#include "core/model/material.h"
#include "core/model/scene.h"

namespace zs {

// One sample: the colour as the renderer computes it (in the scene's working gamma) and
// POV-Ray's transmit channel, 1 - covered (0 unless the film is transparent).
struct AaSample {
    RGB c;
    double transmit = 0;
    AaSample &operator+=(const AaSample &o) {
        c += o.c;
        transmit += o.transmit;
        return *this;
    }
    AaSample operator*(double k) const { return {c * k, transmit * k}; }
};

class PovAntialiasing {
  public:
    // POV-Ray's render block (Render_Block_Size, 32): method 1's decisions run along a block's
    // rows and stop at its edges, so the block is the unit of work, laid from the image's
    // top-left corner.
    static constexpr int kBlockSize = 32;

    // gammaOff: the scene has no working gamma (POV-Ray's gamma handling switched off), so
    // colours are compared as computed; else they are decoded by workingGamma first.
    PovAntialiasing(const AdaptiveAntialias &aa, double workingGamma, bool gammaOff)
        : aa_(aa),
          threshold_(float(aa.threshold)),
          workingGamma_(gammaOff ? 1 : workingGamma),
          encode_(float(1 / aa.gamma)) {
        jitterScale_ = aa.method == 1 ? aa.jitter / aa.depth : aa.jitter / ((1 << aa.depth) + 1);
    }

    // Are two samples apart by the threshold? POV-Ray's test: the sum of |difference| of the
    // colours encoded by the antialiasing gamma (decoded from the working gamma first) and of
    // the transmit channels, in single precision as POV-Ray's colours are.
    bool Differ(const AaSample &a, const AaSample &b) const {
        auto e = [&](double v) {
            float f = std::max(float(v), 0.f);
            if (workingGamma_ != 1) f = std::pow(f, float(workingGamma_));
            return std::pow(f, encode_);
        };
        const double d = double(std::abs(e(a.c.r) - e(b.c.r))) +
                         double(std::abs(e(a.c.g) - e(b.c.g))) +
                         double(std::abs(e(a.c.b) - e(b.c.b))) +
                         double(std::abs(float(a.transmit) - float(b.transmit)));
        return d >= double(threshold_);
    }

    // Method 1 (+AM1) over one block (inside the image; at most kBlockSize on a side). Each
    // pixel is traced at its centre, in rows; a pixel whose colour is the threshold apart from
    // its left or its upper neighbour's is supersampled, and so is that neighbour if it has not
    // been yet. The row above the block and the column left of it are traced for the test and
    // never supersampled. A supersampled pixel is its centre sample plus a depth x depth grid
    // across it, jittered by jitter / depth, divided by depth^2 + 1.
    // centre(x, y) traces a pixel's centre (the caller may keep its geometry), sample(x, y) any
    // other sample; Result and Supersampled then give the block's pixels.
    template <class Centre, class Sample>
    void Method1(int x0, int y0, int x1, int y1, Centre &&centre, Sample &&sample) {
        Start(x0, y0, x1, y1);
        for (int x = x0; x < x1; ++x) {
            At(x, y0 - 1) = sample(double(x), double(y0 - 1));
            done_[Index(x, y0 - 1)] = 1;
        }
        for (int y = y0; y < y1; ++y) {
            At(x0 - 1, y) = sample(double(x0 - 1), double(y));
            done_[Index(x0 - 1, y)] = 1;
            for (int x = x0; x < x1; ++x) {
                AaSample &cur = At(x, y), &left = At(x - 1, y), &top = At(x, y - 1);
                cur = centre(x, y);
                const bool leftDiffers = Differ(left, cur), topDiffers = Differ(top, cur);
                if (leftDiffers && !done_[Index(x - 1, y)]) {
                    Supersample(x - 1, y, left, sample);
                    done_[Index(x - 1, y)] = 1;
                }
                if (topDiffers && !done_[Index(x, y - 1)]) {
                    Supersample(x, y - 1, top, sample);
                    done_[Index(x, y - 1)] = 1;
                }
                if (leftDiffers || topDiffers) {
                    Supersample(x, y, cur, sample);
                    done_[Index(x, y)] = 1;
                }
            }
        }
    }

    // Method 1's value of one pixel whose decision is known (arbitration re-shades single
    // pixels): its centre, or with supersampled its centre and grid.
    template <class Sample>
    AaSample Method1Pixel(int x, int y, bool supersampled, Sample &&sample) const {
        AaSample c = sample(double(x), double(y));
        if (supersampled) Supersample(x, y, c, sample);
        return c;
    }

    // Method 2 (+AM2) over one block: the pixels' corners are traced (unjittered); a pixel whose
    // four corners are all within the threshold of each other is their mean, else it is split
    // into four with the new edge midpoints and centre traced (jittered by jitter /
    // (2^depth + 1)), each quarter in turn, at most depth - 1 times.
    template <class Sample>
    void Method2(int x0, int y0, int x1, int y1, Sample &&sample) {
        Start(x0, y0, x1, y1);
        // The corners, (x - 0.5, y - 0.5) for x0 <= x <= x1, y0 <= y <= y1, in corners_.
        const int cw = x1 - x0 + 1;
        corners_.resize(size_t(cw) * size_t(y1 - y0 + 1));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                corners_[size_t(y - y0) * cw + size_t(x - x0)] = sample(x - 0.5, y - 0.5);
        auto corner = [&](int x, int y) { return corners_[size_t(y - y0) * cw + size_t(x - x0)]; };
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                At(x, y) = Method2Pixel(x, y, corner(x, y), corner(x + 1, y), corner(x, y + 1),
                                        corner(x + 1, y + 1), sample);
    }

    // Method 2's value of one pixel from its corners (upper left, upper right, lower left,
    // lower right): a pixel's value depends on nothing else.
    template <class Sample>
    AaSample Method2Pixel(int x, int y, const AaSample &ul, const AaSample &ur, const AaSample &ll,
                          const AaSample &lr, Sample &&sample) {
        const int side = (1 << aa_.depth) + 1, last = side - 1;
        sub_.resize(size_t(side) * side);
        subDone_.assign(size_t(side) * side, 0);
        auto set = [&](int bx, int by, const AaSample &s) {
            sub_[size_t(by) * side + bx] = s;
            subDone_[size_t(by) * side + bx] = 1;
        };
        set(0, 0, ul);
        set(last, 0, ur);
        set(0, last, ll);
        set(last, last, lr);
        return Subdivide(x, y, 0.5, 0, 0, last, aa_.depth - 1, side, sample);
    }

    template <class Sample>
    AaSample Method2Pixel(int x, int y, Sample &&sample) {
        return Method2Pixel(x, y, sample(x - 0.5, y - 0.5), sample(x + 0.5, y - 0.5),
                            sample(x - 0.5, y + 0.5), sample(x + 0.5, y + 0.5), sample);
    }

    // The block's pixels after Method1 or Method2.
    const AaSample &Result(int x, int y) const { return colors_[Index(x, y)]; }
    bool Supersampled(int x, int y) const { return done_[Index(x, y)] != 0; }

  private:
    // The block's pixels, with the row above and the column to the left of it.
    void Start(int x0, int y0, int x1, int y1) {
        x0_ = x0;
        y0_ = y0;
        stride_ = x1 - x0 + 1;
        const size_t n = size_t(stride_) * size_t(y1 - y0 + 1);
        colors_.assign(n, AaSample{});
        done_.assign(n, 0);
    }
    size_t Index(int x, int y) const { return size_t(y - y0_ + 1) * stride_ + size_t(x - x0_ + 1); }
    AaSample &At(int x, int y) { return colors_[Index(x, y)]; }

    // A deterministic offset in [-0.5, 0.5)^2 for the sample at (x, y): bits of the position
    // mixed (core/math/hash.h; the same on every run and thread count).
    static void Jitter(double x, double y, double &rx, double &ry) {
        uint64_t bx, by;
        std::memcpy(&bx, &x, 8);
        std::memcpy(&by, &y, 8);
        const uint64_t h = MixBits(bx ^ MixBits(by + 0x9E3779B97F4A7C15ull));
        rx = double(h >> 40) * 0x1.0p-24 - 0.5;
        ry = double((h >> 16) & 0xffffff) * 0x1.0p-24 - 0.5;
    }

    template <class Sample>
    AaSample Jittered(double x, double y, Sample &&sample) const {
        if (jitterScale_ > 0) {
            double rx, ry;
            Jitter(x, y, rx, ry);
            return sample(x + rx * jitterScale_, y + ry * jitterScale_);
        }
        return sample(x, y);
    }

    template <class Sample>
    void Supersample(int x, int y, AaSample &c, Sample &&sample) const {
        const int n = aa_.depth;
        const double step = 1.0 / n, range = 0.5 - step / 2;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                c += Jittered(x - range + i * step, y - range + j * step, sample);
        c = c * (1.0 / (n * n + 1));
    }

    // POV-Ray's SubdivideOnePixel: the square of side 2d around (x, y), whose corners are at
    // (bx, by) and (bx + step, by + step) in the pixel's sample grid.
    template <class Sample>
    AaSample Subdivide(double x, double y, double d, int bx, int by, int step, int level, int side,
                       Sample &&sample) {
        auto get = [&](int i, int j) { return sub_[size_t(j) * side + i]; };
        const AaSample c00 = get(bx, by), c01 = get(bx, by + step), c10 = get(bx + step, by),
                       c11 = get(bx + step, by + step);
        if (level > 0 && (Differ(c00, c01) || Differ(c00, c10) || Differ(c00, c11) ||
                          Differ(c01, c10) || Differ(c01, c11) || Differ(c10, c11))) {
            const int h = step / 2;
            auto fill = [&](int i, int j, double sx, double sy) {
                const size_t k = size_t(j) * side + i;
                if (subDone_[k]) return;
                sub_[k] = Jittered(sx, sy, sample);
                subDone_[k] = 1;
            };
            fill(bx, by + h, x - d, y);
            fill(bx + h, by, x, y - d);
            fill(bx + step, by + h, x + d, y);
            fill(bx + h, by + step, x, y + d);
            fill(bx + h, by + h, x, y);
            const double d2 = d / 2;
            AaSample r = Subdivide(x - d2, y - d2, d2, bx, by, h, level - 1, side, sample);
            r += Subdivide(x - d2, y + d2, d2, bx, by + h, h, level - 1, side, sample);
            r += Subdivide(x + d2, y - d2, d2, bx + h, by, h, level - 1, side, sample);
            r += Subdivide(x + d2, y + d2, d2, bx + h, by + h, h, level - 1, side, sample);
            return r * 0.25;
        }
        AaSample r = c00;
        r += c01;
        r += c10;
        r += c11;
        return r * 0.25;
    }

    AdaptiveAntialias aa_;
    float threshold_;
    double workingGamma_;
    float encode_;
    double jitterScale_ = 0;
    int x0_ = 0, y0_ = 0, stride_ = 0;
    std::vector<AaSample> colors_, corners_, sub_;
    std::vector<uint8_t> done_, subDone_;
};

}  // namespace zs
