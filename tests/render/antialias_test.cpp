// POV-Ray's antialiasing methods (core/render/antialias.h) on samplers whose answer is known, and
// in the renderer: the same image for any thread count and crop, and the single-pixel path.
#include "core/render/antialias.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "core/render/render.h"
#include "importers/native/native_importer.h"

namespace zs {
namespace {

AdaptiveAntialias Method(int method, double threshold = 0.3, int depth = 3) {
    AdaptiveAntialias a;
    a.method = method;
    a.threshold = threshold;
    a.depth = depth;
    return a;
}

// Grey `high` right of the vertical line x = edge (in pixel coordinates, whose centres are
// integers), black left of it; every sample is recorded.
struct Edge {
    explicit Edge(double e, double h = 1) : edge(e), high(h) {}
    double edge, high;
    std::vector<std::pair<double, double>> samples;
    AaSample operator()(double x, double y) {
        samples.push_back({x, y});
        const double v = x > edge ? high : 0;
        return {{v, v, v}, 0};
    }
};

// Method 1 on a vertical edge through the middle of column 5: columns 4 and 5 differ from their
// left neighbour or are differed from, so exactly the pixel right of the step (5) is supersampled
// by its own test and 4 by its right neighbour's; nothing else. A supersampled pixel is
// (centre + 3 x 3 grid) / 10, and the grid sits at -1/3, 0, 1/3 around the centre.
TEST(PovAntialiasing, Method1SupersamplesBothSidesOfAnEdge) {
    PovAntialiasing aa(Method(1), 1, false);
    Edge edge{4.5};  // between the centres of 4 and 5
    auto sample = [&](double x, double y) { return edge(x, y); };
    aa.Method1(0, 0, 10, 4, sample, sample);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 10; ++x) {
            EXPECT_EQ(aa.Supersampled(x, y), x == 4 || x == 5) << x << "," << y;
            const double v = aa.Result(x, y).c.r;
            // Column 4's grid reaches x = 4.333 (black); column 5's starts at 4.667 (white).
            EXPECT_DOUBLE_EQ(v, x < 5 ? 0.0 : 1.0) << x << "," << y;
        }
    // The row above and the column left (10 + 4), every pixel (40), two 3 x 3 grids per row.
    EXPECT_EQ(edge.samples.size(), 14u + 40u + 4u * 2u * 9u);

