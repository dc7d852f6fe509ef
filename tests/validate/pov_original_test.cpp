// The original .pov written back for compare's geometry images (validate/pov_original.h): what the
// SDL reader records (importers/pov: PovSource), how the text is rewritten, and that POV-Ray's
// render of the rewritten original is the original's geometry, textures, transforms, macros and
// flags included.
#include "validate/pov_original.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/render/image_io.h"
#include "system/povray_runner.h"
#include "tests/importers/pov_test_util.h"

namespace zs {
namespace {

namespace fs = std::filesystem;
using povtest::Import;

const PovGeometrySdl kMask = PovGeometryEncoding(PovExportOptions::Mode::Mask, DepthFog{});

std::string Rewritten(const std::string &text) {
    PovImportResult r = Import(text);
    EXPECT_EQ(r.source.problem, "");
    EXPECT_FALSE(r.source.files.empty());
    return RewriteSourceFile(r.source.files.at(0), kMask, true);
}

size_t Count(const std::string &s, const std::string &what) {
    size_t n = 0;
    for (size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

TEST(PovOriginal, ObjectTexturesAreReplacedDeclarationsKept) {
    const std::string text =
        "#declare T = texture { pigment { checker rgb 1 rgb 0 } finish { phong 1 } }\n"
        "sphere { 0, 1 texture { T } translate x }\n"
        "box { -1, 1\n  pigment { rgb <1, 0, 0> }\n  finish { ambient 0.3 }\n  normal { bumps 0.5 "
        "}\n}\n";
    const std::string out = Rewritten(text);
    // The declaration is untouched (a value; every use of it is replaced).
    EXPECT_NE(
        out.find("#declare T = texture { pigment { checker rgb 1 rgb 0 } finish { phong 1 } }"),
        std::string::npos)
        << out;
    EXPECT_EQ(out.find("texture { T }"), std::string::npos) << out;
    EXPECT_EQ(out.find("rgb <1, 0, 0>"), std::string::npos) << out;
    EXPECT_EQ(out.find("bumps 0.5"), std::string::npos) << out;
    EXPECT_NE(out.find("translate x"), std::string::npos) << out;
    EXPECT_EQ(Count(out, "normal { bumps 0 }"), 1u) << out;
    // Every line keeps its number: the #default shares the first line.
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'),
              std::count(text.begin(), text.end(), '\n') +
                  std::count(kMask.epilogue.begin(), kMask.epilogue.end(), '\n') + 1);
    EXPECT_EQ(out.rfind("global_settings { assumed_gamma 1.0 } #default", 0), 0u) << out;
}

TEST(PovOriginal, MacrosDefaultsMeshesBlobsAndAtmosphere) {
    const std::string text =
        "#macro Shiny() finish { phong 1 } #end\n"
        "#default { pigment { rgb 0.5 } }\n"
        "global_settings { assumed_gamma 2.2 radiosity { } }\n"
        "background { rgb <0.2, 0.3, 0.4> }\n"
        "fog { distance 10 rgb 1 }\n"
        "sky_sphere { pigment { rgb 1 } }\n"
        "camera { location -5*z look_at 0 aperture 0.4 blur_samples 20 focal_point 0 }\n"
        "sphere { 0, 1 Shiny() }\n"
        "sphere { 2*x, 1 Shiny() }\n"
        "mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> texture { pigment { rgb 1 } } } }\n"
        "blob { threshold 0.5 sphere { 0, 1, 1 pigment { rgb 1 } } }\n";
    PovImportResult r = Import(text, {});
    ASSERT_EQ(r.source.problem, "");
    const std::string out = RewriteSourceFile(r.source.files.at(0), kMask, true);
    // The macro's body is replaced once, though called twice.
    EXPECT_EQ(out.find("phong 1"), std::string::npos) << out;
    EXPECT_EQ(out.find("rgb 0.5"), std::string::npos) << out;
    for (const char *gone : {"assumed_gamma 2.2", "radiosity", "<0.2, 0.3, 0.4>", "distance 10",
                             "sky_sphere", "aperture", "blur_samples", "focal_point"})
        EXPECT_EQ(out.find(gone), std::string::npos) << gone << " is still there:\n" << out;
    EXPECT_NE(out.find("look_at 0"), std::string::npos) << out;
    EXPECT_NE(out.find("threshold 0.5"), std::string::npos) << out;
}

TEST(PovOriginal, ABlockSplitAcrossAMacroIsAProblem) {
    // The texture starts in the scene and ends in the macro: no replacement can be made.
    PovImportResult r = Import("#macro Close() } #end\nsphere { 0, 1 pigment { rgb 1 Close() }\n");
    EXPECT_NE(r.source.problem.find("does not end in the file it starts in"), std::string::npos)
        << r.source.problem;
    std::string err;
    EXPECT_EQ(WriteOriginalForGeometry(r.source, PovExportOptions::Mode::Mask, DepthFog{},
                                       fs::temp_directory_path(), &err),
              "");
    EXPECT_EQ(err, r.source.problem);
}

TEST(PovOriginal, IncludesWithTexturesAreWrittenUnderTheirNames) {
    const fs::path dir =
        fs::temp_directory_path() / ("zs_pov_original_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "parts");
    std::ofstream(dir / "parts" / "ball.inc") << "sphere { 0, 1 pigment { rgb <0, 1, 0> } }\n";
    std::ofstream(dir / "plain.inc") << "#declare R = 0.5;\n";
    std::ofstream(dir / "scene.pov") << "#include \"plain.inc\"\n#include \"parts/ball.inc\"\n"
                                        "camera { location -4*z look_at 0 }\n";
    PovImportResult r = LoadPovScene((dir / "scene.pov").string());
    ASSERT_EQ(r.source.problem, "");
    ASSERT_EQ(r.source.files.size(), 2u) << "the scene and the one include with an edit";
    EXPECT_EQ(r.source.files[1].includeName, "parts/ball.inc");
    const fs::path out = dir / "out";
    std::string err;
    const std::string scene =
        WriteOriginalForGeometry(r.source, PovExportOptions::Mode::Mask, DepthFog{}, out, &err);
    ASSERT_EQ(err, "");
    EXPECT_EQ(scene, (out / "scene.pov").string());
    ASSERT_TRUE(fs::exists(out / "parts" / "ball.inc"));
    EXPECT_FALSE(fs::exists(out / "plain.inc"))
        << "an include without edits is read from its place";
    std::ifstream in(out / "parts" / "ball.inc");
    std::string ball((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(ball.find("<0, 1, 0>"), std::string::npos) << ball;
    fs::remove_all(dir);
}

// POV-Ray's render of the rewritten original: a textured, translated sphere of radius 1 and a
// no_image box; the mask is the sphere's exact silhouette (the texture sat before the
// translation, which the encoding does not mind), and the no_image box is not in it.
TEST(PovOriginal, PovRayDrawsTheOriginalsGeometry) {
    if (!povtest::HavePovray()) GTEST_SKIP() << "povray not on PATH";
    const fs::path dir =
        fs::temp_directory_path() / ("zs_pov_original_r_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "scene.pov")
        << "#version 3.7;\ncamera { orthographic location <0, 0, -10> look_at 0 right 8*x up 6*y "
           "}\n"
           "sphere { 0, 1 texture { pigment { checker rgb 0 rgb 0 } finish { ambient 0 diffuse 0 } "
           "} "
           "translate <1, 0.5, 0> }\n"
           "box { <-3, -2, -1>, <-2, -1, 1> pigment { rgb 1 } no_image }\n";
    PovImportResult r = LoadPovScene((dir / "scene.pov").string());
    std::string err;
    const std::string scene = WriteOriginalForGeometry(r.source, PovExportOptions::Mode::Mask,
                                                       DepthFog{}, dir / "mask", &err);
    ASSERT_EQ(err, "");
    PovRunOptions po;
    po.linear16 = true;
    po.threads = 1;
    po.workDir = (dir / "mask").string();
    const int w = 80, h = 60;
    PovRunResult run = RunPovray(scene, (dir / "mask.png").string(), w, h, po);
    ASSERT_TRUE(run.Ok()) << run.message << run.output;
    Image img;
    ASSERT_TRUE(ReadImage((dir / "mask.png").string(), &img, &err)) << err;
    int wrong = 0, covered = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double px = -4 + 8 * (x + 0.5) / w, py = 3 - 6 * (y + 0.5) / h;
            const double d2 = (px - 1) * (px - 1) + (py - 0.5) * (py - 0.5);
            if (std::abs(std::sqrt(d2) - 1) < 0.1) continue;  // the silhouette's pixels
            const bool in = d2<1, got = img.At(x, y)[0]> 0.5f;
            covered += got;
            wrong += in != got;
        }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(covered, 100);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace zs
