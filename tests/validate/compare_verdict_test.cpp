// What `zeroset compare` says, against a live POV-Ray (skipped without one): the three verdicts
// and their exit statuses, geometry checked against POV-Ray's reading of the ORIGINAL .pov, a
// bounded run time with the report written when the time limit stops it, and appearance the
// import models passing with the beauty image counted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/render/image_io.h"
#include "core/render/image_png.h"
#include "core/render/render.h"
#include "importers/pov/pov_importer.h"
#include "system/povray_runner.h"
#include "tests/povray_available.h"
#include "validate/compare.h"

namespace zs {
namespace {

namespace fs = std::filesystem;
using testing_util::HavePovray;

struct Dir {
    fs::path path;
    explicit Dir(const std::string &name)
        : path(fs::temp_directory_path() /
               ("zs_verdict_" + name + "_" + std::to_string(getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Dir() { fs::remove_all(path); }
    std::string Write(const std::string &name, const std::string &text) const {
        std::ofstream(path / name) << text;
        return (path / name).string();
    }
};

const char *kCamera =
    "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
    "camera { location <0, 2, -6> look_at 0 angle 45 }\n"
    "light_source { <5, 10, -10> rgb 1 }\n";

CompareOutcome ComparePov(const std::string &pov, CompareOptions opt = {}) {
    PovImportOptions po;
    po.width = opt.width;
    po.height = opt.height;
    po.debugOut = [](const std::string &) {};
    PovImportResult imp = LoadPovScene(pov, po);
    UseOriginal(opt, pov, {}, 0, imp);
    return CompareWithPovray(imp.scene, opt);
}

TEST(CompareVerdict, PassesWhenEverythingIsCounted) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    Dir d("pass");
    CompareOutcome out = ComparePov(
        d.Write("s.pov", std::string(kCamera) + "sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } }\n"));
    EXPECT_EQ(out.verdict, CompareVerdict::kPassed) << CompareVerdictLine(out);
    EXPECT_EQ(out.exitCode, 0);
    EXPECT_EQ(CompareVerdictLine(out), "PASS");
    EXPECT_NE(out.geometrySource.find("original"), std::string::npos) << out.geometrySource;
    for (const ImageCheck &c : out.checks) EXPECT_TRUE(c.counted && c.pass) << c.name;
}

// A pavement floor: the import draws the pattern in its average colour, so the beauty image
// cannot be counted; the verdict and the exit status say so, with the pixel count.
TEST(CompareVerdict, BeautyNotCountedIsPassOnGeometryOnly) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    Dir d("geometry");
    CompareOutcome out = ComparePov(d.Write(
        "s.pov", std::string(kCamera) +
                     "plane { y, -1 pigment { pavement color_map { [0 rgb 1] [1 rgb <0, 0, 1>] } "
                     "scale 0.3 } }\nsphere { 0, 1 }\n"));
    EXPECT_EQ(out.verdict, CompareVerdict::kPassedGeometryOnly) << CompareVerdictLine(out);
    EXPECT_EQ(out.exitCode, 3);
    const std::string line = CompareVerdictLine(out);
    EXPECT_EQ(line.rfind("PASS on geometry only (beauty not counted: ", 0), 0u) << line;
    int beautyOver = -1;
    for (const ImageCheck &c : out.checks) {
        if (c.name == "beauty") {
            EXPECT_FALSE(c.counted);
            EXPECT_FALSE(c.pass) << "the pattern differs from its average almost everywhere";
            beautyOver = c.pixelsOver;
        }
        if (c.name == "mask" || c.name == "depth" || c.name == "normal")
            EXPECT_TRUE(c.counted && c.pass) << c.name;
    }
    EXPECT_GT(beautyOver, 1000);
    EXPECT_NE(line.find(std::to_string(beautyOver) + " pixels over"), std::string::npos) << line;
    const std::string summary = FormatCompareSummary("s.pov", out);
    EXPECT_EQ(summary.find(" PASS\n"), std::string::npos) << summary;
    EXPECT_NE(summary.find("not counted (over)"), std::string::npos) << summary;
}

// A POV-Ray that never finishes: the compare stops at its time limit, says so, exits 2, and
// still writes its report with the checks it did not make.
TEST(CompareVerdict, TimeLimitStopsAndReports) {
    Dir d("timeout");
    const std::string slow = d.Write("povray", "#!/bin/sh\nexec sleep 60\n");
    fs::permissions(slow, fs::perms::owner_all);
    const std::string scene = d.Write("s.pov", std::string(kCamera) + "sphere { 0, 1 }\n");
    CompareOptions opt;
    opt.povray = slow;
    opt.timeLimit = 1.5;
    opt.reportDir = (d.path / "report").string();
    const auto t0 = std::chrono::steady_clock::now();
    CompareOutcome out = ComparePov(scene, opt);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(out.verdict, CompareVerdict::kIncomplete) << CompareVerdictLine(out);
    EXPECT_EQ(out.exitCode, 2);
    EXPECT_LT(seconds, 10) << "the limit was 1.5 s";
    EXPECT_NE(CompareVerdictLine(out).find("time limit of 1.5 s"), std::string::npos)
        << CompareVerdictLine(out);
    ASSERT_TRUE(fs::exists(d.path / "report" / "report.html"));
    std::ifstream in(d.path / "report" / "report.html");
    const std::string html((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(html.find("INCOMPLETE"), std::string::npos);
}

}  // namespace
}  // namespace zs

namespace zs {
namespace {

// Appearance POV-Ray 3.7 draws and the import models, each scene passing with its beauty image
// counted against a live POV-Ray (compare's beauty threshold, no approximation listed).
void ExpectCountedPass(const char *name, const std::string &body,
                       const std::function<void(const Dir &)> &files = {}) {
    Dir d(name);
    if (files) files(d);
    const std::string scene =
        d.Write("s.pov",
                "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
                "camera { location <0, 3, -7> look_at <0, 0.5, 0> angle 50 }\n" +
                    body);
    CompareOutcome out = ComparePov(scene);
    EXPECT_EQ(out.verdict, CompareVerdict::kPassed) << name << ": " << CompareVerdictLine(out);
    for (const ImageCheck &c : out.checks)
        if (c.name == "beauty")
            EXPECT_TRUE(c.counted && c.pass) << name << ": " << c.pixelsOver << " pixels over";
}

// POV-Ray's antialiasing, methods 1 and 2 at several depths and thresholds: zeroset traces as
// many camera rays as POV-Ray reports (pixels plus samples: the two make the same decisions),
// and compare passes with both beauty images antialiased and counted.
TEST(CompareAppearance, PovRayAntialiasing) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    Dir d("antialias");
    const std::string scene = d.Write("s.pov", std::string(kCamera) + R"(
plane { y, -1 pigment { checker rgb 1, rgb <0.2, 0.3, 0.8> } finish { reflection 0.2 } }
sphere { <-1, 0, 0>, 1 pigment { rgbf <1, 0.9, 0.8, 0.8> } interior { ior 1.4 } }
torus { 0.8, 0.25 rotate x*-60 translate <1.4, 0, 0.5> pigment { rgb <1, 0.5, 0.2> }
        finish { phong 0.8 } }
)");
    struct Case {
        int method, depth;
        double threshold;
    };
    for (const Case k : {Case{1, 3, 0.3}, Case{1, 2, 0.1}, Case{2, 3, 0.3}, Case{2, 2, 0.05}}) {
        SCOPED_TRACE("method " + std::to_string(k.method) + " depth " + std::to_string(k.depth) +
                     " threshold " + std::to_string(k.threshold));
        CompareOptions opt;
        opt.adaptive.method = k.method;
        opt.adaptive.depth = k.depth;
        opt.adaptive.threshold = k.threshold;
        PovImportOptions io;
        io.width = opt.width;
        io.height = opt.height;
        io.debugOut = [](const std::string &) {};
        const PovImportResult imp = LoadPovScene(scene, io);
        RenderScene rs(imp.scene, "auto", opt.width, opt.height);
        RenderOptions ro;
        ro.width = opt.width;
        ro.height = opt.height;
        ro.threads = 1;
        ro.adaptive = opt.adaptive;
        const RenderResult zs = rs.Render(ro);
        PovRunOptions po;
        po.threads = 1;
        po.adaptive = opt.adaptive;
        const PovRunResult pov =
            RunPovray(scene, (d.path / "pov.png").string(), opt.width, opt.height, po);
        ASSERT_TRUE(pov.Ok()) << pov.message;
        ASSERT_GT(pov.samplesAdded, 0);
        // Equal but for a handful of corner comparisons within rounding of the threshold (the
        // two renderers' colours agree to about 1e-4): at most 0.1%.
        const double povRays = double(pov.pixelsTraced + pov.samplesAdded);
        EXPECT_NEAR(double(zs.stats.cameraRays), povRays, 1e-3 * povRays);

        if (k.depth != 3) continue;  // compare itself once per method (five POV-Ray runs)
        CompareOutcome out = ComparePov(scene, opt);
        EXPECT_EQ(out.verdict, CompareVerdict::kPassed) << CompareVerdictLine(out);
        for (const ImageCheck &c : out.checks)
            if (c.name == "beauty") EXPECT_TRUE(c.counted && c.pass) << c.pixelsOver;
    }
}

// Patterned textures: a checkered floor of two textures (one reflecting), a turbulent
// texture_map of finish, bumps and glass, tiles with a bozo tile, and an average; each texture
// shaded on its own and blended, in shadows too.
TEST(CompareAppearance, PatternedTextures) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("texmap", R"(
light_source { <3, 6, -6> rgb 1 }
#declare Red = texture { pigment { rgb <1, 0.2, 0.1> } finish { phong 0.8 } }
#declare Glass = texture { pigment { rgbf <0.8, 0.9, 1, 0.8> } finish { reflection 0.1 } }
plane { y, -1 texture { checker texture { pigment { rgb 1 } }
                        texture { pigment { rgb <0.2, 0.3, 0.8> } finish { reflection 0.3 } }
                        scale 1.5 } }
sphere { <-1.6, 0, 0>, 1
  texture { gradient y turbulence 0.3
    texture_map { [0.2 Red] [0.5 pigment { rgb <0.1, 0.8, 0.2> } normal { bumps 0.5 scale 0.1 }]
                  [0.8 Glass] }
    scale 0.6 } interior { ior 1.3 } }
box { <0.2, -1, -0.7>, <1.6, 0.4, 0.7>
  texture { tiles { texture { pigment { rgb <1, 0.8, 0.2> } }
                    tile2 texture { pigment { bozo color_map { [0 rgb 0] [1 rgb 1] } scale 0.1 } } }
            scale 0.35 } }
sphere { <2.6, 0.3, 0>, 0.8
  texture { average texture_map { [1 pigment { rgb <1, 0, 0> } finish { phong 1 }]
                                  [2 pigment { rgb <0, 0, 1> }] } } }
)");
}

// Pigments in pigments: a checker whose cells are patterns, and a turbulent pigment_map of a
// checker, wood and a transparent colour (each evaluated where the outer turbulence moved the
// point, in the outer pattern's space).
TEST(CompareAppearance, NestedPigments) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("nested", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { checker pigment { gradient x color_map { [0 rgb 1] [1 rgb <1, 0, 0>] } }
                                pigment { hexagon rgb 0.2, rgb 0.4, rgb <0.3, 0.6, 0.9> scale 0.2 }
                        scale 1.5 } }
sphere { <-1, 0, 0>, 1
  pigment { bozo turbulence 0.4 scale 0.7
            pigment_map { [0.3 checker rgb <1, 1, 0>, rgb <0, 0.5, 0> scale 0.2]
                          [0.6 wood color_map { [0 rgb <0.6, 0.3, 0.1>] [1 rgb <0.9, 0.7, 0.4>] }
                               scale 0.1]
                          [0.9 rgbf <0.5, 0.8, 1, 0.7>] } }
  finish { phong 0.6 } }
sphere { <1.4, 0, 0>, 1 pigment { brick pigment { granite scale 0.3 },
                                        pigment { rgb <0.8, 0.3, 0.2> } scale 0.15 } }
)");
}

// Cells, crackle (its form, metric and solid), ripples and waves (as pigments, and as normals
// with their own form), pigment_pattern as a pigment and a normal, and patterns on a cylinder
// and a cone (built in their axis frame, the patterns staying in the scene's space).
TEST(CompareAppearance, CellularWaveAndPigmentPatterns) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("cellular", R"(
global_settings { number_of_waves 6 }
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { crackle solid color_map { [0 rgb <0.9, 0.8, 0.6>] [1 rgb 0.3] } }
        normal { ripples 0.4 frequency 3 } }
sphere { <-1.8, 0, 0>, 0.9 pigment { crackle form <1, 0.5, 0> metric 1.5
                                     color_map { [0 rgb 0] [0.3 rgb <1, 0.6, 0.2>] [1 rgb 1] }
                                     scale 0.3 } }
sphere { <0, 0, 0>, 0.9 pigment { cells color_map { [0 rgb <0, 0, 1>] [1 rgb 1] } scale 0.25 }
         normal { waves 0.6 scale 0.2 } finish { phong 0.6 } }
sphere { <1.8, 0, 0>, 0.9
  pigment { pigment_pattern { checker rgb 1, rgb 0 scale 0.3 } turbulence 0.3
            color_map { [0 rgb <0.2, 0.5, 0.2>] [1 rgb <0.9, 0.9, 0.5>] } }
  normal { pigment_pattern { bozo scale 0.2 } 0.8 } }
cylinder { <-2.5, -1, 1.5>, <2.5, -0.2, 2>, 0.5
  pigment { wood turbulence 0.05 color_map { [0 rgb <0.6, 0.3, 0.1>] [1 rgb <0.9, 0.7, 0.4>] }
            scale 0.2 } }
cone { <0, 0.9, 0.5>, 0.6, <0.6, 1.8, 0.8>, 0.1 pigment { waves scale 0.1 } }
)");
}

