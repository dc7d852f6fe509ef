// Every scene in scenes/ rendered small and compared with its stored reference image through
// OpenImageIO's compare. References are refreshed only by hand:
//   ZEROSET_UPDATE_REFERENCES=1 build/zeroset_tests --gtest_filter='SceneImages*'
// then look at the images in tests/images/reference/ before committing them.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/render/render.h"
#include "importers/native/native_importer.h"
#include "tests/scene_list.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 96, kHeight = 72;
// Per-pixel thresholds as in OIIO's own test suite; a few silhouette pixels may flip when a solver
// changes, so up to 0.3% of the pixels may exceed the fail threshold.
constexpr float kFailThreshold = 0.02f, kWarnThreshold = 0.01f;
constexpr double kMaxFailFraction = 0.003;

class SceneImages : public testing::TestWithParam<std::string> {};

TEST_P(SceneImages, MatchesReference) {
    const std::string name = GetParam();
    const fs::path scenePath = fs::path(ZEROSET_SOURCE_DIR) / "scenes" / (name + ".yaml");
    const fs::path refPath =
        fs::path(ZEROSET_SOURCE_DIR) / "tests/images/reference" / (name + ".png");
    const fs::path outDir = TestOutputDir("images");
    const fs::path outPath = outDir / (name + ".png");

    SceneDesc scene = LoadNativeScene(scenePath.string());
    RenderScene rs(scene, scene.settings.solver, kWidth, kHeight);
    RenderOptions opt;
    opt.width = kWidth;
    opt.height = kHeight;
    opt.antialias = 1;
    opt.maxDepth = scene.settings.maxDepth;
    RenderResult result = rs.Render(opt);
    EXPECT_EQ(result.stats.nanMisses, 0u) << "NaN misses in " << name;
    ASSERT_EQ(WriteImage(outPath.string(), result.beauty, {}), "");

    if (std::getenv("ZEROSET_UPDATE_REFERENCES")) {
        fs::create_directories(refPath.parent_path());
        fs::copy_file(outPath, refPath, fs::copy_options::overwrite_existing);
        GTEST_SKIP() << "reference updated: " << refPath;
    }
    ASSERT_TRUE(fs::exists(refPath))
        << "no reference image " << refPath << "; create it with ZEROSET_UPDATE_REFERENCES=1";

    OIIO::ImageBuf actual(outPath.string()), expected(refPath.string());
    OIIO::ImageBufAlgo::CompareResults cr =
        OIIO::ImageBufAlgo::compare(actual, expected, kFailThreshold, kWarnThreshold);
    const double failFraction = double(cr.nfail) / (kWidth * kHeight);
    std::printf(
        "%s: meanerror %g rms_error %g PSNR %g maxerror %g at (%d, %d, c%d) "
        "nwarn %zu nfail %zu error %d\n",
        name.c_str(), cr.meanerror, cr.rms_error, cr.PSNR, cr.maxerror, cr.maxx, cr.maxy, cr.maxc,
        size_t(cr.nwarn), size_t(cr.nfail), int(cr.error));
    ASSERT_EQ(actual.spec().width, expected.spec().width);
    ASSERT_EQ(actual.spec().height, expected.spec().height);
    ASSERT_EQ(actual.spec().nchannels, expected.spec().nchannels);
    if (failFraction > kMaxFailFraction) {
        OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual, expected);
        diff = OIIO::ImageBufAlgo::mul(diff, 8.0f);
        const fs::path diffPath = outDir / (name + ".diff.png");
        diff.write(diffPath.string());
        ADD_FAILURE() << name << ": " << cr.nfail << " pixels differ by more than "
                      << kFailThreshold << " (" << failFraction * 100
                      << "%); diff image: " << diffPath;
    }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, SceneImages, testing::ValuesIn(testing_util::SceneNames()),
                         [](const auto &info) { return info.param; });

}  // namespace
}  // namespace zs
