// Limits at the library level: parsing --limit, Validate() on trees deeper than any stack allows,
// every recursive pass at the deepest allowed tree, and the isosurface subdivision counter.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/build/build.h"
#include "core/expr/expr.h"
#include "core/math/stats.h"
#include "core/model/animate.h"
#include "core/model/limits.h"
#include "core/model/scene.h"
#include "core/render/render.h"
#include "core/shapes/isosurface.h"
#include "core/solvers/root_solver.h"
#include "exporters/native/native_exporter.h"
#include "exporters/pov/pov_exporter.h"

namespace zs {
namespace {

SceneDesc NestedScene(int depth, CsgDesc::Op op = CsgDesc::Op::Union) {
    SceneDesc s;
    s.path = "nested";
    s.camera.location = {0, 0, -5};
    s.camera.lookAt = Point3(0, 0, 0);
    s.lights.push_back({});
    // Built from the inside out, without recursion.
    ObjectDesc o;
    o.shape = SphereDesc{};
    for (int i = 1; i < depth; ++i) {
        CsgDesc c;
        c.op = op;
        c.children.push_back(std::move(o));
        if (op != CsgDesc::Op::Union) {
            ObjectDesc big;
            big.shape = SphereDesc{{0, 0, 0}, 1.5};
            c.children.push_back(std::move(big));
        }
        o = ObjectDesc{};
        o.shape = std::move(c);
        o.loc = {"nested", i, 1};
    }
    s.objects.push_back(std::move(o));
    return s;
}

TEST(SceneLimits, SetLimitParsesNamesAndRanges) {
    Limits l;
    EXPECT_EQ(SetLimit(l, "csg_depth=12"), "");
    EXPECT_EQ(l.csgDepth, 12);
    EXPECT_EQ(SetLimit(l, "image_pixels=4096"), "");
    EXPECT_EQ(l.imagePixels, 4096);
    EXPECT_NE(SetLimit(l, "csg_depth=0").find("1..100000"), std::string::npos);
    EXPECT_NE(SetLimit(l, "csg_depth=1e3").find("expects an integer"), std::string::npos);
    EXPECT_NE(SetLimit(l, "nope=1").find("unknown limit 'nope'"), std::string::npos);
    EXPECT_NE(SetLimit(l, "csg_depth").find("NAME=VALUE"), std::string::npos);
    EXPECT_EQ(l.csgDepth, 12);  // failures change nothing
    // Every table entry's default lies in its accepted range.
    Limits def;
    for (const LimitInfo &info : LimitTable()) {
        EXPECT_GE(def.*info.field, info.min) << info.name;
        EXPECT_LE(def.*info.field, info.max) << info.name;
    }
}

TEST(SceneLimits, ImageSizeCheck) {
    Limits l;
    EXPECT_EQ(CheckImageSize(16384, 6000, l), "");
    EXPECT_NE(CheckImageSize(16385, 1, l).find("image_side"), std::string::npos);
    EXPECT_NE(CheckImageSize(16384, 16384, l).find("image_pixels"), std::string::npos);
    EXPECT_NE(CheckImageSize(0, 5, l).find("at least 1x1"), std::string::npos);
}

TEST(SceneLimits, ValidateRefusesTenThousandLevelsWithoutRecursing) {
    SceneDesc s = NestedScene(10000);
    try {
        Validate(s);
        FAIL() << "accepted";
    } catch (const SceneError &e) {
        EXPECT_NE(e.Message().find("limit csg_depth = 1000"), std::string::npos) << e.what();
        EXPECT_GT(e.Loc().line, 0);
    }
    EXPECT_EQ(ObjectDepth(s.objects[0]), 10000);
}

TEST(SceneLimits, ValidateCountsObjects) {
    SceneDesc s = NestedScene(1);
    for (int i = 0; i < 9; ++i) s.objects.push_back(s.objects[0]);
    s.limits.objects = 9;
    EXPECT_THROW(Validate(s), SceneError);
    s.limits.objects = 10;
    EXPECT_NO_THROW(Validate(s));
}

// The deepest tree the limit lets through goes through every recursive pass: validation,
// building, rendering, both exporters, animation and WithSolver.
TEST(SceneLimits, EveryPassHandlesTheDeepestAllowedTree) {
    for (CsgDesc::Op op : {CsgDesc::Op::Union, CsgDesc::Op::Intersection}) {
        SceneDesc s = NestedScene(1000, op);
        ASSERT_NO_THROW(Validate(s));
        SceneDesc animated = SceneAtTime(s, 0.5);
        EXPECT_FALSE(SceneIsAnimated(animated));
        SceneDesc solved = WithSolver(s, "sturm");
        EXPECT_EQ(ObjectDepth(solved.objects[0]), 1000);
        PovExportOptions po;
        EXPECT_NE(ExportPov(s, po).find("sphere"), std::string::npos);
        EXPECT_NE(WriteNativeScene(s).find("sphere"), std::string::npos);
        RenderScene rs(s, "auto", 8, 6);
        RenderOptions ro;
        ro.width = 8;
        ro.height = 6;
        ro.threads = 2;
        RenderResult r = rs.Render(ro);
        EXPECT_GT(r.stats.hits, 0u);
    }
}

TEST(SceneLimits, IsosurfaceSubdivisionLimitIsCounted) {
    auto parse = [](const char *text) {
        auto p = ParseExpression(text);
        return std::make_shared<const ExprProgram>(std::get<ExprProgram>(p));
    };
    Bounds3 box(Point3(-1, -1, -1), Point3(1, 1, 1));
    Ray ray{{0.1, 0.2, -5}, {0, 0, 1}};
    double ts[8];
    // 0 on the whole box: nothing is ever decided.
    IsoSurface plateau(Transform(), nullptr, &GetRootSolver("auto"), parse("0*x"), box, 0);
    plateau.SetSubdivisionLimits(10, 40);
    Stats before = ThreadStats();
    plateau.Crossings(ray, 0, 100, ts, 8);
    EXPECT_EQ((ThreadStats() - before).isoLimitRays, 1u);
    // A sphere is decided long before.
    IsoSurface sphere(Transform(), nullptr, &GetRootSolver("auto"), parse("x*x+y*y+z*z-0.5"), box,
                      0);
    before = ThreadStats();
    EXPECT_EQ(sphere.Crossings(ray, 0, 100, ts, 8), 2);
    EXPECT_EQ((ThreadStats() - before).isoLimitRays, 0u);
}

TEST(SceneLimits, ExpressionTreeHeightIsBounded) {
    std::string chain = "x";
    for (int i = 0; i < 1100; ++i) chain += "+x";
    auto r = ParseExpression(chain);
    ASSERT_TRUE(std::holds_alternative<ExprError>(r));
    EXPECT_NE(std::get<ExprError>(r).message.find("deeper than 1000"), std::string::npos);
    // Just below the bound every pass still works (compiled, printed, made a polynomial).
    chain = "x";
    for (int i = 0; i < 990; ++i) chain += "+x";
    auto ok = ParseExpression(chain);
    ASSERT_TRUE(std::holds_alternative<ExprProgram>(ok));
    const ExprProgram &p = std::get<ExprProgram>(ok);
    EXPECT_DOUBLE_EQ(p({1, 0, 0}), 991);
    EXPECT_FALSE(p.ToPov().empty());
    EXPECT_TRUE(p.ToPoly().has_value());
}

}  // namespace
}  // namespace zs
