// What `zeroset compare` says, against a live POV-Ray (skipped without one): the three verdicts
// and their exit statuses, geometry checked against POV-Ray's reading of the ORIGINAL .pov (an
// import that ignores no_image fails), and a bounded run time with the report written when the
// time limit stops it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "importers/pov/pov_importer.h"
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

// A crackle floor: the import draws the cell pattern in its average colour, so the beauty image
// cannot be counted; the verdict and the exit status say so, with the pixel count.
TEST(CompareVerdict, BeautyNotCountedIsPassOnGeometryOnly) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    Dir d("geometry");
    CompareOutcome out = ComparePov(d.Write(
        "s.pov", std::string(kCamera) +
                     "plane { y, -1 pigment { crackle color_map { [0 rgb 1] [1 rgb <0, 0, 1>] } "
                     "scale 0.3 } }\nsphere { 0, 1 }\n"));
    EXPECT_EQ(out.verdict, CompareVerdict::kPassedGeometryOnly) << CompareVerdictLine(out);
    EXPECT_EQ(out.exitCode, 3);
    const std::string line = CompareVerdictLine(out);
    EXPECT_EQ(line.rfind("PASS on geometry only (beauty not counted: ", 0), 0u) << line;
    int beautyOver = -1;
    for (const ImageCheck &c : out.checks) {
        if (c.name == "beauty") {
            EXPECT_FALSE(c.counted);
            EXPECT_FALSE(c.pass) << "the noise differs from its average almost everywhere";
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

// Why the geometry images come from POV-Ray's reading of the original: a torus with no_image,
// which the import ignores (zeroset draws it). The re-export draws it too, so a check against the
// re-export would pass with 0 pixels over; against POV-Ray's reading of the original the mask
// fails, and the pixels are "readings differ", not POV-Ray's fault.
TEST(CompareVerdict, NoImageIgnoredByTheImportFailsTheMask) {
    if (!HavePovray()) GTEST_SKIP() << "povray not installed";
    Dir d("noimage");
    CompareOutcome out = ComparePov(
        d.Write("s.pov", std::string(kCamera) +
                             "sphere { <-1.5, 0, 0>, 0.8 }\n"
                             "torus { 0.8, 0.3 rotate 90*x translate <1.5, 0, 0> no_image }\n"));
    EXPECT_EQ(out.verdict, CompareVerdict::kFailed) << CompareVerdictLine(out);
    EXPECT_EQ(out.exitCode, 1);
    bool maskFailed = false;
    for (const ImageCheck &c : out.checks)
        if (c.name == "mask") {
            maskFailed = !c.pass;
            EXPECT_GT(c.arbitration.readingDiffers, 100) << c.detail;
            EXPECT_EQ(c.arbitration.povrayWrong, 0);
        }
    EXPECT_TRUE(maskFailed);
    EXPECT_NE(CompareVerdictLine(out).find("mask"), std::string::npos) << CompareVerdictLine(out);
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