// Image maps: POV-Ray's own test.png (a palette image from its library path) around a cylinder
// and a torus, and an RGBA image of zeroset's with transparent pixels on a plane (the floor
// seen through it), interpolated three ways.
TEST(CompareAppearance, ImageMaps) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    auto rgba = [](const Dir &d) {
        StoredImage s;
        s.width = 8, s.height = 6, s.channels = 4;
        s.sampleType = "uint8";
        s.sampleBytes = 1;
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x)
                for (int c = 0; c < 4; ++c)
                    s.bytes.push_back(std::uint8_t(c == 3 ? ((x + y) % 3 ? 255 : 40)
                                                          : (37 * x + 53 * y + 91 * c) % 256));
        ASSERT_EQ(WriteStoredPng((d.path / "rgba.png").string(), s), "");
    };
    ExpectCountedPass("imagemap", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb <0.2, 0.3, 0.8> } }
cylinder { <-1.6, -1, 0>, <-1.6, 1, 0>, 0.8
  pigment { image_map { png "test.png" map_type 2 interpolate 2 } scale <1, 2, 1> translate -y } }
torus { 0.7, 0.3 rotate x*-70 translate <0.2, 0.2, 0>
  pigment { image_map { png "test.png" map_type 5 interpolate 4 } } }
box { <1, -0.9, -0.1>, <2.8, 1.1, 0.1>
  pigment { image_map { png "rgba.png" interpolate 3 } scale <1.8, 2.2, 1> translate <1, -1, 0> } }
