// The native writer's JSON mode: every scene under scenes/ written as JSON reads back (yaml-cpp
// reads JSON) to the scene its YAML gives, renders the same pixels, and is strict JSON to Python's
// json module; odd strings survive.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/render/render.h"
#include "exporters/native/native_exporter.h"
#include "importers/native/native_importer.h"
#include "tests/scene_list.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

fs::path OutDir() { return TestOutputDir("native-json"); }

// Same scene: the YAML writer, comments off, gives the same text for both.
SceneDesc JsonRoundTrip(const SceneDesc &scene, std::string *json) {
    NativeWriteOptions plain, asJson;
    plain.comments = false;
    asJson.json = true;
    *json = WriteNativeScene(scene, asJson);
    std::istringstream lines(*json);
    for (std::string line; std::getline(lines, line);) {
        size_t first = line.find_first_not_of(' ');
        EXPECT_FALSE(first != std::string::npos && line[first] == '#') << "a comment: " << line;
    }
    SceneDesc back;
    try {
        back = ParseNativeScene(*json, "written.json");
    } catch (const SceneError &e) {
        ADD_FAILURE() << "the written JSON does not read back: " << e.what() << "\n" << *json;
        return scene;
    }
    EXPECT_EQ(WriteNativeScene(back, plain), WriteNativeScene(scene, plain)) << *json;
    EXPECT_EQ(WriteNativeScene(back, asJson), *json);
    return back;
}

Image RenderSmall(const SceneDesc &scene) {
    RenderScene rs(scene, scene.settings.solver, 32, 24);
    RenderOptions opt;
    opt.width = 32;
    opt.height = 24;
    opt.maxDepth = scene.settings.maxDepth;
    opt.threads = 2;
    return rs.Render(opt).beauty;
}

// Python's json.load on each file; "" when all load, else its output. nullopt: no python3.
std::optional<std::string> PythonLoads(const std::vector<fs::path> &files) {
    if (std::system("python3 -c 'pass' >/dev/null 2>&1") != 0) return std::nullopt;
    std::string cmd =
        "python3 -c 'import json,sys\nfor f in sys.argv[1:]: json.load(open(f, "
        "encoding=\"utf-8\"))'";
    for (const fs::path &f : files) cmd += " '" + f.string() + "'";
    cmd += " 2>&1";
    std::string out;
    FILE *p = popen(cmd.c_str(), "r");
    if (!p) return "popen failed";
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    int st = pclose(p);
    if (!(WIFEXITED(st) && WEXITSTATUS(st) == 0) && out.empty()) out = "python3 failed";
    return out;
}

class NativeJsonScenes : public testing::TestWithParam<std::string> {};

TEST_P(NativeJsonScenes, ReadsBackToTheSameScene) {
    const std::string name = GetParam();
    const SceneDesc scene =
        LoadNativeScene((fs::path(ZEROSET_SOURCE_DIR) / "scenes" / (name + ".yaml")).string());
    std::string json;
    const SceneDesc back = JsonRoundTrip(scene, &json);
    if (HasFailure()) return;
    const fs::path file = OutDir() / (name + ".json");
    std::ofstream(file) << json;
    const Image a = RenderSmall(scene), b = RenderSmall(back);
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0)
        << name;
    std::optional<std::string> py = PythonLoads({file});
    if (!py) GTEST_SKIP() << "python3 not found";
    EXPECT_EQ(*py, "") << file;
}

INSTANTIATE_TEST_SUITE_P(NativeJson, NativeJsonScenes,
                         testing::ValuesIn(testing_util::SceneNames()),
                         [](const auto &info) { return info.param; });

TEST(NativeJson, StringsNumbersAndShape) {
    SceneDesc s;
    Material m;
    m.color = {0.1, 1.0 / 3, 2.0 / 3};
    m.diffuseBack = -0.0;
    s.materials["true"] = m;
    s.materials["a: b # c"] = m;
    ObjectDesc o;
    o.shape = SphereDesc{{1e22, -0.0, 1e-300}, std::nextafter(1.0, 2.0)};
    o.name = "say \"hi\"\n\tback\\slash: #1 \x01\x7f caf\xc3\xa9";
    o.materialName = "true";
    o.material = m;
    ObjectDesc p;
    PolyDesc poly;
    poly.degree = 2;
    poly.terms = {{1, 0, 0, 1.5}, {0, 0, 0, -1}};
    p.shape = poly;
    p.materialName = "a: b # c";
    p.material = m;
    s.objects = {o, p};
    s.settings.solver = "newton-bisection";
    s.camera.type = CameraDesc::Type::Orthographic;
    s.camera.lookAt = Point3{0, 0, 1};
    std::string json;
    SceneDesc back = JsonRoundTrip(s, &json);
    EXPECT_EQ(back.objects[0].name, o.name);
    EXPECT_TRUE(std::signbit(std::get<SphereDesc>(back.objects[0].shape).center.y));
    EXPECT_EQ(json.substr(0, 2), "{\n") << json;
    EXPECT_NE(json.find("\"color\": [0.1, 0.3333333333333333, 0.6666666666666666]"),
              std::string::npos)
        << json;
    EXPECT_NE(json.find("\"settings\": {\"solver\": \"newton-bisection\"}"), std::string::npos)
        << json;
    EXPECT_NE(json.find("\"type\": \"orthographic\""), std::string::npos) << json;
    EXPECT_NE(json.find(" \\u0001\\u007f caf\xc3\xa9\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"1\": -1"), std::string::npos) << json;
    const fs::path file = OutDir() / "strings.json";
    std::ofstream(file) << json;
    std::optional<std::string> py = PythonLoads({file});
    if (!py) GTEST_SKIP() << "python3 not found";
    EXPECT_EQ(*py, "") << json;
}

}  // namespace
}  // namespace zs
