// The renderer: deterministic for any thread count, pixel-exact single-pixel path, shading
// formulas.
#include "core/render/render.h"

#include <gtest/gtest.h>

#include "core/render/aov.h"
#include "importers/native/native_importer.h"

namespace zs {
namespace {

const char *kScene = R"(zeroset: 1
camera: { location: [0, 1, -5], look_at: [0, 0, 0], angle: 40 }
lights: [ { position: [-4, 6, -5] } ]
objects:
  - torus: { major: 1, minor: 0.3 }
    material: { color: [0.8, 0.5, 0.2], phong: 0.5, specular: 0.3, reflection: 0.2 }
    transform: [ { rotate: [-50, 0, 0] } ]
  - plane: { normal: [0, 1, 0], distance: -1 }
    material: { color: [0.5, 0.5, 0.5], reflection: 0.3 }
)";

RenderResult RenderWith(int threads, int aa) {
    SceneDesc scene = ParseNativeScene(kScene, "render_test.yaml");
    RenderScene rs(scene, "auto", 64, 48);
    RenderOptions o;
    o.width = 64;
    o.height = 48;
    o.antialias = aa;
    o.threads = threads;
    o.geometry = true;
    return rs.Render(o);
}

TEST(Render, IdenticalForAnyThreadCount) {
    RenderResult one = RenderWith(1, 2), two = RenderWith(2, 2), five = RenderWith(5, 2);
    EXPECT_EQ(one.beauty.pixels, two.beauty.pixels);
    EXPECT_EQ(one.beauty.pixels, five.beauty.pixels);
    EXPECT_EQ(one.depth.pixels, two.depth.pixels);
    EXPECT_EQ(one.normal.pixels, two.normal.pixels);
    EXPECT_EQ(one.stats.cameraRays, two.stats.cameraRays);
    EXPECT_EQ(one.stats.cameraRays, 64u * 48 * 4);
}

TEST(Render, RenderPixelMatchesRender) {
    SceneDesc scene = ParseNativeScene(kScene, "render_test.yaml");
    RenderScene rs(scene, "auto", 64, 48);
    RenderOptions o;
    o.width = 64;
    o.height = 48;
    RenderResult full = rs.Render(o);
    for (int y = 0; y < 48; y += 7)
        for (int x = 0; x < 64; x += 5) {
            RGB c = rs.RenderPixel(x, y, o);
            const float *p = full.beauty.At(x, y);
            EXPECT_EQ(float(c.r), p[0]) << x << "," << y;
            EXPECT_EQ(float(c.g), p[1]) << x << "," << y;
            EXPECT_EQ(float(c.b), p[2]) << x << "," << y;
        }
}

// A sphere lit head-on: ambient + diffuse * cos, against the formula, at the image centre.
TEST(Render, DiffuseAndAmbientMatchPovRayFormula) {
    SceneDesc scene = ParseNativeScene(R"(zeroset: 1
camera: { location: [0, 0, -5], look_at: [0, 0, 0] }
lights: [ { position: [0, 0, -100], color: [0.5, 1, 1] } ]
ambient_light: [1, 1, 0.5]
objects:
  - sphere: { radius: 1 }
    material: { color: [1, 0.5, 0.25], ambient: 0.2, diffuse: 0.7, brilliance: 2 }
)",
                                       "diffuse.yaml");
    RenderScene rs(scene, "auto", 33, 33);
    RenderOptions o;
    o.width = o.height = 33;
    RGB c = rs.RenderPixel(16, 16, o);
    // At the centre n = l = -z exactly: cos = 1, so brilliance does not matter.
    EXPECT_NEAR(c.r, 1.0 * (0.2 * 1 + 0.7 * 0.5), 1e-12);
    EXPECT_NEAR(c.g, 0.5 * (0.2 * 1 + 0.7 * 1), 1e-12);
    EXPECT_NEAR(c.b, 0.25 * (0.2 * 0.5 + 0.7 * 1), 1e-12);
}

