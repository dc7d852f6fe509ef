// Pattern pigments, end to end against a live POV-Ray 3.7: each pigment is imported by the SDL
// reader and evaluated by core/render/pattern.h at random points; POV-Ray evaluates the same
// pigment at the same points (`function { pigment { ... } }`, printed with #debug to 9
// digits, a line shorter than the 80 columns POV-Ray wraps its messages at). Every channel, filter
// and transmit included, must agree to POV-Ray's precision: it keeps colours in single precision
// floats.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "core/render/image_io.h"
#include "core/render/image_png.h"
#include "core/render/pattern.h"
#include "system/povray_runner.h"
#include "tests/importers/pov_test_util.h"

namespace zs::povtest {
namespace {

const std::vector<std::string> &Pigments() {
    static const std::vector<std::string> k = {
        "checker rgb <1, 0, 0>, rgbf <0, 0, 1, 0.5> scale 0.7",
        "hexagon rgb 1, rgb 0.5, rgbt <0, 1, 0, 0.3> scale 0.3 rotate <10, 20, 30>",
        "brick rgb 0.2, rgb <1, 0.5, 0> brick_size <1, 0.4, 0.7> mortar 0.1",
        "brick color rgb 1 color rgb 0 scale 0.05",
        "gradient y color_map { [0 rgb 0] [0.5 rgb <1, 0, 0>] [1 rgb 1] } frequency 2 phase 0.3",
        "gradient <1, 1, 0> color_map { [0 rgb <0, 0, 1>] [1 rgbt <1, 1, 0, 0.5>] } sine_wave",
        "radial frequency 6 color_map { [0 rgb 0] [0.3 rgb 1] [0.3 rgb <0, 1, 0>] [1 rgb 0] }",
        "onion scallop_wave color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.2>] } scale 0.4",
        "spiral1 3 color_map { [0 rgb 0] [1 rgb 1] } scale 0.5",
        "spiral2 2 cubic_wave color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }",
        "boxed color_map { [0 rgb 0] [1 rgb 1] } scale 1.5",
        "spherical triangle_wave color_map { [0 rgb 0] [1 rgb <0, 1, 1>] } scale 2",
        "cylindrical poly_wave 2 color_map { [0 rgb 0] [1 rgb 1] } scale 1.7",
        "planar color_map { [0 rgb 0] [1 rgb 1] } scale 0.8 translate 0.3*y",
        "wood scale 0.3",
        "marble color_map { [0 rgb 1] [0.5 rgb <0.5, 0, 0>] [1 rgb 0] } scale 0.4",
        "leopard color_map { [0 rgb 0] [1 rgb 1] } scale 0.2",
        "gradient x",
        "checker",
        // The noise patterns, POV-Ray's default generator (2) and the two others.
        "bozo color_map { [0 rgb 0] [1 rgb <1, 0.8, 0.2>] } scale 0.3",
        "spotted noise_generator 1 color_map { [0 rgb 0] [1 rgb 1] } scale 0.5",
        "bozo noise_generator 3 color_map { [0 rgb 0] [1 rgb 1] } scale 0.4",
        "granite color_map { [0 rgb 0] [1 rgb 1] } scale 2",
        "wrinkles color_map { [0 rgb 0] [1 rgb 1] }",
        "dents color_map { [0 rgb 0] [1 rgb 1] } scale 0.6",
        "agate scale 0.8",
        "agate agate_turb 0.5 octaves 3 omega 0.7 lambda 2.5",
        // Turbulence: displacing the point (after the pattern's transforms), and inside marble,
        // wood and the spirals.
        "checker rgb 1, rgb 0 turbulence 0.4 scale 0.5",
        "gradient y color_map { [0 rgb 0] [1 rgb 1] } turbulence <0.2, 0.5, 0.1> octaves 4",
        "marble turbulence 0.8 color_map { [0 rgb 1] [1 rgb 0] } scale 0.7",
        "wood turbulence 0.05 scale 0.2 rotate 30*x",
        "spiral1 2 turbulence 0.3 omega 0.6 lambda 3 color_map { [0 rgb 0] [1 rgb 1] }",
        // Cells and crackle (POV-Ray's pattern random table at lattice hashes), ripples and
        // waves (sources from its noise), pigment_pattern (a pigment's greyscale).
        // woods.inc's grains: vector turbulence, octaves, lambda inside wood.
        "wood turbulence 0.04 octaves 3 scale <0.05, .05, 1> color_map { [0 rgb 0] [1 rgb 1] }",
        "wood turbulence <0.1, 0.5, 1> octaves 5 lambda 3.25 scale <0.15, .5, 1> "
        "rotate <5, 10, 5> translate -x*2 color_map { [0 rgb 0] [1 rgb 1] }",
        "cells color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } scale 0.3",
        "crackle color_map { [0 rgb 0] [1 rgb 1] } scale 0.6",
        "crackle form <1, -0.5, 0.2> metric 1 offset 0.1 color_map { [0 rgb 0] [1 rgb 1] }",
        "crackle metric 3 scale 0.5 turbulence 0.2",
        "crackle solid color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } scale 0.4",
        "ripples color_map { [0 rgb 0] [1 rgb 1] } frequency 3 phase 0.2",
        "waves color_map { [0 rgb 0] [1 rgb <0, 1, 1>] } scale 0.5",
        "pigment_pattern { checker rgb 1, rgb 0.2 scale 0.5 } color_map { [0 rgb <1, 0, 0>] "
        "[1 rgb <0, 1, 0>] }",
        "pigment_pattern { bozo color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } scale 0.4",
        // Warps, among transforms in either order (each goes to the head of POV-Ray's chain),
        // with classic turbulence always last.
        "bozo warp { turbulence 0.5 } scale 0.5 color_map { [0 rgb 0] [1 rgb 1] }",
        "gradient x color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } scale 0.3 "
        "warp { turbulence <0.3, 0.1, 0> octaves 3 omega 0.6 lambda 2.5 } rotate 30*z "
        "turbulence 0.2",
        "checker rgb 1, rgb 0 scale 0.3 warp { repeat x*0.7 offset <0, 0.3, 0.1> flip <0, 1, 0> }"
        " translate 0.1",
        "spherical color_map { [0 rgb 0] [1 rgb 1] } warp { black_hole <0.2, 0.1, 0>, 1.5 "
        "falloff 3 strength 1.5 } scale 1.2",
        "onion color_map { [0 rgb 0] [1 rgb 1] } warp { black_hole <0.3, 0.3, 0.3>, 0.4 "
        "repeat <1, 1, 1> turbulence <0.2, 0.2, 0.2> inverse }",
        "marble warp { turbulence 0.3 } turbulence 0.5 color_map { [0 rgb 0] [1 rgb 1] }",
        "agate warp { repeat y*0.8 flip x } rotate 20*x warp { turbulence 0.1 } scale 0.9",
        // quilted: its defaults and its controls, a colour map, a scale.
        "quilted color_map { [0 rgb 0] [0.5 rgb <1, 0.5, 0>] } scale 0.4",
        "quilted control0 0.2 control1 -0.6 color_map { [0 rgb <0, 0, 1>] [0.6 rgb 1] } "
        "rotate 30*y",
    };
    return k;
}

// Each pigment body imported (with `opt`) and evaluated at 12 random points, and by POV-Ray
// 3.7 from a scene written in `dir` (so that the files the pigments name are found beside it):
// every channel within 1e-6. `prelude` (declarations the bodies use) opens both scenes.
void ExpectPigmentsMatchPovRay(const std::vector<std::string> &bodies,
                               const std::filesystem::path &dir, PovImportOptions opt = {},
                               const std::string &prelude = "") {
    const unsigned seed = 23;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2, 2);
    std::ostringstream pov;
    pov.precision(17);
    pov << "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n" << prelude;
    struct Sample {
        int pigment;
        Point3 p;
    };
    std::vector<Sample> samples;
    std::vector<std::shared_ptr<const PigmentDesc>> imported;
    for (size_t i = 0; i < bodies.size(); ++i) {
        const std::string &body = bodies[i];
        PovImportResult r = Import("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n" +
                                       prelude + "sphere { 0, 1 pigment { " + body + " } }\n",
                                   opt);
        ASSERT_TRUE(r.approximations.empty()) << body << ": " << r.approximations.front();
        imported.push_back(r.scene.objects.at(0).material->pigment);
        ASSERT_TRUE(imported.back()) << body;
        pov << "#declare P" << i << " = function { pigment { " << body << " } }\n";
        for (int k = 0; k < 12; ++k) {
            const Point3 p(u(rng), u(rng), u(rng));
            const int s = int(samples.size());
            samples.push_back({int(i), p});
            pov << "#declare C = P" << i << "(" << p.x << ", " << p.y << ", " << p.z << ");\n"
                << "#debug concat(\"S " << s
                << " \", vstr(3, <C.red, C.green, C.blue>, \" \", 0, 9), \" \", "
                   "str(C.filter, 0, 9), \" \", str(C.transmit, 0, 9), \"\\n\")\n";
        }
    }
    pov << "camera { location <0, 0, -1> look_at <0, 0, 0> }\n";
    std::ofstream(dir / "patterns.pov") << pov.str();
    PovRunOptions run;
    run.threads = 1;
    PovRunResult out =
        RunPovray((dir / "patterns.pov").string(), (dir / "out.png").string(), 1, 1, run);
    ASSERT_TRUE(out.Ok()) << out.message << "\n" << out.output.substr(0, 4000);
    std::map<int, std::array<double, 5>> got;
    std::istringstream lines(out.output);
    std::string line;
    while (std::getline(lines, line)) {
        const size_t at = line.find("S ");
        if (at == std::string::npos) continue;
        std::istringstream ls(line.substr(at + 2));
        int s;
        std::array<double, 5> c{};
        if (ls >> s >> c[0] >> c[1] >> c[2] >> c[3] >> c[4]) got[s] = c;
    }
    ASSERT_EQ(got.size(), samples.size()) << out.output.substr(0, 2000);
    for (size_t s = 0; s < samples.size(); ++s) {
        const Sample &sm = samples[s];
        const PigmentDesc &pig = *imported[size_t(sm.pigment)];
        const ColorFT c = PigmentColor(pig, pig.objectFromPattern.ApplyInversePoint(sm.p));
        const std::array<double, 5> have = {c.rgb.r, c.rgb.g, c.rgb.b, c.filter, c.transmit};
        for (int k = 0; k < 5; ++k)
            EXPECT_NEAR(have[size_t(k)], got[int(s)][size_t(k)], 1e-6)
                << "seed " << seed << ": " << bodies[size_t(sm.pigment)] << " at <" << sm.p.x
                << ", " << sm.p.y << ", " << sm.p.z << ">, channel " << k;
    }
}

// A fresh folder for a test's files, removed at the end.
struct TempDir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("zs_povpat_" + std::to_string(getpid()));
    TempDir() { std::filesystem::create_directories(path); }
    ~TempDir() { std::filesystem::remove_all(path); }
};