sphere { <0.8, 1.4, 1.5>, 0.6 pigment { image_map { png "rgba.png" map_type 1 once } } }
)",
                      rgba);
}

// Bump maps: heights from an image's greyscale as stored (POV-Ray's palette test.png read by its
// colours, and an sRGB-tagged one whose values are not decoded), through the map types,
// interpolations, once, a named gamma and bump_size inside and after the block.
TEST(CompareAppearance, BumpMaps) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    auto rgb = [](const Dir &d) {
        StoredImage s;
        s.colorSpace = "sRGB";
        s.width = 12, s.height = 9, s.channels = 3;
        s.sampleType = "uint8";
        s.sampleBytes = 1;
        for (int i = 0; i < s.width * s.height * 3; ++i)
            s.bytes.push_back(std::uint8_t((i * 97 + (i / 7) * 31) % 256));
        ASSERT_EQ(WriteStoredPng((d.path / "bump.png").string(), s), "");
    };
    ExpectCountedPass("bumpmap", R"(
light_source { <5, 10, -5> rgb 1 }
plane { y, -1 pigment { rgb 0.8 }
  normal { bump_map { png "bump.png" bump_size 2 } rotate 90*x scale 2 } }
sphere { <-1.5, 0, 0>, 1 pigment { rgb <1, 0.8, 0.6> }
  normal { bump_map { png "test.png" map_type 1 interpolate 2 } 1.5 } }
box { <0, -1, -1>, <2, 1, 1> pigment { rgb <0.6, 0.8, 1> }
  normal { bump_map { png "bump.png" gamma 2.2 once interpolate 4 bump_size 3 } scale 0.7 } }
)",
                      rgb);
}