// A blob whose components have materials: the surface blends them by |field| (POV-Ray's
// per-component textures). Between two equal components it is half of each.
TEST(Render, BlobComponentTexturesBlendByField) {
    SceneDesc scene = ParseNativeScene(R"(zeroset: 1
camera: { location: [0, 0, -5], look_at: [0, 0, 0] }
lights: []
ambient_light: [1, 1, 1]
objects:
  - blob:
      threshold: 0.5
      components:
        - {point: [-0.6, 0, 0], radius: 1, strength: 1,
           material: {color: [1, 0, 0], ambient: 1, diffuse: 0}}
        - {point: [0.6, 0, 0], radius: 1, strength: 1,
           material: {color: [0, 0, 1], ambient: 1, diffuse: 0}}
    material: {color: [0, 1, 0]}
)",
                                       "blobtex.yaml");
    RenderScene rs(scene, "auto", 65, 33);
    RenderOptions o;
    o.width = 65;
    o.height = 33;
    const RGB mid = rs.RenderPixel(32, 16, o);
    EXPECT_NEAR(mid.r, 0.5, 1e-6);
    EXPECT_NEAR(mid.g, 0, 1e-12);
    EXPECT_NEAR(mid.b, 0.5, 1e-6);
    // Farther out on the left, beyond the right component's radius: red alone.
    const RenderResult full = rs.Render(o);
    int left = -1;
    for (int x = 0; x < 65 && left < 0; ++x)
        if (full.beauty.At(x, 16)[0] > 0.99f) left = x;
    ASSERT_GE(left, 0);
    EXPECT_NEAR(full.beauty.At(left, 16)[2], 0, 1e-6);
    EXPECT_GT(full.beauty.At(left + 8, 16)[2], 0.01f);  // towards the middle, blue joins
}

TEST(Render, GeometryOutputs) {
    RenderResult r = RenderWith(2, 1);
    int covered = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            if (r.mask.At(x, y)[0] == 0) continue;
            ++covered;
            EXPECT_GT(r.depth.At(x, y)[0], 0);
            const float *n = r.normal.At(x, y);
            EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1, 1e-5);
        }
    EXPECT_GT(covered, 0);
}

TEST(Aov, NormalEncodingRoundTrips) {
    for (double n = -1; n <= 1; n += 0.125)
        EXPECT_NEAR(DecodeNormalChannel(EncodeNormalChannel(n)), n, 1e-6);
    EXPECT_FLOAT_EQ(EncodeDepth(5, 10), 0.5f);
    EXPECT_FLOAT_EQ(EncodeDepth(50, 10), 1.f);
}

TEST(Render, EmptySceneRendersBackground) {
    SceneDesc scene;
    scene.background = {0.25, 0.5, 0.75};
    RenderScene rs(scene, "auto", 8, 8);
    RenderOptions o;
    o.width = o.height = 8;
    RenderResult r = rs.Render(o);
    for (int i = 0; i < 64; ++i) EXPECT_FLOAT_EQ(r.beauty.pixels[i * 3 + 1], 0.5f);
    EXPECT_EQ(r.stats.hits, 0u);
}