TEST(PovPattern, PigmentsMatchPovRay) {
    if (!zs::testing_util::HavePovray()) GTEST_SKIP() << "povray not on PATH";
    TempDir dir;
    ExpectPigmentsMatchPovRay(Pigments(), dir.path);
}

// Function patterns: expressions in x, y, z (wrapped above 1, negative values taken modulo 1
// by the wave), calling pattern functions (their values, waves and transforms included) and
// pigment functions by every member POV-Ray names; functions.inc's eval_pigment, which calls a
// pigment function while the scene is read; and average pigments, weighted or not.
TEST(PovPattern, FunctionAndAveragePigmentsMatchPovRay) {
    if (!zs::testing_util::HavePovray()) GTEST_SKIP() << "povray not on PATH";
    TempDir dir;
    const std::string prelude =
        "#include \"functions.inc\"\n"
        "#declare Wood = function { pattern { wood turbulence 0.05 scale 0.3 } }\n"
        "#declare Gran = function { pattern { granite scale 2 } }\n"
        "#declare Check = function { pattern { checker scale 0.4 } }\n"
        "#declare Hex = function { pattern { hexagon scale 0.3 } }\n"
        "#declare Waved = function { pattern { gradient x sine_wave frequency 2 } }\n"
        "#declare Pig = function { pigment { bozo color_map { [0 rgbft <1, 0, 0, 0.2, 0.1>] "
        "[1 rgbft <0, 0.5, 1, 0, 0.4>] } scale 0.5 } }\n"
        "#declare Plain = function { pigment { rgb <0.2, 0.4, 0.6> } }\n"
        "#declare Near = eval_pigment(pigment { bozo scale 0.3 }, <0.1, 0.2, 0.3>);\n"
        "#declare NearRed = Near.red;\n"
        "#declare Twice = function(a, b, c) { Wood(a, b, c) * 2 + Gran(c, b, a) }\n";
    ExpectPigmentsMatchPovRay(
        {
            "function { x * y + z } color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] }",
            "function { 0.5 * Wood(x, y, z) + 0.5 * Gran(3 * x, y, z) } "
            "color_map { [0 rgb 1] [0.7 rgb <0.9, 0.8, 0.3>] [1 rgb <1, 0.6, 0.3>] }",
            "function { Check(x, y, z) * 0.5 + Waved(x, y, z) * 0.5 } scale 0.7",
            "function { Hex(x, y, z) * 0.4 } color_map { [0 rgb 0] [1 rgb <1, 0, 1>] }",
            "function { Pig(x, y, z).red + Pig(x, y, z).gray } color_map { [0 rgb 0] [1 rgb 1] }",
            "function { Pig(x, y, z).x * Pig(y, z, x).y + Pig(x, x, z).z } rotate 20*y",
            "function { Pig(x, y, z).filter + Pig(x, y, z).transmit + Pig(x, y, z).t } "
            "color_map { [0 rgb <0, 0, 1>] [1 rgb <1, 1, 0>] }",
            "function { Plain(x, y, z).green + NearRed } color_map { [0 rgb 0] [1 rgb 1] }",
            "function { Twice(x, y, z) } frequency 3 color_map { [0 rgb 0] [1 rgb 1] }",
            "function { -x * 0.7 } color_map { [0 rgb 0] [1 rgb <0, 1, 0>] } turbulence 0.2",
            "average pigment_map { [1 checker rgb 1, rgb 0] [2 rgbf <1, 0, 0, 0.5>] "
            "[0.5 bozo scale 0.3] }",
            "average pigment_map { [function { abs(x) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]"
            " [gradient y color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }] } scale 0.8",
        },
        dir.path, {}, prelude);
}