// uv_mapping: image maps and a checker at a mesh's texture coordinates (mesh2 uv_vectors with and
// without uv_indices, a mesh triangle's own), a mirrored and a moved copy whose transforms leave
// the coordinates alone, the pigment's own scale and rotation in uv space.
TEST(CompareAppearance, UvMapping) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("uvmapping", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { rgb 0.7 } }
#declare M = mesh2 {
  vertex_vectors { 4, <0,0,0>, <1.5,0,0>, <1.5,1.5,0.4>, <0,1.5,0> }
  uv_vectors { 3, <0,0>, <1.5,0.2>, <0.3,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  uv_indices { 2, <0,1,2>, <0,2,1> }
  texture { pigment { uv_mapping image_map { png "test.png" interpolate 2 } scale 0.5 rotate 10*z }
            finish { ambient 0.2 diffuse 0.8 } }
}
object { M scale <-1, 1, 1> translate <-0.2, -0.5, 0> }
object { M rotate 20*y translate <0.3, -0.8, 0.2> }
mesh2 {
  vertex_vectors { 3, <-2,1.2,1>, <2,1.2,1>, <0,2.8,1> }
  uv_vectors { 3, <0,0>, <4,0>, <2,3> }
  face_indices { 1, <0,1,2> }
  pigment { uv_mapping checker rgb <1, 0.5, 0.2>, rgb <0.1, 0.2, 0.6> }
}
mesh {
  triangle { <-2.5,-1,-1>, <-0.5,-1,-1>, <-1.5,0.5,-1> uv_vectors <0,0>, <1,0>, <0.5,1> }
  pigment { uv_mapping image_map { png "test.png" } }
}
)");
}

// uv_mapping on the shapes POV-Ray maps itself (sphere, torus, box, the last by the object's
// uv_mapping) and on a plane, which takes the hit's x and y (POV-Ray's default).
TEST(CompareAppearance, UvMappingOnSpheresToriBoxesAndPlanes) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("uvshapes", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { uv_mapping checker rgb 0.9, rgb 0.4 scale 0.5 } }
sphere { <-1.8, 0.2, 0>, 0.9 pigment { uv_mapping checker rgb <1, 0.3, 0.2>, rgb <0.2, 0.4, 1>
         scale <0.125, 0.25, 1> } rotate y*30 }
torus { 0.7, 0.3 rotate x*-60 translate <0.4, 0.3, 0>
        pigment { uv_mapping checker rgb 1, rgb <0.2, 0.7, 0.2> scale <0.0625, 0.125, 1> } }
box { <1.4, -1, -0.6>, <2.6, 0.4, 0.6> uv_mapping
      pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } rotate y*-25 }
)");
}

// quilted, as a pigment and as a normal (POV-Ray's own quilted normal, wineglass.pov's floor).
// The floor is off the cells' faces: on one (y = 0 in its space) the normal's sign follows the
// rounding of the hit point, different in each program.
TEST(CompareAppearance, Quilted) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("quilted", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -0.9 pigment { rgb <0.3, 0.4, 0.9> }
  normal { quilted 0.45 control0 1 control1 1 scale <0.45, 1, 0.45> } finish { phong 0.6 } }
sphere { <-1.2, 0, 0>, 1 pigment { quilted color_map { [0 rgb 1] [0.5 rgb <1, 0.3, 0>] }
  scale 0.3 } normal { quilted 0.8 control0 0.3 control1 -0.5 scale 0.25 } }
box { <0.2, -1, -1>, <2.2, 1, 1> pigment { quilted control0 0.5 control1 0.9 scale 0.5 } }
)");
}