    // Through column 5 itself: its grid sees the step, so its value lies strictly between.
    PovAntialiasing aa2(Method(1), 1, false);
    Edge mid{5.1};
    auto sample2 = [&](double x, double y) { return mid(x, y); };
    aa2.Method1(0, 0, 10, 1, sample2, sample2);
    // Centre black (5 < 5.1), grid columns 4.667 and 5 black, 5.333 white: 3 of 10 white.
    EXPECT_DOUBLE_EQ(aa2.Result(5, 0).c.r, 0.3);
    EXPECT_TRUE(aa2.Supersampled(6, 0));  // by its own test: it differs from 5's centre
}

// The row above a block and the column left of it are traced for the test and never
// supersampled, even where they differ: POV-Ray's block edges.
TEST(PovAntialiasing, Method1NeverSupersamplesTheBlockFrame) {
    PovAntialiasing aa(Method(1), 1, false);
    Edge edge{31.5};  // the last column of the block to the left is black, 32 white
    auto sample = [&](double x, double y) { return edge(x, y); };
    aa.Method1(32, 0, 40, 2, sample, sample);
    // Column 32 is white like everything right of it and its left neighbour (31, the frame) is
    // black: 32 is supersampled, 31 never (no sample left of x = 31.5 is taken twice).
    EXPECT_TRUE(aa.Supersampled(32, 0));
    int left = 0;
    for (const auto &[x, y] : edge.samples) left += x < 31.5 ? 1 : 0;
    EXPECT_EQ(left, 2);  // the frame pixels (31, 0) and (31, 1), once each
}

// A threshold above any difference supersamples nothing; threshold 0 supersamples every pixel
// (POV-Ray's +A0.0: the test is >=).
TEST(PovAntialiasing, Method1Thresholds) {
    Edge e1{4.5, 0.001}, e2{4.5, 0.001};
    PovAntialiasing never(Method(1, 1.0), 1, false), always(Method(1, 0.0), 1, false);
    auto s1 = [&](double x, double y) { return e1(x, y); };
    auto s2 = [&](double x, double y) { return e2(x, y); };
    // A step of 0.001, 0.063 encoded: 0.19 summed over three channels, below 1.
    never.Method1(0, 0, 8, 2, s1, s1);
    always.Method1(0, 0, 8, 2, s2, s2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 8; ++x) {
            EXPECT_TRUE(always.Supersampled(x, y));
            EXPECT_EQ(never.Supersampled(x, y), false);
        }
    EXPECT_EQ(e1.samples.size(), 8u + 2u + 16u);
    EXPECT_EQ(e2.samples.size(), 8u + 2u + 16u + 16u * 9u);
}

// The comparison is made on colours encoded by the antialiasing gamma (after decoding the working
// gamma): a step from 0 to 0.002 per channel is 0.006 linear but 3 x 0.002^0.4 = 0.249 encoded.
TEST(PovAntialiasing, ColoursAreComparedGammaEncoded) {
    const AaSample black{{0, 0, 0}, 0}, dark{{0.002, 0.002, 0.002}, 0}, darker{{0.003, 0, 0}, 0};
    EXPECT_FALSE(PovAntialiasing(Method(1, 0.3), 1, false).Differ(black, dark));
    EXPECT_TRUE(PovAntialiasing(Method(1, 0.2), 1, false).Differ(black, dark));
    AdaptiveAntialias linear = Method(1, 0.2);
    linear.gamma = 1;
    EXPECT_FALSE(PovAntialiasing(linear, 1, false).Differ(black, dark));
    // A working gamma of 2.2 decodes first: 0.1^2.2 = 0.0063, encoded 0.132 per channel.
    const AaSample grey{{0.1, 0.1, 0.1}, 0};
    EXPECT_TRUE(PovAntialiasing(Method(1, 0.3), 2.2, false).Differ(black, grey));
    EXPECT_FALSE(PovAntialiasing(Method(1, 0.5), 2.2, false).Differ(black, grey));
    // With gamma handling off the computed value is compared as it is: 3 x 0.1^0.4 = 1.19.
    EXPECT_TRUE(PovAntialiasing(Method(1, 0.9), 2.2, true).Differ(black, grey));
    // The transmit channel counts, unencoded.
    EXPECT_TRUE(PovAntialiasing(Method(1, 0.3), 1, false).Differ(black, AaSample{{0, 0, 0}, 0.3}));
    EXPECT_FALSE(PovAntialiasing(Method(1, 0.3), 1, false).Differ(black, darker));
}

// Method 2 on a vertical edge: pixels away from it are the mean of their four corners (traced
// once per block); the pixel the edge crosses is subdivided depth - 1 times, its value the
// covered fraction to within the finest cell.
TEST(PovAntialiasing, Method2SubdividesWhereCornersDiffer) {
    PovAntialiasing aa(Method(2, 0.3, 3), 1, false);
    Edge edge{4.3};  // crosses pixel 4 (from 3.5 to 4.5) at 80% of its width
    auto sample = [&](double x, double y) { return edge(x, y); };
    aa.Method2(0, 0, 8, 1, sample);
    EXPECT_EQ(aa.Result(3, 0).c.r, 0);
    EXPECT_EQ(aa.Result(5, 0).c.r, 1);
    // Two levels of subdivision: columns of samples at 3.5, 3.75, 4, 4.25, 4.5 (the last two
    // levels' points), white only at 4.5; each quarter's mean of its corners.
    EXPECT_NEAR(aa.Result(4, 0).c.r, 0.125, 1e-12);
    // Corners: 9 x 2; the edge pixel's subdivision traces 5 new points, then 4 quarters of which
    // the two right ones subdivide again (5 new points each, shared edges once).
    std::set<std::pair<double, double>> unique(edge.samples.begin(), edge.samples.end());
    EXPECT_EQ(unique.size(), edge.samples.size());
    EXPECT_EQ(edge.samples.size(), 18u + 5u + 5u + 5u - 1u);
    // The single-pixel path gives the same value from its own corners.
    Edge again{4.3};
    auto sample2 = [&](double x, double y) { return again(x, y); };
    EXPECT_EQ(aa.Method2Pixel(4, 0, sample2).c.r, aa.Result(4, 0).c.r);
}

// Jitter moves the samples (deterministically, by at most jitter / depth / 2 in method 1) but
// not the pixel centres.
TEST(PovAntialiasing, JitterIsDeterministicAndBounded) {
    AdaptiveAntialias a = Method(1, 0.0, 3);
    a.jitter = 1;
    PovAntialiasing aa(a, 1, false), bb(a, 1, false);
    Edge e1{100}, e2{100};
    auto s1 = [&](double x, double y) { return e1(x, y); };
    auto s2 = [&](double x, double y) { return e2(x, y); };
    aa.Method1(0, 0, 3, 1, s1, s1);
    bb.Method1(0, 0, 3, 1, s2, s2);
    EXPECT_EQ(e1.samples, e2.samples);
    bool moved = false;
    for (const auto &[x, y] : e1.samples) {
        const double gx = std::round(x * 3) / 3, gy = std::round(y * 3) / 3;
        EXPECT_LE(std::abs(x - gx), 0.5 / 3 + 1e-12);
        EXPECT_LE(std::abs(y - gy), 0.5 / 3 + 1e-12);
        moved = moved || std::abs(x - gx) > 1e-9;
    }
    EXPECT_TRUE(moved);
}

const char *kScene = R"(zeroset: 1
camera: { location: [0, 1, -5], look_at: [0, 0, 0], angle: 40 }
lights: [ { position: [-4, 6, -5] } ]
objects:
  - torus: { major: 1, minor: 0.3 }
    material: { color: [0.8, 0.5, 0.2], phong: 0.5, reflection: 0.2 }
    transform: [ { rotate: [-50, 0, 0] } ]
  - plane: { normal: [0, 1, 0], distance: -1 }
    material:
      pigment: { pattern: checker, colors: [[1, 1, 1], [0.1, 0.1, 0.1]] }
)";

