#include <gtest/gtest.h>

#include "core/expr/expr.h"
#include "importers/native/native_importer.h"

namespace zs {
namespace {

const char *kHead = "zeroset: 1\nobjects:\n";

SceneError Error(const std::string &objects) {
    try {
        ParseNativeScene(std::string(kHead) + objects, "t.yaml");
    } catch (const SceneError &e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << objects;
    return SceneError({}, "");
}

TEST(SuperquadricImportTest, ReadsEveryKind) {
    SceneDesc s = ParseNativeScene(std::string(kHead) +
                                       "  - superellipsoid: { e: 0.5, n: 2, radii: [1, 2, 3] }\n"
                                       "  - supertorus: { major: 1, minor: 0.3, e: 0.5, n: 1.5 }\n"
                                       "  - ratioquadric: { shape: toroid, major: 1, minor: 0.3 }\n"
                                       "  - ratioquadric: { e: 0.3, n: 0.7, radii: [1, 1, 2] }\n"
                                       "  - batman: { depth: 2 }\n"
                                       "  - isosurface:\n"
                                       "      function: \"x*x + y*y + z*z - r^2\"\n"
                                       "      constants: { r: 0.5 }\n"
                                       "      contained_by: [[-1, -1, -1], [1, 1, 1]]\n"
                                       "      threshold: 0.1\n",
                                   "t.yaml");
    ASSERT_EQ(s.objects.size(), 6u);
    const auto &se = std::get<SuperellipsoidDesc>(s.objects[0].shape);
    EXPECT_EQ(se.e, 0.5);
    EXPECT_EQ(se.n, 2);
    EXPECT_EQ(se.radii, Vec3(1, 2, 3));
    const auto &st = std::get<IsosurfaceDesc>(s.objects[1].shape);
    EXPECT_EQ(st.form, "supertorus");
    EXPECT_EQ(std::get<RatioquadricDesc>(s.objects[2].shape).kind, RatioquadricDesc::Kind::Toroid);
    EXPECT_EQ(std::get<RatioquadricDesc>(s.objects[3].shape).radii, Vec3(1, 1, 2));
    EXPECT_EQ(std::get<IsosurfaceDesc>(s.objects[4].shape).form, "batman");
    const auto &iso = std::get<IsosurfaceDesc>(s.objects[5].shape);
    ASSERT_TRUE(iso.program);
    EXPECT_DOUBLE_EQ((*iso.program)({0.5, 0, 0}), 0);
    EXPECT_EQ(iso.threshold, 0.1);
}

TEST(SuperquadricImportTest, ExpressionErrorsPointIntoTheString) {
    // Line 4, the value starts at column 17 ("      function: " is 16 characters), the quote
    // adds one: offset k is at column 18 + k.
    SceneError e = Error("  - isosurface:\n      function: \"x + foo(y)\"\n");
    EXPECT_EQ(e.Loc().line, 4);
    EXPECT_EQ(e.Loc().column, 18 + 4);
    EXPECT_NE(e.Message().find("unknown function 'foo'"), std::string::npos) << e.Message();

    e = Error("  - isosurface:\n      function: x + pow(y)\n");
    EXPECT_EQ(e.Loc().line, 4);
    EXPECT_EQ(e.Loc().column, 17 + 4);
    EXPECT_NE(e.Message().find("'pow' takes 2 arguments, got 1"), std::string::npos) << e.Message();

    e = Error("  - isosurface:\n      function: |\n        x*x +\n          $ y\n");
    EXPECT_EQ(e.Loc().line, 6);
    EXPECT_EQ(e.Loc().column, 11);
    EXPECT_NE(e.Message().find("'$'"), std::string::npos) << e.Message();
}

TEST(SuperquadricImportTest, BadValuesAreReportedWhereWritten) {
    SceneError e = Error("  - superellipsoid: { e: 0, n: 1 }\n");
    EXPECT_EQ(e.Loc().line, 3);
    EXPECT_NE(e.Message().find("e must be in"), std::string::npos) << e.Message();
    e = Error("  - superellipsoid: { e: 1, m: 1 }\n");
    EXPECT_NE(e.Message().find("'m'"), std::string::npos) << e.Message();
    e = Error("  - supertorus: { major: 0.3, minor: 0.5 }\n");
    EXPECT_NE(e.Message().find("minor < major"), std::string::npos) << e.Message();
    e = Error("  - ratioquadric: { shape: cube }\n");
    EXPECT_NE(e.Message().find("unknown ratioquadric shape 'cube'"), std::string::npos);
    e = Error("  - ratioquadric: { shape: toroid, radii: [1, 1, 1] }\n");
    EXPECT_NE(e.Message().find("'radii' is for shape: ellipsoid"), std::string::npos);
    e = Error("  - isosurface: { contained_by: [[0, 0, 0], [1, 1, 1]] }\n");
    EXPECT_NE(e.Message().find("needs a 'function'"), std::string::npos);
    e = Error("  - isosurface: { function: x, contained_by: [[0, 0, 0], [1, 0, 1]] }\n");
    EXPECT_NE(e.Message().find("flat"), std::string::npos);
    e = Error("  - isosurface: { function: x, constants: { x: 2 } }\n");
    EXPECT_NE(e.Message().find("hide a built-in"), std::string::npos);
}

TEST(SuperquadricImportTest, IsosurfaceOpenAndSphereContainer) {
    SceneDesc s = ParseNativeScene(
        std::string(kHead) +
            "  - isosurface:\n"
            "      function: \"y\"\n"
            "      open: true\n"
            "      contained_by: { sphere: { center: [1, 2, 3], radius: 0.5 } }\n"
            "  - isosurface: { function: \"y\", contained_by: { box: [[0, 0, 0], [1, 2, 3]] } }\n",
        "t.yaml");
    ASSERT_EQ(s.objects.size(), 2u);
    const auto &a = std::get<IsosurfaceDesc>(s.objects[0].shape);
    EXPECT_TRUE(a.open);
    EXPECT_TRUE(a.sphereContainer);
    EXPECT_EQ(a.sphereCenter, Vec3(1, 2, 3));
    EXPECT_EQ(a.sphereRadius, 0.5);
    EXPECT_EQ(a.boxMin, Vec3(0.5, 1.5, 2.5));
    const auto &b = std::get<IsosurfaceDesc>(s.objects[1].shape);
    EXPECT_FALSE(b.open);
    EXPECT_FALSE(b.sphereContainer);
    EXPECT_EQ(b.boxMax, Vec3(1, 2, 3));
    EXPECT_NE(Error("  - isosurface: { function: y, open: maybe }\n").what(), std::string());
    std::string m =
        Error("  - isosurface: { function: y, contained_by: { sphere: { radius: -1 } } }\n").what();
    EXPECT_NE(m.find("radius"), std::string::npos) << m;
    m = Error("  - isosurface: { function: y, contained_by: { cone: 1 } }\n").what();
    EXPECT_NE(m.find("cone"), std::string::npos) << m;
}

}  // namespace
}  // namespace zs
