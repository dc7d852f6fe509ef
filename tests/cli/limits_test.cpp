// Bounded work and file safety end to end (docs/limits.md): every limit refuses with a message
// naming it, a non-zero exit and no output file; -o never overwrites the input; #include stays in
// its search path; paths with spaces and non-ASCII characters work.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/cli/run_zeroset.h"
#include "tests/povray_available.h"
#include "tests/test_output.h"

namespace {

namespace fs = std::filesystem;

using zs::test::RunResult;
using zs::test::RunZeroset;

std::string Q(const fs::path &p) { return "'" + p.string() + "'"; }

fs::path Dir(const std::string &name) { return zs::FreshTestOutputDir("limits", name); }

void Write(const fs::path &p, const std::string &text) { std::ofstream(p) << text; }
std::string Read(const fs::path &p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool Has(const RunResult &r, const std::string &s) { return r.output.find(s) != std::string::npos; }

const char *kYamlHead =
    "zeroset: 1\ncamera: {location: [0, 0, -5], look_at: [0, 0, 0]}\n"
    "lights: [{position: [5, 5, -5]}]\nobjects:\n";
const char *kPovHead = "camera{location <0,0,-5> look_at 0}\nlight_source{<5,5,-5> rgb 1}\n";

std::string Repeat(const std::string &s, int n) {
    std::string r;
    for (int i = 0; i < n; ++i) r += s;
    return r;
}

// Renders `scene` (in d) to d/out.png with extra options; the image is small.
RunResult Render(const fs::path &d, const std::string &scene, const std::string &extra = "") {
    return RunZeroset("render " + Q(d / scene) + " -o " + Q(d / "out.png") +
                      " --width 24 --height 16 -q " + extra);
}

// The refusal every limit shares: exit 1, the message and the limit's name, no image.
void ExpectRefused(const RunResult &r, const fs::path &d, const std::string &where,
                   const std::string &limit) {
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(Has(r, where)) << r.output;
    EXPECT_TRUE(Has(r, "error:")) << r.output;
    EXPECT_TRUE(Has(r, limit)) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.png"));
}

// ---- limits ------------------------------------------------------------------------------------

TEST(CliLimits, TenThousandNestedYamlUnionsNameTheParsersLimit) {
    fs::path d = Dir("yaml_nest");
    const int n = 10000;
    Write(d / "s.yaml", std::string(kYamlHead) + "  - " + Repeat("{union: [", n) +
                            "{sphere: {radius: 1}}" + Repeat("]}", n) + "\n");
    RunResult r = Render(d, "s.yaml");
    ExpectRefused(r, d, "s.yaml:", "the YAML parser's limit");
    r = RunZeroset("import " + Q(d / "s.yaml") + " -o " + Q(d / "out.json"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(Has(r, "the YAML parser's limit")) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.json"));
}

TEST(CliLimits, TenThousandNestedSdlUnionsAreRefused) {
    fs::path d = Dir("sdl_nest");
    Write(d / "s.pov", std::string(kPovHead) + Repeat("union{", 10000) + "sphere{0,1}" +
                           Repeat("}", 10000) + "\n");
    ExpectRefused(Render(d, "s.pov"), d, "s.pov:3:", "sdl_nesting");
    RunResult r = RunZeroset("export " + Q(d / "s.pov") + " -o " + Q(d / "out.pov"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.pov"));
}

TEST(CliLimits, DeclaredObjectsWrappedInALoopHitTheCsgDepth) {
    // No textual nesting at all: only the CSG depth check stops this.
    fs::path d = Dir("sdl_loop_nest");
    Write(d / "s.pov", std::string(kPovHead) +
                           "#declare A = sphere{0,1}\n#declare I = 0;\n#while (I < 10000)\n"
                           "  #declare A = union{object{A} sphere{x,0.1}}\n"
                           "  #declare I = I + 1;\n#end\nobject{A}\n");
    ExpectRefused(Render(d, "s.pov"), d, "s.pov:6:", "csg_depth = 1000");
    RunResult r = RunZeroset("import " + Q(d / "s.pov") + " -o " + Q(d / "out.yaml"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.yaml"));
}

TEST(CliLimits, CsgDepthCanBeChanged) {
    fs::path d = Dir("csg_depth");
    Write(d / "s.pov",
          std::string(kPovHead) + Repeat("union{", 30) + "sphere{0,1}" + Repeat("}", 30) + "\n");
    ExpectRefused(Render(d, "s.pov", "--limit csg_depth=20"), d,
                  "s.pov:3:", "limit csg_depth = 20");
    RunResult r = Render(d, "s.pov");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "out.png"));
}

TEST(CliLimits, ImageSize) {
    fs::path d = Dir("image");
    Write(d / "s.yaml", std::string(kYamlHead) + "  - sphere: {radius: 1}\n");
    RunResult r = RunZeroset("render " + Q(d / "s.yaml") + " -o " + Q(d / "out.png") +
                             " --width 20000 --height 10 -q");
    ExpectRefused(r, d, "20000x10", "image_side = 16384");
    r = RunZeroset("render " + Q(d / "s.yaml") + " -o " + Q(d / "out.png") +
                   " --width 10000 --height 10001 -q");
    ExpectRefused(r, d, "10000x10001", "image_pixels = 100000000");
    r = Render(d, "s.yaml", "--limit image_pixels=100");
    ExpectRefused(r, d, "24x16", "image_pixels = 100");
    r = RunZeroset("compare " + Q(d / "s.yaml") + " --width 20000 --height 10");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_TRUE(Has(r, "image_side")) << r.output;
    // In the file too, at its place.
    Write(d / "big.yaml", "zeroset: 1\nsettings: {width: 30000}\n" +
                              std::string(kYamlHead).substr(11) + "  - sphere: {radius: 1}\n");
    ExpectRefused(Render(d, "big.yaml", ""), d, "big.yaml:2:", "width must be in 1..16384");
}

TEST(CliLimits, ObjectCount) {
    fs::path d = Dir("objects");
    Write(d / "s.yaml", std::string(kYamlHead) + Repeat("  - sphere: {radius: 1}\n", 12));
    ExpectRefused(Render(d, "s.yaml", "--limit objects=10"), d, "s.yaml:", "limit objects = 10");
    EXPECT_EQ(Render(d, "s.yaml").status, 0);
}

TEST(CliLimits, ExpressionSize) {
    fs::path d = Dir("expr");
    std::string f = "x";
    for (int i = 0; i < 30; ++i) f += " + y*z";
    Write(d / "s.yaml", std::string(kYamlHead) + "  - isosurface: {function: \"" + f +
                            " - 1\", contained_by: [[-1,-1,-1],[1,1,1]]}\n");
    ExpectRefused(Render(d, "s.yaml", "--limit expr_nodes=50"), d,
                  "s.yaml:5:", "limit expr_nodes = 50");
    // A chain is as deep as it is long: 5000 terms exceed the tree height, no stack overflow.
    std::string chain = "x";
    for (int i = 0; i < 5000; ++i) chain += "+x";
    Write(d / "chain.yaml", std::string(kYamlHead) + "  - isosurface: {function: \"" + chain +
                                "\", contained_by: [[-1,-1,-1],[1,1,1]]}\n");
    ExpectRefused(Render(d, "chain.yaml"), d, "chain.yaml:5:", "expression tree deeper than 1000");
}

TEST(CliLimits, SdlFunctionInliningGrowth) {
    // Each function calls the previous twice: the text doubles per level.
    fs::path d = Dir("inline");
    std::string s = std::string(kPovHead) + "#declare F0 = function(x,y,z){x}\n";
    for (int i = 1; i <= 20; ++i)
        s += "#declare F" + std::to_string(i) + " = function(x,y,z){F" + std::to_string(i - 1) +
             "(x,y,z)+F" + std::to_string(i - 1) + "(y,x,z)}\n";
    s += "isosurface{function{F20(x,y,z) - y} contained_by{box{-2,2}}}\n";
    Write(d / "s.pov", s);
    ExpectRefused(Render(d, "s.pov", "--limit expr_nodes=1000"), d, "s.pov:", "expr_nodes");
}

TEST(CliLimits, SdlLoopsAndMacros) {
    fs::path d = Dir("sdl_loop");
    Write(d / "loop.pov", std::string(kPovHead) +
                              "#declare I = 0;\n#while (I < 100)\n#declare I = I + 1;\n#end\n"
                              "sphere{0,1}\n");
    ExpectRefused(Render(d, "loop.pov", "--limit sdl_loop=10"), d,
                  "loop.pov:4:", "limit sdl_loop = 10");
    EXPECT_EQ(Render(d, "loop.pov").status, 0);
    fs::remove(d / "out.png");
    Write(d / "macro.pov", std::string(kPovHead) + "#macro M(N) M(N + 1) #end\nM(0)\n");
    ExpectRefused(Render(d, "macro.pov"), d, "macro.pov:", "limit sdl_macro_depth = 200");
    Write(d / "forever.pov", std::string(kPovHead) + "#while (1)\n#end\nsphere{0,1}\n");
    ExpectRefused(Render(d, "forever.pov"), d, "forever.pov:3:", "sdl_loop");
}

TEST(CliLimits, MeshAndBlobSizes) {
    fs::path d = Dir("mesh_blob");
    Write(d / "mesh.yaml",
          std::string(kYamlHead) +
              "  - mesh:\n      vertices: [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"
              "      triangles: [[0, 1, 2], [0, 2, 3], [1, 3, 2]]\n");
    ExpectRefused(Render(d, "mesh.yaml", "--limit mesh_triangles=2"), d,
                  "mesh.yaml:5:", "limit mesh_triangles = 2");
    Write(d / "blob.yaml", std::string(kYamlHead) +
                               "  - blob:\n      threshold: 0.5\n      components:\n"
                               "        - { point: [-0.5, 0, 0], radius: 1, strength: 1 }\n"
                               "        - { point: [0.5, 0, 0], radius: 1, strength: 1 }\n"
                               "        - { point: [0, 0.5, 0], radius: 1, strength: 1 }\n");
    ExpectRefused(Render(d, "blob.yaml", "--limit blob_components=2"), d,
                  "blob.yaml:5:", "limit blob_components = 2");
}

TEST(CliLimits, BadLimitOptions) {
    fs::path d = Dir("bad_option");
    Write(d / "s.yaml", std::string(kYamlHead) + "  - sphere: {radius: 1}\n");
    RunResult r = Render(d, "s.yaml", "--limit csgdepth=3");
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(Has(r, "unknown limit 'csgdepth'") && Has(r, "csg_depth")) << r.output;
    r = Render(d, "s.yaml", "--limit iso_depth=61");
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(Has(r, "iso_depth expects an integer in 1..60")) << r.output;
    r = Render(d, "s.yaml", "--limit objects");
    EXPECT_NE(r.status, 0);
    EXPECT_TRUE(Has(r, "NAME=VALUE")) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.png"));
}

TEST(CliLimits, IsosurfaceSubdivisionLimitIsCountedAndWarned) {
    // F is 0 on the whole box (a plateau at the threshold): no piece is ever decided, so every
    // ray that enters runs into the limit, and the render still ends.
    fs::path d = Dir("iso");
    Write(d / "s.pov", std::string(kPovHead) +
                           "isosurface{function{0*x} contained_by{box{-1,1}} threshold 0}\n");
    RunResult r = Render(d, "s.pov", "--limit iso_depth=12 --limit iso_pieces=50");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "out.png"));
    EXPECT_TRUE(Has(r,
                    "rays hit the isosurface subdivision limit (iso_depth = 12, "
                    "iso_pieces = 50)"))
        << r.output;
    // A plain sphere never reaches it.
    Write(d / "ok.pov", std::string(kPovHead) +
                            "isosurface{function{x*x+y*y+z*z-1+0.1*sin(9*x)} "
                            "contained_by{box{-2,2}}}\n");
    r = Render(d, "ok.pov");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_FALSE(Has(r, "subdivision limit")) << r.output;
}

// ---- files -------------------------------------------------------------------------------------

TEST(CliLimits, OutputNeverOverwritesTheInput) {
    fs::path d = Dir("same_file");
    const std::string scene = std::string(kYamlHead) + "  - sphere: {radius: 1}\n";
    Write(d / "s.yaml", scene);
    fs::create_symlink(d / "s.yaml", d / "link.yaml");
    fs::create_hard_link(d / "s.yaml", d / "hard.yaml");
    fs::create_directories(d / "sub");
    for (std::string cmd : {"render", "export", "import"})
        for (fs::path out :
             {d / "s.yaml", d / "sub/../s.yaml", d / "./link.yaml", d / "hard.yaml"}) {
            RunResult r = RunZeroset(cmd + " " + Q(d / "s.yaml") + " -o " + Q(out) +
                                     (cmd == "export" ? "" : " -q"));
            EXPECT_EQ(r.status, 1) << cmd << " " << out << ": " << r.output;
            EXPECT_TRUE(Has(r, "refusing to overwrite the input scene")) << r.output;
            EXPECT_EQ(Read(d / "s.yaml"), scene);
        }
    // The render's depth output beside it counts too (a native scene may have any extension).
    Write(d / "o.depth.png", scene);
    RunResult r = RunZeroset("render " + Q(d / "o.depth.png") + " -o " + Q(d / "o.png") +
                             " --aov depth --width 24 --height 16 -q");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(Has(r, "refusing to overwrite the input scene")) << r.output;
    EXPECT_EQ(Read(d / "o.depth.png"), scene);
    EXPECT_FALSE(fs::exists(d / "o.png"));
}

TEST(CliLimits, OutputRefusesAFolder) {
    fs::path d = Dir("folder");
    Write(d / "s.yaml", std::string(kYamlHead) + "  - sphere: {radius: 1}\n");
    fs::create_directories(d / "out.png");
    RunResult r = RunZeroset("render " + Q(d / "s.yaml") + " -o " + Q(d / "out.png") + " -q");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(Has(r, "is a folder")) << r.output;
    for (std::string cmd : {"export", "import"}) {
        r = RunZeroset(cmd + " " + Q(d / "s.yaml") + " -o " + Q(d));
        EXPECT_EQ(r.status, 1) << cmd << ": " << r.output;
        EXPECT_TRUE(Has(r, "is a folder")) << r.output;
    }
    EXPECT_TRUE(fs::is_directory(d / "out.png"));
    EXPECT_TRUE(fs::is_empty(d / "out.png"));
}

TEST(CliLimits, IncludeStaysInItsSearchPath) {
    fs::path d = Dir("include");
    fs::create_directories(d / "scene");
    Write(d / "outside.inc", "sphere{0,1}\n");
    Write(d / "scene/inside.inc", "sphere{0,1}\n");
    fs::create_symlink(d / "outside.inc", d / "scene/link.inc");
    auto scene = [&](const std::string &name) {
        Write(d / "scene/s.pov", std::string(kPovHead) + "#include \"" + name + "\"\n");
        return RunZeroset("render " + Q(d / "scene/s.pov") + " -o " + Q(d / "out.png") +
                          " --width 24 --height 16 -q");
    };
    EXPECT_EQ(scene("inside.inc").status, 0);
    fs::remove(d / "out.png");
    for (std::string bad : {std::string("../outside.inc"), std::string("link.inc"),
                            (d / "outside.inc").string(), std::string("/etc/passwd")}) {
        RunResult r = scene(bad);
        EXPECT_EQ(r.status, 1) << bad << ": " << r.output;
        EXPECT_TRUE(Has(r, "s.pov:3:1: error: cannot include")) << r.output;
        EXPECT_TRUE(Has(r, "search path")) << r.output;
        EXPECT_FALSE(fs::exists(d / "out.png"));
    }
    // -L adds a folder to the search path.
    Write(d / "scene/s.pov", std::string(kPovHead) + "#include \"outside.inc\"\n");
    RunResult r = RunZeroset("render " + Q(d / "scene/s.pov") + " -L " + Q(d) + " -o " +
                             Q(d / "out.png") + " --width 24 --height 16 -q");
    EXPECT_EQ(r.status, 0) << r.output;
}

TEST(CliLimits, FileDirectivesAreRefused) {
    fs::path d = Dir("fileio");
    for (std::string directive :
         {"#fopen F \"x.txt\" write", "#write (F, \"a\")", "#read (F, V)", "#fclose F"}) {
        Write(d / "s.pov", std::string(kPovHead) + "sphere{0,1}\n" + directive + "\n");
        RunResult r = Render(d, "s.pov");
        ExpectRefused(r, d, "s.pov:4:1: error: #", "file input and output are refused");
        EXPECT_FALSE(fs::exists(d / "x.txt"));
    }
}

TEST(CliLimits, PathsWithSpacesAndNonAscii) {
    fs::path d = Dir("paths") / "a folder ü" / "ñ ä";
    fs::create_directories(d);
    Write(d / "scène 1.yaml", std::string(kYamlHead) + "  - sphere: {radius: 1}\n");
    Write(d / "inc ö.inc", "sphere{0,1}\n");
    Write(d / "scène 2.pov", std::string(kPovHead) + "#include \"inc ö.inc\"\n");
    RunResult r = RunZeroset("render " + Q(d / "scène 1.yaml") + " -o " + Q(d / "bild ü.png") +
                             " --width 24 --height 16 -q --aov depth");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "bild ü.png"));
    EXPECT_TRUE(fs::exists(d / "bild ü.depth.png"));
    r = RunZeroset("render " + Q(d / "scène 2.pov") + " -o " + Q(d / "bild 2.png") +
                   " --width 24 --height 16 -q");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "bild 2.png"));
    r = RunZeroset("export " + Q(d / "scène 2.pov") + " -o " + Q(d / "export ü.pov"));
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "export ü.pov"));
    r = RunZeroset("import " + Q(d / "scène 2.pov") + " -o " + Q(d / "import ü.yaml") + " -q");
    EXPECT_EQ(r.status, 0) << r.output;
    r = RunZeroset("render " + Q(d / "import ü.yaml") + " -o " + Q(d / "bild 3.png") +
                   " --width 24 --height 16 -q");
    EXPECT_EQ(r.status, 0) << r.output;
    // A bad scene under such a name is located by its name.
    Write(d / "kaputt ü.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: -1}\n");
    r = RunZeroset("render " + Q(d / "kaputt ü.yaml") + " -o " + Q(d / "nie.png") + " -q");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_TRUE(Has(r, "kaputt ü.yaml:3:")) << r.output;
    EXPECT_FALSE(fs::exists(d / "nie.png"));
}

TEST(CliLimits, CompareReportStaysInItsFolder) {
    if (!zs::testing_util::HavePovray()) GTEST_SKIP() << "povray is not on PATH";
    fs::path d = Dir("compare") / "sp ace ü";
    fs::create_directories(d);
    Write(d / "scène.yaml", std::string(kYamlHead) + "  - sphere: {radius: 1}\n");
    RunResult r =
        RunZeroset("compare " + Q(d / "scène.yaml") + " --width 24 --height 16 --report " +
                   Q(d / "rapport ü") + " --threads 1");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "rapport ü/report.html"));
    // Nothing beside the scene and the report folder.
    int entries = 0;
    for (const auto &e : fs::directory_iterator(d)) {
        ++entries;
        EXPECT_TRUE(e.path().filename() == "scène.yaml" || e.path().filename() == "rapport ü")
            << e.path();
    }
    EXPECT_EQ(entries, 2);
    for (const auto &e : fs::recursive_directory_iterator(d / "rapport ü"))
        EXPECT_TRUE(e.is_regular_file()) << e.path();
}

}  // namespace