// Image maps: zeroset's own 8-bit RGBA and 16-bit grey PNGs (stored samples chosen at random),
// through every map type, interpolation, once, filter and transmit all, repeat and offset, the
// file's gamma named or not, under a pigment's transforms and turbulence.
TEST(PovPattern, ImageMapsMatchPovRay) {
    if (!zs::testing_util::HavePovray()) GTEST_SKIP() << "povray not on PATH";
    TempDir dir;
    std::mt19937 rng(5);
    // sRGB (an sRGB chunk) or linear (a gAMA chunk of 1): POV-Ray decodes by either.
    auto image = [&](const char *name, int w, int h, int channels, bool sixteen, bool srgb) {
        StoredImage s;
        if (srgb) s.colorSpace = "sRGB";
        s.width = w, s.height = h, s.channels = channels;
        s.sampleType = sixteen ? "uint16" : "uint8";
        s.sampleBytes = sixteen ? 2 : 1;
        s.bytes.resize(size_t(w * h * channels * s.sampleBytes));
        for (auto &b : s.bytes) b = std::uint8_t(rng() & 0xFF);
        ASSERT_EQ(WriteStoredPng((dir.path / name).string(), s), "");
    };
    image("rgba.png", 6, 4, 4, false, true);
    image("grey16.png", 5, 3, 1, true, false);
    image("rgb.png", 4, 4, 3, false, true);
    PovImportOptions opt;
    opt.includePaths = {dir.path.string()};
    ExpectPigmentsMatchPovRay(
        {
            "image_map { png \"rgba.png\" }",
            "image_map { png \"rgba.png\" interpolate 2 } scale 0.7",
            "image_map { \"rgba.png\" map_type 1 interpolate 4 }",
            "image_map { png \"rgb.png\" map_type 2 once interpolate 3 } scale <1, 2, 1>",
            "image_map { png \"rgba.png\" map_type 5 filter all 0.3 transmit all 0.2 }",
            "image_map { png \"grey16.png\" gamma 2.2 repeat <2, 3> offset <0.25, 0.5> }",
            "image_map { png \"grey16.png\" once interpolate 2 } translate <-0.3, -0.2, 0>",
            "image_map { png \"rgb.png\" gamma srgb interpolate 2 } turbulence 0.2 rotate 30*z",
        },
        dir.path, opt);
}

}  // namespace
}  // namespace zs::povtest
