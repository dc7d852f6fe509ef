// validate/blender_compare: the arbitration's direction and the silhouette tolerance on spheres
// whose answer is known, then the real claim on Blender's own polygonisation (skipped without
// Blender): every coverage disagreement lies within the polygonisation error of the exact
// silhouette and the reference never sides with Blender.
#include "validate/blender_compare.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/render/blender_exr.h"
#include "core/render/render.h"
#include "importers/native/native_importer.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

SceneDesc Sphere(double radius) {
    return ParseNativeScene(
        "zeroset: 1\ncamera: {location: [0, 0.3, -5], look_at: [0, 0, 0], "
        "angle: 35}\nobjects:\n  - sphere: {radius: " +
            std::to_string(radius) + "}\n",
        "sphere.yaml");
}

BlenderPasses Render(const SceneDesc &scene, int w, int h) {
    RenderScene rs(scene, scene.settings.solver, w, h);
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.geometry = true;
    o.transparent = true;
    o.threads = 2;
    return MakeBlenderPasses(rs.Render(o));
}

// A "polygonisation" that lies inside the exact sphere by 0.03: Blender-like chords.
TEST(BlenderCompare, ShrunkenSurfaceIsArbitratedForTheExactOne) {
    const int w = 96, h = 72;
    SceneDesc exact = Sphere(1.0);
    BlenderPasses e = Render(exact, w, h), o = Render(Sphere(0.97), w, h);
    BlenderCompareOptions opt;
    opt.cellSize = 0.05;
    BlenderComparison c = CompareWithBlender(exact, e, o, opt);
    ASSERT_TRUE(c.error.empty()) << c.error;
    EXPECT_GT(c.disagree, 0);
    EXPECT_EQ(c.exactOnly, c.disagree);
    EXPECT_EQ(c.supportsExact, c.disagree) << FormatBlenderComparison("sphere", c);
    EXPECT_EQ(c.beyondTolerance, 0) << FormatBlenderComparison("sphere", c);
    EXPECT_TRUE(PolygonisationClaimHolds(c));
    // The surfaces are 0.03 apart along the normal; planar depths differ by at least that.
    EXPECT_GT(c.surfaceMax, 0.02);
    EXPECT_LT(c.surfaceMax, 0.035);
    EXPECT_GT(c.depthMean, 0.02);
    for (const CoverageDispute &d : c.disputes) {
        EXPECT_LE(d.edgeDistance, d.tolerance) << d.x << "," << d.y;
        EXPECT_GT(d.edgeDistance, 0);
    }

    // A cell smaller than the offset cannot explain the disagreement.
    opt.cellSize = 0.005;
    BlenderComparison tight = CompareWithBlender(exact, e, o, opt);
    EXPECT_GT(tight.beyondTolerance, 0);
    EXPECT_FALSE(PolygonisationClaimHolds(tight));
}

// The same images with the roles swapped: now the "exact" image is the wrong one, and the
// reference must say so.
TEST(BlenderCompare, ReferenceSidesWithTheOtherRendererWhenItIsRight) {
    const int w = 96, h = 72;
    SceneDesc truth = Sphere(1.0);
    BlenderPasses wrong = Render(Sphere(0.97), w, h), right = Render(truth, w, h);
    BlenderCompareOptions opt;
    opt.cellSize = 0.05;
    BlenderComparison c = CompareWithBlender(truth, wrong, right, opt);
    ASSERT_TRUE(c.error.empty()) << c.error;
    EXPECT_GT(c.disagree, 0);
    EXPECT_EQ(c.supportsOther, c.disagree);
    EXPECT_FALSE(PolygonisationClaimHolds(c));
}

TEST(BlenderCompare, MismatchedImagesAreAnError) {
    SceneDesc s = Sphere(1.0);
    BlenderComparison c = CompareWithBlender(s, Render(s, 32, 24), Render(s, 16, 12), {});
    EXPECT_FALSE(c.error.empty());
}

std::string FindOnPath(const std::string &name) {
    const char *path = std::getenv("PATH");
    std::string p = path ? path : "";
    for (size_t start = 0; start <= p.size();) {
        size_t end = p.find(':', start);
        if (end == std::string::npos) end = p.size();
        fs::path cand = fs::path(p.substr(start, end - start)) / name;
        if (access(cand.c_str(), X_OK) == 0) return cand.string();
        start = end + 1;
    }
    return "";
}

// Cycles on Blender's polygonisation at render_resolution 0.1, against the ZEROSET engine.
TEST(BlenderCompare, CyclesPolygonisationAgreesWithinItsError) {
    const std::string blender = FindOnPath("blender");
    if (blender.empty()) GTEST_SKIP() << "blender is not installed";
    const char *exeEnv = std::getenv("ZEROSET_EXE");
    const fs::path exe = exeEnv ? fs::path(exeEnv) : fs::path(ZEROSET_BINARY_DIR) / "zeroset";
    ASSERT_TRUE(fs::exists(exe)) << exe;
    const fs::path dir = TestOutputDir("validate/blender-poly");
    fs::remove_all(dir);  // no file of an earlier run may stand in for this one's
    fs::create_directories(dir);
    const std::string log = (dir / "blender.log").string();
    // The add-on's engine runs the zeroset found on PATH: this build's.
    const std::string cmd =
        "PATH='" + fs::absolute(exe).parent_path().string() + "':\"$PATH\" '" + blender +
        "' -b --factory-startup --python-exit-code 1 --python '" +
        ZEROSET_SOURCE_DIR "/tests/blender/polygonisation_render.py' -- '" + dir.string() +
        "' --size 160 120 --resolutions 0.1 --engines cycles,zeroset > '" + log + "' 2>&1";
    int st = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << cmd << "\nsee " << log;

    SceneDesc scene = LoadNativeScene((dir / "scene.json").string());
    BlenderPasses exact, cycles;
    ASSERT_EQ(ReadBlenderExr((dir / "zeroset.exr").string(), &exact), "");
    ASSERT_EQ(ReadBlenderExr((dir / "cycles-0.1.exr").string(), &cycles), "");
    BlenderCompareOptions opt;
    opt.cellSize = 0.1;
    BlenderComparison c = CompareWithBlender(scene, exact, cycles, opt);
    const std::string summary = FormatBlenderComparison("cycles 0.1", c);
    ASSERT_TRUE(c.error.empty()) << c.error;
    // A polygonisation this coarse does move the silhouette somewhere (else nothing was tested).
    EXPECT_GT(c.disagree, 0) << summary;
    EXPECT_EQ(c.beyondTolerance, 0) << summary;
    // The reference siding with Blender would be a zeroset bug, not a tolerance to loosen.
    EXPECT_EQ(c.supportsOther, 0) << summary;
    EXPECT_EQ(c.depthSupportsOther, 0) << summary;
    EXPECT_TRUE(PolygonisationClaimHolds(c)) << summary;
}

}  // namespace
}  // namespace zs
