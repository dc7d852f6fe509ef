// Blender's multilayer EXR: channel names as Blender reads them, planar depth, normals in Blender's
// axes, alpha as coverage; read back with OIIO.
#include "core/render/blender_exr.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "importers/native/native_importer.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

// A unit sphere 5 units in front of the camera; 33 x 33, so the centre pixel's ray is the axis.
const char *kPerspective = R"(zeroset: 1
camera: { location: [0, 0, -5], look_at: [0, 0, 0], angle: 40 }
background: [0.2, 0.3, 0.4]
lights: [ { position: [-4, 6, -5] } ]
objects:
  - sphere: { radius: 1 }
)";
const char *kOrthographic = R"(zeroset: 1
camera: { type: orthographic, location: [0, 0, -5], look_at: [0, 0, 0], angle: 40 }
background: [0.2, 0.3, 0.4]
lights: [ { position: [-4, 6, -5] } ]
objects:
  - sphere: { radius: 1 }
)";

constexpr int kSize = 33, kC = 16;

RenderResult RenderIt(const RenderScene &rs, bool transparent, int aa = 1) {
    RenderOptions o;
    o.width = o.height = kSize;
    o.geometry = true;
    o.transparent = transparent;
    o.antialias = aa;
    return rs.Render(o);
}

// Channel name -> values, read with OIIO as Blender's loader would see them.
std::map<std::string, std::vector<float>> ReadChannels(const std::string &path, int *w, int *h) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << OIIO::geterror();
    std::map<std::string, std::vector<float>> out;
    if (!in) return out;
    const OIIO::ImageSpec &spec = in->spec();
    *w = spec.width;
    *h = spec.height;
    std::vector<float> all(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()));
    for (int c = 0; c < spec.nchannels; ++c) {
        EXPECT_EQ(spec.channelformat(c), OIIO::TypeDesc::FLOAT) << spec.channelnames[c];
        std::vector<float> &v = out[spec.channelnames[c]];
        for (size_t p = 0; p < size_t(spec.width) * spec.height; ++p)
            v.push_back(all[p * spec.nchannels + c]);
    }
    return out;
}

TEST(BlenderExr, PassesOfASphereInFront) {
    SceneDesc scene = ParseNativeScene(kPerspective, "blender_exr.yaml");
    RenderScene rs(scene, "auto", kSize, kSize);
    BlenderPasses p = MakeBlenderPasses(RenderIt(rs, true));
    // Centre: the hit at z = -1 is 4 units along the view axis; the normal faces the camera,
    // native (0, 0, -1), Blender (0, -1, 0).
    EXPECT_NEAR(p.depth.At(kC, kC)[0], 4.0, 1e-6);
    EXPECT_NEAR(p.normal.At(kC, kC)[0], 0.0, 1e-6);
    EXPECT_NEAR(p.normal.At(kC, kC)[1], -1.0, 1e-6);
    EXPECT_NEAR(p.normal.At(kC, kC)[2], 0.0, 1e-6);
    EXPECT_EQ(p.combined.At(kC, kC)[3], 1.f);
    // Off-centre hit: planar depth is along the axis, not along the ray.
    const Camera &cam = rs.GetCamera();
    Ray r = cam.GenerateRay(kC + 0.5, 10 + 0.5);
    std::optional<SurfaceInteraction> si = rs.FirstHit(r);
    ASSERT_TRUE(si);
    EXPECT_NEAR(p.depth.At(kC, 10)[0], si->p.z + 5, 1e-5);
    EXPECT_LT(p.depth.At(kC, 10)[0], Distance(si->p, cam.Location()) - 1e-3);
    // Upper half of the sphere: the normal points up, Blender's +z.
    EXPECT_GT(p.normal.At(kC, 10)[2], 0.1);
    EXPECT_NEAR(p.normal.At(kC, 10)[1], Normalize(si->n).z, 1e-5);
    // Corner: nothing hit.
    EXPECT_EQ(p.depth.At(0, 0)[0], kBlenderNoHitDepth);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(p.normal.At(0, 0)[k], 0.f);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(p.combined.At(0, 0)[k], 0.f) << k;

    // Opaque film: the background shows and alpha is 1 everywhere.
    BlenderPasses opaque = MakeBlenderPasses(RenderIt(rs, false));
    EXPECT_FLOAT_EQ(opaque.combined.At(0, 0)[0], 0.2f);
    EXPECT_FLOAT_EQ(opaque.combined.At(0, 0)[2], 0.4f);
    EXPECT_EQ(opaque.combined.At(0, 0)[3], 1.f);
    EXPECT_EQ(opaque.combined.At(kC, kC)[0], p.combined.At(kC, kC)[0]);
}

TEST(BlenderExr, EdgePixelsArePremultipliedCoverage) {
    SceneDesc scene = ParseNativeScene(kPerspective, "blender_exr.yaml");
    RenderScene rs(scene, "auto", kSize, kSize);
    RenderResult r = RenderIt(rs, true, 4);
    int partial = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const float *b = r.beauty.At(x, y);
            EXPECT_EQ(b[3], r.mask.At(x, y)[0]);
            if (b[3] > 0 && b[3] < 1) ++partial;
            if (b[3] == 0) {
                EXPECT_EQ(b[0] + b[1] + b[2], 0.f);
            }
        }
    EXPECT_GT(partial, 10);
}