// Material maps: POV-Ray's palette povmap.png picks textures by its palette indices, an RGB
// image by red x 255 (modulo the count above it), once and the map types, textures with
// patterns and normals of their own (matmap.pov's own scene is one).
TEST(CompareAppearance, MaterialMaps) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    auto rgb = [](const Dir &d) {
        StoredImage s;
        s.width = 6, s.height = 4, s.channels = 3;
        s.sampleType = "uint8";
        s.sampleBytes = 1;
        for (int i = 0; i < s.width * s.height; ++i)
            for (int c = 0; c < 3; ++c) s.bytes.push_back(std::uint8_t(c == 0 ? i % 5 : 200));
        ASSERT_EQ(WriteStoredPng((d.path / "indices.png").string(), s), "");
    };
    ExpectCountedPass("materialmap", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { rgb 0.7 } }
sphere { <-1.3, 0, 0>, 1
  texture { material_map { png "povmap.png" map_type 1
                           texture { pigment { rgb <0.3, 0.1, 1> } normal { ripples 0.8 } }
                           texture { pigment { rgb 1 } finish { reflection 0.5 } }
                           texture { pigment { checker rgb 1, rgb 0 scale 0.1 } } } } }
box { <0.2, -1, -0.1>, <2.6, 1, 0.1>
  texture { material_map { png "indices.png" once
                           texture { pigment { rgb <1, 0, 0> } }
                           texture { pigment { rgb <0, 1, 0> } }
                           texture { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } } }
            scale <2.4, 2, 1> translate <0.2, -1, 0> } }
)",
                      rgb);
}

// Rainbows: POV-Ray's rainbow1.pov bow (filtered colours over the sky and, through its depth,
// the scene), and a second one limited to an arc that fades out, the two averaged.
TEST(CompareAppearance, Rainbows) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("rainbow", R"(
background { rgb <0.5, 0.7, 1> }
light_source { <30, 60, -60> rgb 1 }
plane { y, -1 pigment { checker rgb <0, 0.6, 0>, rgb <0.9, 0.9, 0> scale 2 } }
sphere { <0, 0.5, 3>, 1.5 pigment { rgb <0.8, 0, 0> } finish { phong 0.6 } }
rainbow { angle 20 width 8 distance 30 direction <-0.1, -0.3, 1>
  color_map { [0 rgbf <1, 0.5, 1, 1>] [0.2 rgbf <0.2, 0.2, 1, 0.8>] [0.5 rgbf <0.2, 1, 0.2, 0.8>]
              [0.8 rgbf <1, 1, 0.2, 0.8>] [1 rgbf <1, 0.2, 0.2, 1>] } }
rainbow { angle 30 width 6 direction <0.1, -0.2, 1> up <0.2, 1, 0> arc_angle 120 falloff_angle 60
  color_map { [0 rgbt <1, 1, 1, 0.9>] [0.5 rgbt <1, 0, 1, 0.3>] [1 rgbt <1, 1, 1, 0.9>] } }
)");
}

// Warps among transforms: turbulence, repeat with flip and offset, black holes repeated with
// turbulence, on a pigment, a normal and a texture map.
TEST(CompareAppearance, Warps) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("warps", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb <0.2, 0.3, 0.8> scale 0.5
                        warp { repeat x*1.5 offset z*0.25 flip z } warp { turbulence 0.3 } } }
sphere { <-1.6, 0, 0>, 0.9 pigment { gradient y color_map { [0 rgb 0] [1 rgb <1, 0.6, 0.1>] }
                                     scale 0.4 warp { turbulence <0.5, 0.2, 0.2> octaves 3 }
                                     rotate 40*z } }
sphere { <0.2, 0, 0>, 0.9 pigment { rgb <0.9, 0.8, 0.7> }
         normal { bumps 0.6 scale 0.2 warp { black_hole <0.5, 0.5, 0.5>, 0.45 repeat <1, 1, 1>
                                              turbulence <0.3, 0.3, 0.3> strength 2 } } }
box { <1.3, -1, -0.7>, <2.7, 0.9, 0.7>
  texture { onion warp { black_hole 0, 0.8 falloff 3 inverse } scale 0.5
            texture_map { [0.3 pigment { rgb <1, 0, 0> }]
                          [0.7 pigment { rgb 1 } finish { phong 1 }] }
            translate <2, 0, 0> } }
)");
}

// Function patterns over pattern and pigment functions (declared before the objects in the
// re-export), a normal made of one, and an average pigment, as a user's woods and gamma
// corrections write them.
TEST(CompareAppearance, FunctionAndAveragePigments) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("functions", R"(
light_source { <3, 6, -6> rgb 1 }
#declare Wood = function { pattern { wood turbulence 0.02 scale 0.1 } }
#declare Gran = function { pattern { granite scale 4 } }
#declare Pig = function { pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> scale 0.4 } }
plane { y, -1 pigment { function { 0.5 * Wood(x, y, z) + 0.5 * Gran(10 * x, y, z) }
                        color_map { [0 rgb 1] [0.7 rgb <0.9, 0.8, 0.3>] [1 rgb <1, 0.6, 0.3>] } } }
sphere { <-1.2, 0, 0>, 0.9 pigment { function { Pig(x, y, z).red * 0.5 + Pig(2 * x, y, z).gray }
                                     color_map { [0 rgb 0] [1 rgb <0.2, 1, 0.3>] } } }
sphere { <1.2, 0, 0>, 0.9
  pigment { average pigment_map { [1 rgb <1, 0.5, 0>] [function { abs(y) } scale 0.5
                                                       color_map { [0 rgb 0] [1 rgb 1] }] } }
  normal { function { Gran(x, y, z) } 0.4 } }
)");
}

