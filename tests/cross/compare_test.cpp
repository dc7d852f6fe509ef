// Cross-rendering: every scene rendered by zeroset and by POV-Ray 3.7 at 160x120 must agree within
// the documented thresholds (cli/compare.h), with every disagreement arbitrated in zeroset's favour
// or on a silhouette. Skipped when povray is not installed.
#include "validate/compare.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "importers/native/native_importer.h"
#include "tests/povray_available.h"
#include "tests/scene_list.h"

namespace zs {
namespace {

using testing_util::HavePovray;

// POV-Ray's isosurface reports the largest gradient it met. Above the exported max_gradient it
// warns that the surface "may contain holes": a real failure of the exporter's bound. Below it,
// it only suggests a smaller value for speed: the exported bound is safe, which is the point.
bool IsConservativeGradientNote(const std::string &w) {
    const std::string found = "maximum gradient found was ", set = "max_gradient of";
    size_t f = w.find(found), s = w.find(set);
    if (f == std::string::npos || s == std::string::npos) return false;
    double foundValue = std::atof(w.c_str() + f + found.size());
    size_t to = w.find("set to", s);
    if (to == std::string::npos) return false;
    double setValue = std::atof(w.c_str() + to + 6);
    return foundValue <= setValue;
}

class CrossRender : public testing::TestWithParam<std::string> {};

TEST_P(CrossRender, AgreesWithPovray) {
    if (!HavePovray()) GTEST_SKIP() << "povray is not installed (apt-get install povray)";
    const std::string name = GetParam();
    SceneDesc scene = LoadNativeScene(ZEROSET_SOURCE_DIR "/scenes/" + name + ".yaml");
    CompareOptions opt;
    opt.width = 160;
    opt.height = 120;
    opt.reportDir = std::string(ZEROSET_BINARY_DIR) + "/test-output/compare/" + name;
    CompareOutcome out = CompareWithPovray(scene, opt);
    std::printf("%s", FormatCompareSummary(name, out).c_str());
    ASSERT_NE(out.exitCode, 2) << out.message;
    for (const ImageCheck &c : out.checks)
        EXPECT_TRUE(c.pass) << name << " " << c.name << ": " << c.detail
                            << " (over: " << c.pixelsOver << ", worst " << c.worst
                            << ", zeroset wrong " << c.arbitration.zerosetWrong << ")";
    for (const std::string &w : out.povWarnings)
        if (!IsConservativeGradientNote(w)) ADD_FAILURE() << "POV-Ray warning: " << w;
}

INSTANTIATE_TEST_SUITE_P(Scenes, CrossRender, testing::ValuesIn(testing_util::SceneNames()),
                         [](const auto &info) { return info.param; });

}  // namespace
}  // namespace zs