TEST(BlenderExr, OrthographicDepthIsAlongTheRay) {
    SceneDesc scene = ParseNativeScene(kOrthographic, "blender_exr_ortho.yaml");
    RenderScene rs(scene, "auto", kSize, kSize);
    BlenderPasses p = MakeBlenderPasses(RenderIt(rs, false));
    EXPECT_NEAR(p.depth.At(kC, kC)[0], 4.0, 1e-6);
    Ray r = rs.GetCamera().GenerateRay(kC + 0.5, 12 + 0.5);
    std::optional<SurfaceInteraction> si = rs.FirstHit(r);
    ASSERT_TRUE(si);
    EXPECT_NEAR(p.depth.At(kC, 12)[0], Distance(si->p, r.o), 1e-5);
    EXPECT_GT(p.depth.At(kC, 12)[0], 4.0 + 1e-3);
}

TEST(BlenderExr, WritesBlenderChannelNames) {
    fs::path d = TestOutputDir("blender_exr");
    std::string path = (d / "sphere.exr").string();
    fs::remove(path);
    SceneDesc scene = ParseNativeScene(kPerspective, "blender_exr.yaml");
    RenderScene rs(scene, "auto", kSize, kSize);
    BlenderPasses p = MakeBlenderPasses(RenderIt(rs, true));
    ASSERT_EQ(WriteBlenderExr(path, p, "My Layer.001"), "");

    int w = 0, h = 0;
    auto ch = ReadChannels(path, &w, &h);
    EXPECT_EQ(w, kSize);
    EXPECT_EQ(h, kSize);
    std::vector<std::string> names;
    for (const auto &[name, values] : ch) names.push_back(name);
    std::vector<std::string> expected = {"My Layer.001.Combined.A", "My Layer.001.Combined.B",
                                         "My Layer.001.Combined.G", "My Layer.001.Combined.R",
                                         "My Layer.001.Depth.Z",    "My Layer.001.Normal.X",
                                         "My Layer.001.Normal.Y",   "My Layer.001.Normal.Z"};
    EXPECT_EQ(names, expected);
    const size_t centre = size_t(kC) * kSize + kC;
    EXPECT_NEAR(ch["My Layer.001.Depth.Z"][centre], 4.0, 1e-6);
    EXPECT_EQ(ch["My Layer.001.Depth.Z"][0], kBlenderNoHitDepth);
    EXPECT_NEAR(ch["My Layer.001.Normal.Y"][centre], -1.0, 1e-6);
    EXPECT_EQ(ch["My Layer.001.Combined.A"][centre], 1.f);
    EXPECT_EQ(ch["My Layer.001.Combined.A"][0], 0.f);
    EXPECT_EQ(ch["My Layer.001.Combined.R"][centre], p.combined.At(kC, kC)[0]);
    // Rows are top-down: the sphere's top lit by a light above is brighter than its bottom.
    EXPECT_GT(ch["My Layer.001.Combined.G"][size_t(10) * kSize + kC],
              ch["My Layer.001.Combined.G"][size_t(22) * kSize + kC]);

    EXPECT_NE(WriteBlenderExr((d / "sphere.png").string(), p), "");
    EXPECT_FALSE(fs::exists(d / "sphere.png"));
    EXPECT_NE(WriteBlenderExr(path, p, ""), "");
}

TEST(BlenderExr, ReadsBackWhatItWrites) {
    fs::path d = TestOutputDir("blender_exr");
    std::string path = (d / "roundtrip.exr").string();
    SceneDesc scene = ParseNativeScene(kPerspective, "blender_exr.yaml");
    RenderScene rs(scene, "auto", kSize, kSize);
    BlenderPasses p = MakeBlenderPasses(RenderIt(rs, true));
    ASSERT_EQ(WriteBlenderExr(path, p, "View Layer.001"), "");
    for (const char *layer : {"View Layer.001", ""}) {  // named, and found by its Combined.A
        BlenderPasses q;
        ASSERT_EQ(ReadBlenderExr(path, &q, layer), "") << layer;
        EXPECT_EQ(q.combined.pixels, p.combined.pixels);
        EXPECT_EQ(q.depth.pixels, p.depth.pixels);
        EXPECT_EQ(q.normal.pixels, p.normal.pixels);
        EXPECT_EQ(q.normal.channels, 3);
    }
    BlenderPasses q;
    EXPECT_NE(ReadBlenderExr(path, &q, "ViewLayer"), "");  // no such layer
    // Without a Normal pass (Workbench writes none) the normal image is empty, not an error.
    std::string noNormal = (d / "no-normal.exr").string();
    const std::string pre = "ViewLayer.";
    ASSERT_EQ(WriteLayeredExr(noNormal, {{pre + "Combined.R", &p.combined, 0},
                                         {pre + "Combined.G", &p.combined, 1},
                                         {pre + "Combined.B", &p.combined, 2},
                                         {pre + "Combined.A", &p.combined, 3},
                                         {pre + "Depth.Z", &p.depth, 0}}),
              "");
    ASSERT_EQ(ReadBlenderExr(noNormal, &q), "");
    EXPECT_EQ(q.normal.width, 0);
    EXPECT_EQ(q.depth.pixels, p.depth.pixels);
}

}  // namespace
}  // namespace zs