// Normal maps: a normal per checker cell, a normal_map over a continuous pattern (entries
// blended by its value), an average of normals, and a hexagon's edges (a discrete pattern's
// slope), with transforms at every level (var_refl.pov's water is one).
TEST(CompareAppearance, NormalMapsCellsAndAverages) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("normalmaps", R"(
light_source { <5, 10, -5> rgb 1 }
plane { y, -1 pigment { rgb 0.8 }
  normal { checker normal { bumps 0.6 scale 0.1 }, normal { gradient x 0.8 scale 0.3 }
           scale 1.5 } }
sphere { <-1.5, 0, 0>, 1 pigment { rgb <1, 0.8, 0.6> }
  normal { gradient y normal_map { [0.3 bumps 0.8 scale 0.1] [0.7 dents 1 scale 0.2]
                                   [0.9 bumps 0] } scale 0.8 } }
sphere { <1.2, 0, 0>, 1 pigment { rgb <0.6, 0.8, 1> }
  normal { average normal_map { [1 ripples 1 scale 0.3] [2 wrinkles 0.8 scale 0.3]
                                [waves 0.5] } rotate 20*z } }
box { <-0.5, -1, -2.5>, <0.5, 0.2, -1.5> pigment { rgb 1 } normal { hexagon 0.7 scale 0.2 } }
)");
}

TEST(CompareAppearance, GlassRefractionFadingAndFilteredShadows) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("glass", R"(
light_source { <4, 8, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb <0.2, 0.3, 0.8> } }
sphere { <-1.2, 0.2, 0>, 1 pigment { rgbf <1, 1, 1, 0.9> } finish { phong 0.8 reflection 0.1 }
         interior { ior 1.5 } }
box { <0.5, -1, -0.6>, <2.2, 1, 0.6> pigment { rgbt <1, 0.4, 0.2, 0.7> }
      interior { ior 1.2 fade_distance 1 fade_power 2 fade_color rgb <0.5, 0.1, 0> } }
)");
}

// The whole classic finish and layered textures: metallic highlights and reflections, fresnel,
// falloff and exponent, conserve_energy, albedo, backside diffuse, emission, irid with its
// turbulence and wavelengths; a declared two-layer texture in a material, and one written on the
// object (a clear wood layer over blue).
TEST(CompareAppearance, FullFinishAndLayeredTextures) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("finish", R"(
global_settings { irid_wavelength <0.6, 0.5, 0.4> }
light_source { <-5, 8, -6> rgb 1 }
light_source { <5, 3, 6> rgb <0.5, 0.6, 0.7> }
plane { y, -1 pigment { checker rgb 1, rgb 0.2 }
        finish { reflection { 0.2, 1 falloff 3 } conserve_energy } }
#declare M = material {
  texture { pigment { rgbf <0.9, 0.9, 1, 0.8> }
            finish { specular albedo 0.6 roughness 0.01 reflection { 0, 1 fresnel }
                     conserve_energy } }
  texture { pigment { gradient y color_map { [0 rgbt 1] [0.6 rgbt 1] [0.6 rgb <0.3, 0.1, 0>]
                                             [1 rgb <0.3, 0.1, 0>] } scale 0.3 }
            finish { phong albedo 0.5 metallic 0.7 } }
  interior { ior 1.5 } }
sphere { <-1.8, 0, 0>, 0.9 material { M } }
sphere { <0.2, 0, 0.5>, 0.9 pigment { rgb <0.9, 0.6, 0.3> }
         finish { ambient rgb <0.2, 0.05, 0> emission 0.05 diffuse 0.5, 0.4 phong 0.6 metallic
                  specular 0.4 reflection { 0.05, 0.5 exponent 0.5 metallic 0.8 }
                  irid { 0.3 thickness 0.4 turbulence 0.2 } } }
box { <1.4, -1, -1>, <2.4, 0.8, 0> texture { pigment { rgb <0.2, 0.3, 0.9> } }
      texture { pigment { wood color_map { [0 rgbf <1, 1, 1, 0.5>] [1 rgbt <1, 0.5, 0, 0.5>] } }
                finish { brilliance 2 diffuse albedo 0.7 } } rotate y*20 }
)");
}

// Shadows through transparent objects fade inside them and take POV-Ray's fake caustics; an
// untextured object's default texture stays where it is in the scene while the object moves.
TEST(CompareAppearance, ShadowFadingCausticsAndTheDefaultTexture) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("shadows", R"(
light_source { <2, 10, -3> rgb 1 }
#default { texture { pigment { gradient x color_map { [0 rgb 0.3] [1 rgb 1] } scale 0.4 } } }
plane { y, -1 }
sphere { 0, 1 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 specular 1 }
         interior { ior 1.45 fade_distance 2 fade_power 3 caustics 1 } translate -1.2*x }