// In the renderer: the image is the same for any thread count and any crop (whose pixels are the
// full render's), the single-pixel path agrees with it, and the geometry outputs are the pixel
// centres' (the one-ray image's).
TEST(PovAntialiasing, RenderIsTheSameForThreadsAndCrops) {
    const SceneDesc scene = ParseNativeScene(kScene, "aa.yaml");
    RenderScene rs(scene, "auto", 80, 70);
    for (int method : {1, 2}) {
        RenderOptions o;
        o.width = 80;
        o.height = 70;
        o.geometry = true;
        o.adaptive = Method(method);
        o.threads = 1;
        const RenderResult one = rs.Render(o);
        o.threads = 3;
        const RenderResult three = rs.Render(o);
        EXPECT_EQ(one.beauty.pixels, three.beauty.pixels) << method;
        EXPECT_EQ(one.stats.cameraRays, three.stats.cameraRays) << method;
        RenderOptions plain = o;
        plain.adaptive = {};
        const RenderResult single = rs.Render(plain);
        EXPECT_EQ(one.mask.pixels, single.mask.pixels) << method;
        EXPECT_EQ(one.depth.pixels, single.depth.pixels) << method;
        EXPECT_GT(one.stats.cameraRays, single.stats.cameraRays) << method;
        // Supersampling happened, and changed pixels.
        EXPECT_NE(one.beauty.pixels, single.beauty.pixels) << method;

        o.crop = PixelWindow{30, 25, 61, 58};  // across block edges at 32
        const RenderResult crop = rs.Render(o);
        for (int y = 25; y < 58; ++y)
            for (int x = 30; x < 61; ++x)
                for (int k = 0; k < 3; ++k)
                    ASSERT_EQ(crop.beauty.At(x - 30, y - 25)[k], one.beauty.At(x, y)[k])
                        << method << ": " << x << "," << y;
        o.crop.reset();
        for (int y = 0; y < 70; y += 3)
            for (int x = 0; x < 80; x += 4) {
                const bool ss = method == 1 && one.supersampled[size_t(y) * 80 + x];
                const RGB c = rs.RenderPixel(x, y, o, ss);
                ASSERT_EQ(float(c.r), one.beauty.At(x, y)[0]) << method << ": " << x << "," << y;
                ASSERT_EQ(float(c.b), one.beauty.At(x, y)[2]) << method << ": " << x << "," << y;
            }
    }
}

}  // namespace
}  // namespace zs
