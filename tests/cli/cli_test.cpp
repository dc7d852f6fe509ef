// The zeroset executable end to end: exit codes, messages, and no partial output on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "tests/cli/run_zeroset.h"
#include "tests/povray_available.h"
#include "tests/test_output.h"

namespace {

namespace fs = std::filesystem;

using zs::test::RunResult;
using zs::test::RunZeroset;

fs::path TempDir(const std::string &name) { return zs::FreshTestOutputDir("cli", name); }

void WriteFile(const fs::path &p, const std::string &text) { std::ofstream(p) << text; }

TEST(Cli, HelpExitsZero) {
    RunResult r = RunZeroset("--help");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("render"), std::string::npos) << r.output;
    r = RunZeroset("render --help");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("--solver"), std::string::npos) << r.output;
}

TEST(Cli, RendersASceneToPng) {
    fs::path d = TempDir("renders");
    WriteFile(d / "s.yaml",
              "zeroset: 1\ncamera: {location: [0, 0, -4], look_at: [0, 0, 0]}\n"
              "lights: [{position: [5, 5, -5]}]\nobjects:\n  - sphere: {radius: 1}\n");
    RunResult r =
        RunZeroset("render " + (d / "s.yaml").string() + " -o " + (d / "out.png").string() +
                   " --width 32 --height 24 --aov depth,normal,mask -q");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "out.png"));
    EXPECT_TRUE(fs::exists(d / "out.depth.png"));
    EXPECT_TRUE(fs::exists(d / "out.normal.png"));
    EXPECT_TRUE(fs::exists(d / "out.mask.png"));
}