box { -0.6, 0.6 rotate 30*y translate <1.6, -0.4, 0> }
)");
}

// double_illuminate: a surface lit from behind as from in front, on one object and on a union's
// whole tree (a child with a texture of its own included).
TEST(CompareAppearance, DoubleIlluminate) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("double", R"(
light_source { <0, 4, 8> rgb 1 }
light_source { <-6, 5, -6> rgb 0.3 }
plane { y, -1 pigment { rgb 0.6 } }
box { <-3, -1, 0>, <-1, 2, 0.01> pigment { rgb <1, 0.8, 0.6> } finish { phong 0.5 }
      double_illuminate }
union { disc { <1.5, 0.5, 0>, z, 1.2 pigment { rgb <0.6, 0.8, 1> } }
        sphere { <1.5, 0.5, -0.5>, 0.3 }
        pigment { rgb <0.9, 0.9, 0.5> } double_illuminate }
)");
}

// A blob's components with textures of their own (a pattern, a finish, a carving component's,
// one without: the blob's): the surface blends them by |field|, in the light and in shadows.
TEST(CompareAppearance, BlobComponentTextures) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("blobtex", R"(
light_source { <2, 6, -6> rgb 1 }
plane { y, -1 pigment { rgb 0.6 } }
blob { threshold 0.6
  sphere { <-0.8, 0, 0>, 1.2, 1 pigment { rgb <1, 0.2, 0.1> } finish { phong 0.6 } }
  sphere { <0.8, 0, 0>, 1.2, 1 pigment { checker rgb <0.2, 0.4, 1>, rgb 1 scale 0.3 } }
  cylinder { <0, 0.3, 0>, <0, 1.4, 0>, 0.7, 1 translate z*0.2 }
  sphere { <0, -0.2, -0.6>, 0.6, -0.8 pigment { rgbf <0.9, 0.9, 0.2, 0.5> } }
  pigment { rgb <0.3, 0.9, 0.3> } rotate y*20 }
)");
}

// interior_texture: the back of a cut-open sphere (and of a union's child with a texture of its
// own, which takes its parent's) shows it, also in shadows through a clear interior texture.
TEST(CompareAppearance, InteriorTexture) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("inside", R"(
light_source { <3, 6, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb 0.5 } }
sphere { <-1.3, 0, 0>, 1 pigment { rgb <1, 0.3, 0.2> }
         interior_texture { pigment { rgb <0.2, 0.4, 1> } finish { phong 0.6 } }
         clipped_by { plane { -z, 0.3 } } rotate y*-30 }
union { sphere { <1.3, 0, 0>, 1 pigment { rgb <0.9, 0.9, 0.3> } clipped_by { plane { -y, -0.2 } } }
        pigment { rgb 0.8 } interior_texture { pigment { rgbf <0.3, 1, 0.3, 0.6> } } }
)");
}

TEST(CompareAppearance, SpotCylinderParallelFadingShadowlessAndAreaLights) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("lights", R"(
light_source { <-3, 6, -3> rgb <1, 0.8, 0.6> spotlight point_at <-1, 0, 0> radius 12
               falloff 25 tightness 5 }
light_source { <3, 6, 0> rgb <0.4, 0.6, 1> cylinder point_at <2, 0, 0> radius 1 falloff 1.8 }
light_source { <0, 10, -10> rgb 0.3 parallel point_at 0 }
light_source { <0, 4, -6> rgb 0.3 shadowless }
light_source { <2, 5, -5> rgb 0.6 fade_distance 4 fade_power 2
               area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 1 circular orient }
plane { y, -1 pigment { rgb 1 } }
sphere { <-1, 0, 0>, 1 pigment { rgb <1, 0.9, 0.8> } finish { phong 0.5 specular 0.3 } }
box { <1.2, -1, -0.5>, <2.8, 0.5, 0.5> pigment { rgb <0.8, 1, 0.8> } }
)");
}

TEST(CompareAppearance, ObjectFlagsAndLooksLike) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("flags", R"(
light_source { <3, 6, -4> rgb 1 looks_like { sphere { 0, 0.3 pigment { rgb 1 }
                                                     finish { ambient 1 } } } }
plane { y, -1 pigment { rgb 0.8 } finish { reflection 0.4 } }
sphere { <-1.8, 0, 0>, 0.8 pigment { rgb <1, 0, 0> } no_shadow }
sphere { <0, 0, 0>, 0.8 pigment { rgb <0, 1, 0> } no_image }
sphere { <1.8, 0, 0>, 0.8 pigment { rgb <0, 0, 1> } no_reflection }
union { box { <-2.5, -1, 1.5>, <2.5, 1.5, 1.8> } pigment { rgb 0.9 } no_shadow }
)");
}

TEST(CompareAppearance, PatternsWithTurbulence) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("patterns", R"(
light_source { <3, 8, -6> rgb 1 }
plane { y, -1 pigment { checker rgb 1, rgb 0.2 turbulence 0.3 scale 0.8 } }
sphere { <-2, 0.2, 0>, 0.9 pigment { wood turbulence 0.1 scale 0.15 rotate 40*x } }
sphere { <0, 0.2, 0>, 0.9 pigment { marble turbulence 0.9 color_map { [0 rgb 1]
                                     [0.8 rgb <0.3, 0.3, 0.5>] [1 rgb 0] } scale 0.6 } }
sphere { <2, 0.2, 0>, 0.9 pigment { granite scale 1.5 } }
box { <-3, 1.4, 1>, <3, 2.4, 1.4> pigment { bozo color_map { [0 rgb <1, 0.5, 0>]
                                            [1 rgb <0, 0.3, 1>] } scale 0.3 } }
)");
}

