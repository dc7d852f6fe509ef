// importers/pov against a live POV-Ray 3.7 (skipped when `povray` is not on PATH):
//  - the #debug text of small SDL programs is identical to what POV-Ray prints;
//  - .pov -> import -> native YAML -> read back -> ExportPov -> render: the re-export draws the
//    same pixels as the original.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/render/image_io.h"
#include "exporters/native/native_exporter.h"
#include "exporters/pov/pov_exporter.h"
#include "importers/native/native_importer.h"
#include "system/povray_runner.h"
#include "tests/importers/pov_test_util.h"

namespace zs {
namespace {

using povtest::HavePovray;
using povtest::TempDir;

#define REQUIRE_POVRAY() \
    if (!HavePovray()) GTEST_SKIP() << "povray not on PATH (apt-get install povray)"

// The text between "BEGIN\n" and "END\n" (POV-Ray's console has other lines around it). POV-Ray
// prints its status banners ("==== [Parsing...] ===...") from another thread, so one can land
// between the markers: those lines are dropped.
std::string Between(const std::string &s) {
    size_t b = s.find("BEGIN\n");
    if (b == std::string::npos) return "<no BEGIN in>\n" + s;
    b += 6;
    size_t e = s.find("END\n", b);
    if (e == std::string::npos) return "<no END in>\n" + s;
    std::string kept;
    size_t at = b;
    while (at < e) {
        size_t nl = s.find('\n', at);
        if (nl == std::string::npos || nl >= e) nl = e - 1;
        std::string line = s.substr(at, nl - at + 1);
        if (line.rfind("==== [", 0) != 0) kept += line;
        at = nl + 1;
    }
    return kept;
}

// Runs `text` through the importer and through povray; expects the same #debug text.
void ExpectSameDebug(const std::string &name, const std::string &text) {
    SCOPED_TRACE(name);
    TempDir dir("dbg");
    const std::string pov = dir.Write(name + ".pov", text);
    std::string ours;
    PovImportOptions opt;
    opt.width = 8;
    opt.height = 8;
    opt.debugOut = [&ours](const std::string &s) { ours += s; };
    try {
        LoadPovScene(pov, opt);
    } catch (const SceneError &e) {
        FAIL() << "the importer failed: " << e.what();
    }
    PovRunOptions ro;
    ro.threads = 1;
    PovRunResult run = RunPovray(pov, (dir.path / (name + ".png")).string(), 8, 8, ro);
    ASSERT_TRUE(run.Ok()) << run.message << "\n" << run.output;
    EXPECT_EQ(Between(ours), Between(run.output)) << "povray printed:\n" << run.output;
}

TEST(PovImport, DebugMatchesPovrayNumbersAndStrings) {
    REQUIRE_POVRAY();
    ExpectSameDebug("numbers", R"(#version 3.7;
#debug "BEGIN\n"
#declare V = vrotate(<1, 2, 3>, <10, 20, 30>);
#debug concat(vstr(3, V, ", ", 0, 5), "\n")
#debug concat(str(-1.5, 8, 3), "|", str(2/3, 0, -1), "|", str(123.456, -10, 2), "\n")
#debug concat(str(mod(-7, 3), 0, 3), " ", str(int(-0.5), 0, 0), " ", str(floor(-0.5), 0, 0), "\n")
#debug concat(str(sin(pi/6), 0, 9), " ", str(cos(radians(60)), 0, 9), " ", str(tan(1), 0, 9), "\n")
#debug concat(str(asin(0.5), 0, 9), " ", str(acos(0.5), 0, 9), " ", str(atan(2), 0, 9), "\n")
#debug concat(str(vlength(vcross(x, y) + 2*z), 0, 3), " ", str(vdot(V, V), 0, 6), "\n")
#debug concat(substr("abcdef", 2, 3), strupr(" mixed Case "), str(strlen(""), 0, 0), "\n")
#debug concat(str(asc("A"), 0, 0), " ", str(val("12.5e1"), 0, 1), " ", chr(asc("a") + 1), "\n")
#debug concat(str(strcmp("abc", "abd"), 0, 0), " ", str((1 < 2), 0, 0), str((2 <= 2), 0, 0),
              str((3 != 3), 0, 0), str((1 ? 5 : 6), 0, 0), "\n")
#debug "END\n"
sphere { 0, 1 }
)");
}

TEST(PovImport, DebugMatchesPovrayLoopsAndMacros) {
    REQUIRE_POVRAY();
    ExpectSameDebug("loops", R"(#version 3.7;
#debug "BEGIN\n"
#macro Fib(N) #if (N < 2) N #else Fib(N-1) + Fib(N-2) #end #end
#for (I, 0, 10) #debug concat(str(Fib(I), 0, 0), " ") #end
#debug "\n"
#declare A = array[4] { 3, 1, 4, 1 };
#declare I = 0;
#while (I < dimension_size(A, 1))
  #switch (A[I])
    #case (1) #debug "one " #break
    #range (2, 3) #debug "two-three " #break
    #else #debug concat("other:", str(A[I], 0, 0), " ")
  #end
  #declare I = I + 1;
#end
#debug "\n"
#macro Swap(P, Q) #local T = P; #declare P = Q; #declare Q = T; #end
#declare M = 1; #declare N = 2;
Swap(M, N)
#debug concat(str(M, 0, 0), " ", str(N, 0, 0), "\n")
#for (J, 5, -5, -2.5) #debug concat(str(J, 0, 1), ";") #end
#debug "\n"
#debug "END\n"
sphere { 0, 1 }
)");
}

TEST(PovImport, DebugMatchesPovrayRandAndIncludes) {
    REQUIRE_POVRAY();
    ExpectSameDebug("rand", R"(#version 3.7;
#include "colors.inc"
#include "math.inc"
#debug "BEGIN\n"
#declare S = seed(12345);
#for (I, 1, 6) #debug concat(str(rand(S), 0, 6), " ") #end
#debug "\n"
#debug concat(vstr(3, Orange, ",", 0, 4), " ", vstr(3, Gray50 * 2, ",", 0, 4), "\n")
#debug concat(str(even(4), 0, 0), str(odd(4), 0, 0), " ", str(max3(1, 5, 2), 0, 0), "\n")
#debug "END\n"
sphere { 0, 1 }
)");
}

TEST(PovImport, DebugMatchesPovrayArraysAndScopes) {
    REQUIRE_POVRAY();
    ExpectSameDebug("arrays", R"(#version 3.7;
#debug "BEGIN\n"
#declare G = array[2][2][2];
#for (I, 0, 1) #for (J, 0, 1) #for (K, 0, 1)
  #declare G[I][J][K] = 4*I + 2*J + K;
#end #end #end
#debug concat(str(G[1][0][1], 0, 0), " ", str(dimensions(G), 0, 0), " ",
              str(dimension_size(G, 3), 0, 0), "\n")
#declare X = 10;
#macro Outer() #local X = 20; Inner() #debug concat("outer sees ", str(X, 0, 0), "\n") #end
#macro Inner() #declare X = X + 1; #debug concat("inner sees ", str(X, 0, 0), "\n") #end
Outer()
#debug concat("global ", str(X, 0, 0), "\n")
#ifdef (X) #undef X #end
#debug concat(str(defined(X), 0, 0), "\n")
#debug "END\n"
sphere { 0, 1 }
)");
}