// POV-Ray's antialiasing from the command line: it supersamples (more camera rays than pixels),
// and the grid option and it exclude each other, with no image written.
TEST(Cli, PovRayAntialiasingOptions) {
    fs::path d = TempDir("povaa");
    WriteFile(d / "s.yaml",
              "zeroset: 1\ncamera: {location: [0, 0, -4], look_at: [0, 0, 0]}\n"
              "lights: [{position: [5, 5, -5]}]\nobjects:\n  - sphere: {radius: 1}\n");
    const std::string scene = (d / "s.yaml").string(), out = (d / "out.png").string();
    RunResult r = RunZeroset("render " + scene + " -o " + out +
                             " --width 32 --height 24 --aa-method 2 --aa-depth 2 --threads 1");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
    const size_t at = r.output.find("rays: ");
    ASSERT_NE(at, std::string::npos) << r.output;
    EXPECT_GT(std::stoi(r.output.substr(at + 6)), 33 * 25) << r.output;  // corners and more
    fs::remove(out);
    r = RunZeroset("render " + scene + " -o " + out + " --aa 2 --aa-threshold 0.3 -q");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("exclude each other"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    r = RunZeroset("render " + scene + " -o " + out + " --aa-threshold 1.5 -q");
    EXPECT_NE(r.status, 0) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, BadSceneExitsOneWithLocationAndNoImage) {
    fs::path d = TempDir("bad");
    WriteFile(d / "bad.yaml",
              "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n  - sphere: {radius: -2}\n");
    RunResult r =
        RunZeroset("render " + (d / "bad.yaml").string() + " -o " + (d / "out.png").string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("bad.yaml:4:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("error:"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.png"));
}

TEST(Cli, MissingSceneFileExitsOne) {
    fs::path d = TempDir("missing");
    RunResult r =
        RunZeroset("render " + (d / "nope.yaml").string() + " -o " + (d / "out.png").string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("nope.yaml"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.png"));
}

TEST(Cli, UnwritableOutputExitsOneWithoutLeftovers) {
    fs::path d = TempDir("unwritable");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n");
    RunResult r = RunZeroset("render " + (d / "s.yaml").string() + " -o " +
                             (d / "no-such-dir" / "out.png").string() + " --width 8 --height 8 -q");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_FALSE(fs::exists(d / "no-such-dir"));
}

// Image I/O lives in a module loaded on first use (core/render/image_module.h); without it the
// command says which file it tried and why, and writes nothing.
TEST(Cli, MissingImageModuleIsAClearErrorAndNoImage) {
    fs::path d = TempDir("nomodule");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n");
    const fs::path module = d / "libzeroset_oiio.so";
    ::setenv("ZEROSET_IMAGE_MODULE", module.c_str(), 1);
    RunResult r = RunZeroset("--help");  // loads no image module
    EXPECT_EQ(r.status, 0) << r.output;
    // PNG and EXR are written by the program itself (core/render/image_png.h, image_exr.h), TIFF
    // by the module.
    RunResult png = RunZeroset("render " + (d / "s.yaml").string() + " -o " +
                               (d / "out.png").string() + " --width 8 --height 8 -q");
    RunResult exr =
        RunZeroset("render " + (d / "s.yaml").string() + " -o " + (d / "out.exr").string() +
                   " --width 8 --height 8 -q" + " --exr-layout blender");
    r = RunZeroset("render " + (d / "s.yaml").string() + " -o " + (d / "out.tif").string() +
                   " --width 8 --height 8 -q");
    ::unsetenv("ZEROSET_IMAGE_MODULE");
    EXPECT_EQ(png.status, 0) << png.output;
    EXPECT_TRUE(fs::exists(d / "out.png"));
    EXPECT_EQ(exr.status, 0) << exr.output;
    EXPECT_TRUE(fs::exists(d / "out.exr"));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(
        r.output.find("zeroset: error: cannot load the image module " + module.string() + ": "),
        std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("No such file"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.tif"));
}

TEST(Cli, UnknownSolverIsRefused) {
    fs::path d = TempDir("solver");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n");
    RunResult r = RunZeroset("render " + (d / "s.yaml").string() + " -o " +
                             (d / "out.png").string() + " --solver bogus -q");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("bogus"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.png"));
}

}  // namespace

namespace {

// The Blender add-on's call: one multilayer EXR, and a clear refusal of a non-EXR output.
TEST(Cli, BlenderExrLayout) {
    fs::path d = TempDir("blender-exr");
    WriteFile(d / "s.yaml",
              "zeroset: 1\ncamera: {location: [0, 0, -4], look_at: [0, 0, 0]}\n"
              "lights: [{position: [5, 5, -5]}]\nobjects:\n  - sphere: {radius: 1}\n");
    std::string base = "render " + (d / "s.yaml").string() + " --width 16 --height 12 -q ";
    RunResult r = RunZeroset(base + "-o " + (d / "out.exr").string() +
                             " --exr-layout blender --view-layer VL --transparent");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "out.exr"));
    std::ifstream f(d / "out.exr", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    for (const char *name : {"VL.Combined.A", "VL.Depth.Z", "VL.Normal.X"})
        EXPECT_NE(bytes.find(name), std::string::npos) << name;

    r = RunZeroset(base + "-o " + (d / "out.png").string() + " --exr-layout blender");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find(".exr"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.png"));
    r = RunZeroset(base + "-o " + (d / "out2.exr").string() + " --exr-layout nuke");
    EXPECT_NE(r.status, 0) << r.output;
}

// --progress lines: "progress DONE TOTAL" from 0 to TOTAL, one per tile, never going backwards,
// and nothing else with -q.
TEST(Cli, ProgressLines) {
    fs::path d = TempDir("progress");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n");
    RunResult r =
        RunZeroset("render " + (d / "s.yaml").string() + " -o " + (d / "out.png").string() +
                   " --width 40 --height 20 --threads 3 -q --progress lines");
    ASSERT_EQ(r.status, 0) << r.output;
    std::istringstream lines(r.output);
    int count = 0, last = -1;
    for (std::string line; std::getline(lines, line); ++count) {
        int done = -1, total = -1;
        char tail = 0;
        ASSERT_EQ(std::sscanf(line.c_str(), "progress %d %d%c", &done, &total, &tail), 2) << line;
        EXPECT_EQ(total, 3 * 2);  // 16x16 tiles
        EXPECT_EQ(done, last + 1);
        last = done;
    }
    EXPECT_EQ(count, 7);
    EXPECT_EQ(last, 6);
}

TEST(Cli, CropWritesTheWindowAndRefusesBadOnes) {
    fs::path d = TempDir("crop");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n");
    std::string base = "render " + (d / "s.yaml").string() + " --width 40 --height 30 -q ";
    RunResult r = RunZeroset(base + "-o " + (d / "crop.exr").string() +
                             " --crop 4,6,20,30 --exr-layout blender");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "crop.exr"));
    for (const char *bad : {"0,0,41,30", "5,5,5,10", "1,2,3", "a,b,c,d", "1,2,3,4,5"}) {
        r = RunZeroset(base + "-o " + (d / "bad.png").string() + " --crop " + bad);
        EXPECT_EQ(r.status, 1) << bad << ": " << r.output;
        EXPECT_NE(r.output.find("--crop"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(d / "bad.png")) << bad;
    }
}

TEST(Cli, TransparentFilmNeedsAnAlphaChannel) {
    fs::path d = TempDir("transparent");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n");
    std::string base =
        "render " + (d / "s.yaml").string() + " --width 16 --height 12 -q --transparent ";
    for (const char *ok : {"out.png", "out.tif", "out.exr"}) {
        RunResult r = RunZeroset(base + "-o " + (d / ok).string());
        EXPECT_EQ(r.status, 0) << ok << ": " << r.output;
        EXPECT_TRUE(fs::exists(d / ok));
    }
    RunResult r = RunZeroset(base + "-o " + (d / "out.jpg").string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("alpha"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.jpg"));
}

TEST(Cli, ImportWritesJsonForAJsonOutput) {
    fs::path d = TempDir("import-json");
    WriteFile(d / "s.pov",
              "camera { location <0, 0, -5> look_at <0, 0, 0> }\n"
              "light_source { <5, 5, -5> color rgb 1 }\n"
              "sphere { <0, 0, 0>, 1 pigment { rgb <1, 0.5, 0.25> } }\n");
    RunResult r =
        RunZeroset("import " + (d / "s.pov").string() + " -o " + (d / "s.json").string() + " -q");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream f(d / "s.json");
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.substr(0, 13), "{\n  \"zeroset\"") << text;
    EXPECT_EQ(text.find('#'), std::string::npos) << text;
    r = RunZeroset("render " + (d / "s.json").string() + " -o " + (d / "s.png").string() +
                   " --width 8 --height 6 -q");
    EXPECT_EQ(r.status, 0) << r.output;
}

TEST(Cli, ExportWritesAPovFile) {
    fs::path d = TempDir("export");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - torus: {major: 1, minor: 0.25}\n");
    RunResult r = RunZeroset("export " + (d / "s.yaml").string() + " -o " + (d / "s.pov").string());
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream f(d / "s.pov");
    std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("#version 3.7;"), std::string::npos);
    EXPECT_NE(text.find("torus"), std::string::npos);
}

// compare reads POV-Ray's PNGs and compares images in the program (image_png.h,
// image_compare.h): it never loads the image module, so OpenImageIO's start-up is not paid and
// the sanitizer build's leak check covers every compare (core/leak_check.h).
TEST(Cli, CompareLoadsNoImageModule) {
    if (!zs::testing_util::HavePovray())
        GTEST_SKIP() << "povray is not installed (apt-get install povray)";
    fs::path d = TempDir("compare-nomodule");
    WriteFile(d / "s.yaml",
              "zeroset: 1\ncamera: {location: [0, 0, -4], look_at: [0, 0, 0]}\n"
              "lights: [{position: [5, 5, -5]}]\nobjects:\n  - sphere: {radius: 1}\n");
    WriteFile(d / "s.pov",
              "camera { location <0, 0, -4> look_at 0 }\nlight_source { <5, 5, -5> rgb 1 }\n"
              "sphere { 0, 1 pigment { rgb <1, 0.5, 0.2> } }\n");
    ::setenv("ZEROSET_IMAGE_MODULE", (d / "libzeroset_oiio.so").c_str(), 1);
    RunResult yaml = RunZeroset("compare " + (d / "s.yaml").string() +
                                " --width 40 --height 30 --report " + (d / "yaml").string());
    RunResult pov = RunZeroset("compare " + (d / "s.pov").string() +
                               " --width 40 --height 30 --report " + (d / "pov").string());
    ::unsetenv("ZEROSET_IMAGE_MODULE");
    EXPECT_EQ(yaml.status, 0) << yaml.output;
    EXPECT_EQ(pov.status, 0) << pov.output;
    EXPECT_TRUE(fs::exists(d / "pov" / "report.html"));
    EXPECT_EQ(pov.output.find("image module"), std::string::npos) << pov.output;
}

TEST(Cli, CompareWithoutPovrayExitsTwoWithInstallHint) {
    fs::path d = TempDir("nopovray");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n");
    RunResult r = RunZeroset("compare " + (d / "s.yaml").string() +
                             " --width 16 --height 12 --povray /nonexistent/povray");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("apt-get install povray"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// zeroset mesh: what the Blender add-on runs for each object (`--object N -o tmp.ply`).
TEST(Cli, MeshWritesAPlyOfTheChosenObject) {
    fs::path d = TempDir("mesh");
    WriteFile(d / "s.yaml",
              "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n"
              "  - torus: {major: 1, minor: 0.25}\n");
    RunResult r = RunZeroset("mesh " + (d / "s.yaml").string() + " --object 1 --resolution 16 -o " +
                             (d / "t.ply").string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("triangles from 1 object"), std::string::npos) << r.output;
    std::ifstream f(d / "t.ply", std::ios::binary);
    std::string head(64, '\0');
    f.read(head.data(), head.size());
    EXPECT_EQ(head.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u) << head;
}

TEST(Cli, MeshErrorsExitOneAndWriteNothing) {
    fs::path d = TempDir("mesh-errors");
    WriteFile(d / "s.yaml", "zeroset: 1\nobjects:\n  - plane: {normal: [0, 1, 0], distance: 0}\n");
    const std::string scene = (d / "s.yaml").string(), out = (d / "m.ply").string();
    RunResult r = RunZeroset("mesh " + scene + " -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("s.yaml:3:5: error:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("unbounded"), std::string::npos) << r.output;

    r = RunZeroset("mesh " + scene + " --resolution 2 -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("4..1024"), std::string::npos) << r.output;

    r = RunZeroset("mesh " + scene + " --box 0,0,0,1,1 -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("--box"), std::string::npos) << r.output;

    r = RunZeroset("mesh " + scene + " --object 3 -o " + out);
    EXPECT_EQ(r.status, 1) << r.output;

    r = RunZeroset("mesh " + scene + " --box -1,-1,-1,1,1,1 --resolution 8 -o " + scene);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("refusing to overwrite"), std::string::npos) << r.output;

    // Only the scene is left: no mesh, no temporary.
    int files = 0;
    for (const auto &e : fs::directory_iterator(d)) ++files, (void)e;
    EXPECT_EQ(files, 1);
    // The same scene clipped by --box meshes.
    r = RunZeroset("mesh " + scene + " --box -1,-1,-1,1,1,1 --resolution 8 -q -o " + out);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
}

}  // namespace