TEST(CompareAppearance, SkySphereAndFog) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("sky", R"(
light_source { <3, 8, -6> rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <1, 0.9, 0.8>] [0.4 rgb <0.2, 0.4, 0.9>] } }
             pigment { bozo color_map { [0.5 rgbt 1] [0.7 rgb 1] } scale 0.3 } rotate 20*y }
plane { y, -1 pigment { checker rgb 1, rgb 0.3 } }
sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } finish { reflection 0.3 } }
fog { distance 30 color rgbf <0.8, 0.8, 1, 0.3> }
fog { fog_type 2 distance 8 color rgb 0.9 fog_offset -0.5 fog_alt 0.7 turbulence 0.6
      turb_depth 0.4 }
)");
}

TEST(CompareAppearance, NormalPatterns) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    ExpectCountedPass("normals", R"(
light_source { <3, 8, -6> rgb 1 }
light_source { <-6, 3, -3> rgb 0.4 }
plane { y, -1 pigment { rgb 0.8 } normal { bumps 0.6 scale 0.2 } finish { reflection 0.2 } }
sphere { <-2, 0.2, 0>, 0.9 pigment { rgb <1, 0.6, 0.3> } normal { dents 2 scale 0.3 }
         finish { phong 0.8 } }
sphere { <0, 0.2, 0>, 0.9 pigment { rgb 0.9 } normal { wrinkles 0.7 scale 0.4 }
         finish { specular 0.6 } }
sphere { <2, 0.2, 0>, 0.9 pigment { rgb <0.4, 0.6, 1> } normal { radial 0.8 frequency 12
         sine_wave rotate 90*x } finish { phong 0.6 } }
box { <-3, 1.4, 1>, <3, 2.4, 1.4> pigment { rgb 0.7 }
      normal { gradient x, 1 slope_map { [0 <0, 1>] [0.5 <1, 0>] [1 <0, -1>] } scale 0.5 } }
)");
}

// POV-Ray 3.7's gamma rule, in the written files: an older scene without assumed_gamma is
// written unencoded (background rgb 0.2 is 51, not 124), assumed_gamma 2.2 decodes the computed
// colours before the sRGB encoding, and 3.7 (or an explicit assumed_gamma 1) is linear. zeroset's
// PNG is POV-Ray's, pixel for pixel, within one step of 8 bits.
TEST(CompareAppearance, WrittenFilesFollowPovRaysGammaRule) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    Dir d("gamma");
    for (const char *header :
         {"", "#version 3.5;", "#version 3.7; global_settings { assumed_gamma 2.2 }",
          "#version 3.7;", "#version 3.6; global_settings { assumed_gamma 1 }"}) {
        const std::string pov =
            d.Write("g.pov", std::string(header) +
                                 "\ncamera { location <0, 2, -6> look_at 0 }\n"
                                 "light_source { <5, 10, -10> rgb 1 }\nbackground { rgb 0.2 }\n"
                                 "sphere { 0, 1 pigment { rgb <0.8, 0.4, 0.2> } }\n");
        PovRunOptions po;
        po.threads = 1;
        PovRunResult run = RunPovray(pov, (d.path / "pov.png").string(), 32, 24, po);
        ASSERT_TRUE(run.Ok()) << run.message;
        PovImportOptions io;
        io.width = 32;
        io.height = 24;
        io.debugOut = [](const std::string &) {};
        PovImportResult imp = LoadPovScene(pov, io);
        RenderScene rs(imp.scene, "auto", 32, 24);
        RenderOptions ro;
        ro.width = 32;
        ro.height = 24;
        ro.threads = 1;
        ASSERT_EQ(WriteImage((d.path / "zs.png").string(), rs.Render(ro).beauty, {}), "");
        Image a, b;
        std::string err;
        ASSERT_TRUE(ReadImage((d.path / "pov.png").string(), &a, &err)) << err;
        ASSERT_TRUE(ReadImage((d.path / "zs.png").string(), &b, &err)) << err;
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        double worst = 0;
        for (size_t i = 0; i < a.pixels.size(); ++i)
            worst = std::max(worst, double(std::abs(a.pixels[i] - b.pixels[i])));
        EXPECT_LE(worst, 1.5 / 255) << "'" << header << "'";
        const bool off = std::string(header).empty() || std::string(header) == "#version 3.5;";
        EXPECT_EQ(imp.scene.settings.gammaOff, off) << "'" << header << "'";
        // The background: rgb 0.2 written as it is (51), or sRGB-encoded (124) where linear.
        if (off) EXPECT_NEAR(b.At(0, 0)[0] * 255, 51, 0.5) << "'" << header << "'";
        if (std::string(header) == "#version 3.7;") EXPECT_NEAR(b.At(0, 0)[0] * 255, 124, 0.5);
    }
}

}  // namespace
}  // namespace zs