// ---- round trip ------------------------------------------------------------------------------

struct RenderedImage {
    PovRunResult run;
    Image image;
};

RenderedImage RenderPov(const std::string &pov, const std::string &png, int w, int h) {
    RenderedImage r;
    PovRunOptions ro;
    ro.threads = 1;
    r.run = RunPovray(pov, png, w, h, ro);
    if (r.run.Ok()) {
        std::string err;
        EXPECT_TRUE(ReadImage(png, &r.image, &err)) << err;
    }
    return r;
}

// The original and its re-export, both rendered by POV-Ray at 64x48: the largest difference
// of any channel, in 8-bit steps.
int RoundTripMaxDiff(const std::string &name, const std::string &text) {
    TempDir dir("rt");
    const std::string orig = dir.Write(name + ".pov", text);
    PovImportOptions opt;
    opt.width = 64;
    opt.height = 48;
    PovImportResult imp = LoadPovScene(orig, opt);
    // Through the native format, as `zeroset import` writes it and `zeroset export` reads it.
    const std::string yaml = dir.Write(name + ".yaml", WriteNativeScene(imp.scene));
    PovExportOptions eo;
    eo.width = 64;
    eo.height = 48;
    const std::string back = dir.Write(name + "_export.pov", ExportPov(LoadNativeScene(yaml), eo));
    RenderedImage a = RenderPov(orig, (dir.path / (name + ".png")).string(), 64, 48);
    RenderedImage b = RenderPov(back, (dir.path / (name + "_export.png")).string(), 64, 48);
    if (!a.run.Ok() || !b.run.Ok()) {
        ADD_FAILURE() << "povray failed:\n" << a.run.output << "\n" << b.run.output;
        return 999;
    }
    if (a.image.width != b.image.width || a.image.height != b.image.height ||
        a.image.channels != b.image.channels) {
        ADD_FAILURE() << "image sizes differ";
        return 999;
    }
    int worst = 0, wx = 0, wy = 0;
    long differing = 0;
    for (int y = 0; y < a.image.height; ++y)
        for (int x = 0; x < a.image.width; ++x) {
            bool differs = false;
            for (int c = 0; c < std::min(a.image.channels, 3); ++c) {
                int d =
                    int(std::lround(std::fabs(a.image.At(x, y)[c] - b.image.At(x, y)[c]) * 255));
                if (d > worst) worst = d, wx = x, wy = y;
                differs |= d > 0;
            }
            differing += differs;
        }
    // A non-black image: the scene drew something.
    double sum = 0;
    for (float v : a.image.pixels) sum += v;
    EXPECT_GT(sum, 1.0) << name << ": the original rendered black";
    if (worst > 0)
        std::cerr << name << ": " << differing << " pixels differ, worst " << worst << "/255 at ("
                  << wx << ", " << wy << ")\n";
    return worst;
}