// A crop renders a window of the full-size camera: every output equals the full render's pixels.
TEST(Render, CropEqualsTheFullRendersPixels) {
    SceneDesc scene = ParseNativeScene(kScene, "render_test.yaml");
    RenderScene rs(scene, "auto", 64, 48);
    RenderOptions o;
    o.width = 64;
    o.height = 48;
    o.antialias = 2;
    o.geometry = true;
    o.transparent = true;
    RenderResult full = rs.Render(o);
    for (PixelWindow win : {PixelWindow{0, 0, 64, 48}, PixelWindow{5, 7, 41, 30},
                            PixelWindow{63, 47, 64, 48}, PixelWindow{17, 0, 18, 48}}) {
        o.crop = win;
        RenderResult part = rs.Render(o);
        ASSERT_EQ(part.beauty.width, win.Width());
        ASSERT_EQ(part.beauty.height, win.Height());
        for (const auto &[a, b] : {std::pair{&part.beauty, &full.beauty},
                                   {&part.depth, &full.depth},
                                   {&part.cameraDepth, &full.cameraDepth},
                                   {&part.normal, &full.normal},
                                   {&part.mask, &full.mask}})
            for (int y = 0; y < win.Height(); ++y)
                for (int x = 0; x < win.Width(); ++x)
                    for (int c = 0; c < a->channels; ++c)
                        ASSERT_EQ(a->At(x, y)[c], b->At(win.x0 + x, win.y0 + y)[c])
                            << win.x0 << "," << win.y0 << "," << win.x1 << "," << win.y1 << " at "
                            << x << "," << y << " channel " << c;
        EXPECT_EQ(part.stats.cameraRays, uint64_t(win.Width()) * win.Height() * 4);
    }
}

TEST(Render, CropMustBeANonEmptyWindowInsideTheImage) {
    EXPECT_EQ(ValidateCrop({0, 0, 64, 48}, 64, 48), "");
    EXPECT_EQ(ValidateCrop({10, 20, 11, 21}, 64, 48), "");
    EXPECT_NE(ValidateCrop({0, 0, 65, 48}, 64, 48).find("not inside the 64x48 image"),
              std::string::npos);
    EXPECT_NE(ValidateCrop({-1, 0, 10, 10}, 64, 48), "");
    EXPECT_NE(ValidateCrop({0, 0, 10, 49}, 64, 48), "");
    EXPECT_NE(ValidateCrop({10, 10, 10, 20}, 64, 48).find("empty"), std::string::npos);
    EXPECT_NE(ValidateCrop({10, 20, 30, 5}, 64, 48).find("empty"), std::string::npos);
}

// The sign of each hit's outward normal by its primitive's Inside() (compare's normal check): out
// of the torus, the plane and the difference's parts, the cut surface included (its primitive is
// the box, whose normal is its own); undecided for a miss and for a mesh, whose normals follow
// its winding.
TEST(Render, NormalOrientationByInside) {
    SceneDesc scene = ParseNativeScene(R"(zeroset: 1
camera: { location: [0, 1, -6], look_at: [0, 0, 0], angle: 50 }
objects:
  - difference:
      - sphere: { radius: 1 }
      - box: { corner1: [-2, -2, -2], corner2: [2, 2, -0.3] }
    transform: [ { translate: [-1.3, 0, 0] } ]
  - torus: { major: 0.7, minor: 0.25 }
    transform: [ { rotate: [-60, 0, 0] }, { translate: [1.3, 0, 0] } ]
  - plane: { normal: [0, 1, 0], distance: -1.2 }
  - mesh:  # wound inwards: the face normals point in
      vertices: [[-0.4, 1.0, -0.3], [0.4, 1.0, -0.3], [0, 1.6, -0.3], [0, 1.2, 0.3]]
      triangles: [[0, 1, 2], [0, 3, 1], [1, 3, 2], [2, 3, 0]]
)",
                                       "orientation.yaml");
    RenderScene rs(scene, "auto", 64, 48);
    const Camera &cam = rs.GetCamera();
    int out = 0, undecided = 0, into = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const Ray r = cam.GenerateRay(x + 0.5, y + 0.5);
            const int o = rs.NormalOrientation(r);
            if (!rs.FirstHit(r)) EXPECT_EQ(o, 0) << x << "," << y;
            (o > 0 ? out : o < 0 ? into : undecided) += 1;
        }
    EXPECT_EQ(into, 0);
    EXPECT_GT(out, 64 * 48 / 3);
    // The mesh and the sky are undecided.
    EXPECT_GT(undecided, 0);
}

}  // namespace
}  // namespace zs