constexpr const char *kRoundTripHeader = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 50 right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 3, -2> color rgb <0.4, 0.4, 0.5> }
background { color rgb <0.1, 0.15, 0.2> }
)";

TEST(PovImport, RoundTripPrimitivesRenderIdentically) {
    REQUIRE_POVRAY();
    const std::string scene = std::string(kRoundTripHeader) + R"(
plane { y, -1 pigment { rgb <0.6, 0.6, 0.5> } finish { ambient 0.2 diffuse 0.7 } }
sphere { <-2, 0, 0>, 0.8 pigment { rgb <1, 0.2, 0.1> } finish { phong 0.6 phong_size 30 } }
box { <-0.5, -1, -0.5>, <0.5, 0, 0.5> rotate y*30 translate <0, 0, 1>
      pigment { rgb <0.2, 0.8, 0.3> } finish { specular 0.4 roughness 0.03 } }
torus { 0.7, 0.25 rotate x*60 translate <2, 0.2, 0> pigment { color red 0.3 green 0.3 blue 1 } }
quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -0.16 translate <0, 1.2, -1>
          pigment { rgb <1, 1, 0> } }
)";
    EXPECT_EQ(RoundTripMaxDiff("primitives", scene), 0);
}

TEST(PovImport, RoundTripPolysBlobsSuperellipsoidsCsgRenderIdentically) {
    REQUIRE_POVRAY();
    std::string quartic = "quartic { <1";  // x^4 + y^4 + z^4 - 0.5: a rounded cube
    for (int n = 2; n <= 35; ++n) {
        const bool y4 = n == 21, z4 = n == 31, c = n == 35;
        quartic += y4 || z4 ? ", 1" : c ? ", -0.5" : ", 0";
    }
    quartic += "> sturm scale 0.6 translate <-2, 0, 0> pigment { rgb <0.9, 0.5, 0.1> } }\n";
    const std::string scene = std::string(kRoundTripHeader) + quartic + R"(
blob { threshold 0.5
  sphere { <-0.3, 0, 0>, 0.8, 1 } sphere { <0.3, 0.2, 0>, 0.8, 1 }
  cylinder { <0, -0.5, 0>, <0, 0.6, 0>, 0.3, 1 }
  pigment { rgb <0.3, 0.6, 1> } finish { phong 0.5 } }
superellipsoid { <0.3, 0.6> scale 0.6 translate <2, 0, 0> pigment { rgb <0.8, 0.2, 0.8> } }
difference {
  box { -0.5, 0.5 }
  sphere { 0, 0.65 }
  rotate <20, 30, 0> translate <0, 1.3, 0.5>
  pigment { rgb <0.9, 0.9, 0.9> } finish { ambient 0.15 diffuse 0.75 }
}
intersection { sphere { 0, 0.5 } plane { y, 0 } translate <1.2, 1.2, -1> pigment { rgb x } }
union { sphere { <-1.2, 1.2, -1>, 0.3 } sphere { <-0.8, 1.2, -1>, 0.3 }
        pigment { rgb <0, 1, 1> } }
)";
    EXPECT_EQ(RoundTripMaxDiff("polys_blobs_csg", scene), 0);
}

}  // namespace
}  // namespace zs
