// The native exporter (exporters/native): every scene under scenes/ written, read back and written
// again gives the same text and renders to the same pixels; hand-built scenes cover the kinds and
// fields those scenes do not (matrix transforms, inverse, clipped_by, merge, quadric forms, poly
// expressions, blob tracks, odd strings and numbers).
#include "exporters/native/native_exporter.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/model/animate.h"
#include "core/model/superquadric_expr.h"
#include "core/render/image_io.h"
#include "core/render/image_png.h"
#include "core/render/render.h"
#include "importers/native/native_importer.h"
#include "tests/scene_list.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 48, kHeight = 36;

// The text without comment lines: with comments on, a re-read scene's locations point into the
// written text, so only its comments may differ from the first writing.
std::string WithoutComments(const std::string &text) {
    std::istringstream in(text);
    std::string line, out;
    while (std::getline(in, line)) {
        size_t first = line.find_first_not_of(' ');
        if (first != std::string::npos && line[first] == '#') continue;
        out += line + "\n";
    }
    return out;
}

Image RenderSmall(const SceneDesc &scene) {
    RenderScene rs(scene, scene.settings.solver, kWidth, kHeight);
    RenderOptions opt;
    opt.width = kWidth;
    opt.height = kHeight;
    opt.maxDepth = scene.settings.maxDepth;
    opt.threads = 2;
    return rs.Render(opt).beauty;
}

// Bit for bit: the exporter must not move a single pixel.
void ExpectSameImage(const Image &a, const Image &b, const std::string &what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    ASSERT_EQ(a.pixels.size(), b.pixels.size()) << what;
    size_t differ = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        if (std::memcmp(&a.pixels[i], &b.pixels[i], sizeof(float)) != 0) ++differ;
    EXPECT_EQ(differ, 0u) << what << ": " << differ << " channel values differ";
}

// Writes, reads back and writes again; returns the re-read scene.
SceneDesc RoundTrip(const SceneDesc &scene, std::string *firstText = nullptr) {
    NativeWriteOptions plain;
    plain.comments = false;
    const std::string text = WriteNativeScene(scene);
    const std::string plainText = WriteNativeScene(scene, plain);
    EXPECT_EQ(WithoutComments(text), plainText) << "comments must be whole lines";
    SceneDesc back;
    try {
        back = ParseNativeScene(text, "written.yaml");
    } catch (const SceneError &e) {
        ADD_FAILURE() << "the written scene does not read back: " << e.what() << "\n" << text;
        return scene;
    }
    EXPECT_EQ(WriteNativeScene(back, plain), plainText) << text;
    EXPECT_EQ(WithoutComments(WriteNativeScene(back)), WithoutComments(text));
    if (firstText) *firstText = text;
    return back;
}

// ---- every scene --------------------------------------------------------------------------------

class NativeExportScenes : public testing::TestWithParam<std::string> {};

TEST_P(NativeExportScenes, RoundTripsTextAndPixels) {
    const std::string name = GetParam();
    const fs::path path = fs::path(ZEROSET_SOURCE_DIR) / "scenes" / (name + ".yaml");
    const SceneDesc scene = LoadNativeScene(path.string());
    std::string text;
    const SceneDesc back = RoundTrip(scene, &text);
    if (HasFailure()) return;

    const fs::path outDir = TestOutputDir("native-export");
    std::ofstream(outDir / (name + ".yaml")) << text;

    const Image image = RenderSmall(scene);
    // Two blank images would agree trivially.
    EXPECT_TRUE(std::any_of(image.pixels.begin(), image.pixels.end(),
                            [&](float v) { return v != image.pixels[0]; }))
        << name << " renders a uniform image";
    ExpectSameImage(image, RenderSmall(back), name);
    if (SceneIsAnimated(scene))
        for (double t : {0.5, 1.0, 2.5})
            ExpectSameImage(RenderSmall(SceneAtTime(scene, t)), RenderSmall(SceneAtTime(back, t)),
                            name + " at time " + std::to_string(t));
}

INSTANTIATE_TEST_SUITE_P(NativeExport, NativeExportScenes,
                         testing::ValuesIn(testing_util::SceneNames()),
                         [](const auto &info) { return info.param; });

// ---- hand-built scenes --------------------------------------------------------------------------

SceneDesc OneObject(ObjectDesc o) {
    SceneDesc s;
    s.camera.location = {0, 0, -5};
    s.objects.push_back(std::move(o));
    return s;
}

ObjectDesc Sphere(double r = 1, Point3 c = {0, 0, 0}) {
    ObjectDesc o;
    o.shape = SphereDesc{c, r};
    return o;
}

TEST(NativeExport, LocationCommentBeforeEachObject) {
    ObjectDesc o = Sphere();
    o.name = "ball";
    o.loc = {"scenes/foo.pov", 12, 3};
    ObjectDesc child = Sphere(0.5);
    child.loc = {"scenes/foo.pov", 14, 5};
    ObjectDesc u;
    u.shape = CsgDesc{CsgDesc::Op::Union, {child, Sphere(0.25, {1, 0, 0})}};
    u.loc = {"scenes/foo.pov", 13, 1};
    SceneDesc s = OneObject(o);
    s.objects.push_back(u);
    s.path = "scenes/foo.pov";
    const std::string text = WriteNativeScene(s);
    EXPECT_NE(text.find("# written by zeroset from scenes/foo.pov\nzeroset: 1\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("  # from scenes/foo.pov:12:3 (ball)\n  - name: ball\n"), std::string::npos)
        << text;
    EXPECT_NE(text.find("  # from scenes/foo.pov:13:1\n  - union:\n"), std::string::npos) << text;
    EXPECT_NE(text.find("      # from scenes/foo.pov:14:5\n      - sphere:"), std::string::npos)
        << text;
    NativeWriteOptions plain;
    plain.comments = false;
    EXPECT_EQ(WriteNativeScene(s, plain).find('#'), std::string::npos);
    RoundTrip(s);
}

TEST(NativeExport, MatrixInverseClippedMerge) {
    ObjectDesc a = Sphere(1, {-0.5, 0, 0});
    TransformOp m;
    m.kind = TransformOp::Kind::Matrix;
    m.m = {1, 0.25, 0, 0, 1, 0, 0.1, 0, 2, 0.3, -0.2, 1e-3};
    TransformOp sc;
    sc.kind = TransformOp::Kind::Scale;
    sc.v = {1, 2, 3};
    TransformOp un;
    un.kind = TransformOp::Kind::Scale;
    un.v = {0.5, 0.5, 0.5};
    a.transform.ops = {m, sc, un};
    ObjectDesc b = Sphere(1, {0.5, 0, 0});
    b.inverse = true;
    b.clippedBy = std::make_shared<const ObjectDesc>(Sphere(3));
    b.solver = "sturm";
    ObjectDesc merge;
    merge.shape = CsgDesc{CsgDesc::Op::Merge, {a, b}};
    merge.boundedBy = std::make_shared<const ObjectDesc>([] {
        ObjectDesc box;
        box.shape = BoxDesc{{-4, -4, -4}, {4, 4, 4}};
        return box;
    }());
    SceneDesc back = RoundTrip(OneObject(merge));
    const auto &csg = std::get<CsgDesc>(back.objects[0].shape);
    EXPECT_EQ(csg.op, CsgDesc::Op::Merge);
    ASSERT_EQ(csg.children.size(), 2u);
    ASSERT_EQ(csg.children[0].transform.ops.size(), 3u);
    EXPECT_EQ(csg.children[0].transform.ops[0].kind, TransformOp::Kind::Matrix);
    EXPECT_EQ(csg.children[0].transform.ops[0].m, m.m);
    EXPECT_EQ(csg.children[0].transform.ops[1].v, sc.v);
    EXPECT_EQ(csg.children[0].transform.ops[2].v, un.v);
    EXPECT_TRUE(csg.children[1].inverse);
    ASSERT_TRUE(csg.children[1].clippedBy);
    EXPECT_EQ(std::get<SphereDesc>(csg.children[1].clippedBy->shape).radius, 3);
    EXPECT_EQ(csg.children[1].solver, "sturm");
    ASSERT_TRUE(back.objects[0].boundedBy);
    EXPECT_TRUE(std::holds_alternative<BoxDesc>(back.objects[0].boundedBy->shape));
}

TEST(NativeExport, QuadricForms) {
    auto quadric = [](std::array<double, 10> c, std::string form) {
        ObjectDesc o;
        o.shape = QuadricDesc{c, std::move(form)};
        o.boundedBy = std::make_shared<const ObjectDesc>(Sphere(2));
        return o;
    };
    const double r = 0.1;  // r*r is not 0.01: the square root must find r again
    SceneDesc s = OneObject(quadric({1, 2, 4, 0.5, 0, 0, 0, 0, 0, -1}, "quadric"));
    s.objects.push_back(quadric({1, 0, 1, 0, 0, 0, 0, 0, 0, -r * r}, "cylinder"));
    s.objects.push_back(quadric({1, -0.36, 1, 0, 0, 0, 0, 0, 0, 0}, "cone"));
    s.objects.push_back(quadric({1, 0, 1, 0, 0, 0, 0, -1.5, 0, 0}, "paraboloid"));
    const double a = 0.3, b = 0.7;
    s.objects.push_back(
        quadric({1, -(a / b) * (a / b), 1, 0, 0, 0, 0, 0, 0, a * a}, "hyperboloid2"));
    s.objects.push_back(quadric({1, 2, 3, 0.2, 0.4, 0.6, 0.8, 1, 1.2, -1}, "matrix"));
    s.objects.push_back(quadric({2, 0, 1, 0, 0, 0, 0, 0, 0, -1}, "cylinder"));  // not a cylinder
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    EXPECT_NE(text.find("cylinder: {radius: 0.1}"), std::string::npos) << text;
    EXPECT_NE(text.find("hyperboloid2: {a: 0.3, b: 0.7}"), std::string::npos) << text;
    EXPECT_NE(text.find("matrix: [[1, 0.1, 0.2, 0.4], "), std::string::npos) << text;
    EXPECT_NE(text.find("# a cylinder, written as its coefficients A..J"), std::string::npos)
        << text;
    ASSERT_EQ(back.objects.size(), s.objects.size());
    for (size_t i = 0; i < s.objects.size(); ++i)
        EXPECT_EQ(std::get<QuadricDesc>(back.objects[i].shape).coef,
                  std::get<QuadricDesc>(s.objects[i].shape).coef)
            << i;
    EXPECT_EQ(std::get<QuadricDesc>(back.objects[1].shape).form, "cylinder");
    EXPECT_EQ(std::get<QuadricDesc>(back.objects[5].shape).form, "matrix");
    EXPECT_EQ(std::get<QuadricDesc>(back.objects[6].shape).form, "quadric");
}

TEST(NativeExport, QuadricSlabsRoundTrip) {
    // What the POV-Ray importer makes of cylinder and cone: a quadric cut to a slab.
    ObjectDesc closed, open;
    closed.shape = QuadricDesc{{1, 0, 1, 0, 0, 0, 0, 0, 0, -0.25}, "cylinder", QuadricSlab{0, 1}};
    open.shape =
        QuadricDesc{{1, -0.49, 1, 0, 0, 0, 0, -1.4, 0, -1}, "cone", QuadricSlab{-0.5, 2, true}};
    SceneDesc s = OneObject(closed);
    s.objects.push_back(open);
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    EXPECT_NE(text.find("cylinder: {radius: 0.5, slab: [0, 1]}"), std::string::npos) << text;
    EXPECT_NE(text.find("slab: [-0.5, 2], open: true"), std::string::npos) << text;
    ASSERT_EQ(back.objects.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        const auto &a = std::get<QuadricDesc>(s.objects[i].shape);
        const auto &b = std::get<QuadricDesc>(back.objects[i].shape);
        EXPECT_EQ(b.coef, a.coef) << i;
        ASSERT_TRUE(b.slab) << i;
        EXPECT_EQ(b.slab->ylo, a.slab->ylo);
        EXPECT_EQ(b.slab->yhi, a.slab->yhi);
        EXPECT_EQ(b.slab->open, a.slab->open);
    }
}

TEST(NativeExport, PolyExpressionOrTerms) {
    const std::string expr = "x^4 + 2*x^2*y^2 - 1.5*z + y*z/3 - 1";
    auto parsed = ParsePolyExpression(expr);
    ASSERT_TRUE(std::holds_alternative<Poly3>(parsed));
    PolyDesc withExpr{4, std::get<Poly3>(parsed).Terms(), expr};
    PolyDesc terms{6, {{2, 2, 2, 1}, {1, 0, 0, -0.1}, {0, 0, 0, -2}}, ""};
    PolyDesc stale{4, {{4, 0, 0, 1}, {0, 0, 0, -1}}, "x^4 + 7"};  // the text no longer matches
    SceneDesc s;
    for (const PolyDesc &p : {withExpr, terms, stale}) {
        ObjectDesc o;
        o.shape = p;
        o.boundedBy = std::make_shared<const ObjectDesc>(Sphere(2));
        s.objects.push_back(o);
    }
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    EXPECT_NE(text.find("poly: {degree: 4, expression: \"x^4 + 2*x^2*y^2 - 1.5*z + y*z/3 - 1\"}"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("poly: {degree: 6, terms: {x2y2z2: 1, x: -0.1, \"1\": -2}}"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("# written as terms; the source expression was: x^4 + 7"),
              std::string::npos)
        << text;
    for (size_t i = 0; i < 3; ++i) {
        const auto &p = std::get<PolyDesc>(back.objects[i].shape);
        const auto &q = std::get<PolyDesc>(s.objects[i].shape);
        EXPECT_EQ(p.terms, q.terms) << i;
        EXPECT_EQ(p.degree, q.degree) << i;
    }
    EXPECT_EQ(std::get<PolyDesc>(back.objects[0].shape).expression, expr);
}

TEST(NativeExport, BlobEveryComponentTracksAndTree) {
    using Type = BlobComponentDesc::Type;
    BlobDesc blob;
    blob.kernel = BlobKernel::Wyvill;
    blob.blend = BlobBlend::Max;
    blob.threshold = 0.45;
    auto comp = [](Type t, Point3 a, Point3 b = {}, Point3 c = {}) {
        BlobComponentDesc d;
        d.type = t;
        d.a = a;
        d.b = b;
        d.c = c;
        d.radius = 1.3;
        d.strength = -0.7;
        return d;
    };
    blob.components = {comp(Type::Point, {0, 0, 0}),
                       comp(Type::Segment, {0, 0, 0}, {1, 0, 0}),
                       comp(Type::Triangle, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
                       comp(Type::Ellipsoid, {0, 1, 0}),
                       comp(Type::Plane, {1, 1, 0}),
                       comp(Type::Cube, {0, 0, 1})};
    blob.components[3].size = {1, 0.5, 0.25};
    blob.components[3].rotate = {10, 20, 30};
    blob.components[4].size = {0.3, 0.4, 0};
    blob.components[5].size = {0.2, 0.2, 0.2};
    BlobTrackDesc pos{BlobTrackDesc::Param::PositionB,
                      BlobTrackDesc::Interp::Smooth,
                      1,
                      {0, 1, 2.5},
                      {{1, 0, 0}, {1, 1, 0}, {2, 0, 0.5}}};
    BlobTrackDesc thr{BlobTrackDesc::Param::Threshold,
                      BlobTrackDesc::Interp::Linear,
                      -1,
                      {0, 2},
                      {{0.45, 0, 0}, {0.6, 0, 0}}};
    blob.tracks = {pos, thr};
    blob.generated = "6 generated components (seed 3)";

    BlobTreeDesc tree;
    tree.kernel = BlobKernel::Gaussian;
    tree.threshold = 0.3;
    tree.root.op = BlobTreeNodeDesc::Op::Subtract;
    BlobTreeNodeDesc leafA, leafB, blend;
    leafA.leaf = comp(Type::Point, {0, 0, 0});
    leafA.leaf.strength = 1;
    leafB.leaf = comp(Type::Segment, {0, 0, 0}, {0, 2, 0});
    leafB.leaf.strength = 1;
    blend.op = BlobTreeNodeDesc::Op::Blend;
    blend.children = {leafA, leafB};
    tree.root.children = {blend, leafA};

    ObjectDesc o1, o2;
    o1.shape = blob;
    o2.shape = tree;
    SceneDesc s = OneObject(o1);
    s.objects.push_back(o2);
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    EXPECT_NE(text.find("# 6 generated components (seed 3)"), std::string::npos) << text;
    EXPECT_NE(text.find("{plane: [1, 1, 0], radius: 1.3, strength: -0.7, size: [0.3, 0.4]}"),
              std::string::npos)
        << text;
    const auto &b = std::get<BlobDesc>(back.objects[0].shape);
    EXPECT_EQ(b.kernel, blob.kernel);
    EXPECT_EQ(b.blend, blob.blend);
    EXPECT_EQ(b.threshold, blob.threshold);
    ASSERT_EQ(b.components.size(), blob.components.size());
    for (size_t i = 0; i < b.components.size(); ++i) {
        EXPECT_EQ(b.components[i].type, blob.components[i].type) << i;
        EXPECT_EQ(b.components[i].a, blob.components[i].a) << i;
        EXPECT_EQ(b.components[i].size, blob.components[i].size) << i;
        EXPECT_EQ(b.components[i].rotate, blob.components[i].rotate) << i;
        EXPECT_EQ(b.components[i].strength, blob.components[i].strength) << i;
    }
    ASSERT_EQ(b.tracks.size(), 2u);
    EXPECT_EQ(b.tracks[0].param, pos.param);
    EXPECT_EQ(b.tracks[0].interp, pos.interp);
    EXPECT_EQ(b.tracks[0].component, 1);
    EXPECT_EQ(b.tracks[0].times, pos.times);
    EXPECT_EQ(b.tracks[0].values, pos.values);
    EXPECT_EQ(b.tracks[1].param, thr.param);
    EXPECT_EQ(b.tracks[1].times, thr.times);
    const auto &t = std::get<BlobTreeDesc>(back.objects[1].shape);
    EXPECT_EQ(t.kernel, tree.kernel);
    EXPECT_EQ(t.root.op, BlobTreeNodeDesc::Op::Subtract);
    ASSERT_EQ(t.root.children.size(), 2u);
    EXPECT_EQ(t.root.children[0].op, BlobTreeNodeDesc::Op::Blend);
    EXPECT_EQ(t.root.children[0].children[1].leaf.b, leafB.leaf.b);
}

TEST(NativeExport, SuperquadricForms) {
    SceneDesc s;
    auto add = [&](ShapeDesc shape) {
        ObjectDesc o;
        o.shape = std::move(shape);
        s.objects.push_back(std::move(o));
    };
    add(SupertorusIsosurface(1.5, 0.4, 0.7, 2.2));
    add(BatmanIsosurface(0.35));
    IsosurfaceDesc changed = SupertorusIsosurface(1.5, 0.4, 0.7, 2.2);
    changed.threshold = 0.01;  // no longer what `supertorus` generates
    add(changed);
    add(RatioquadricDesc{RatioquadricDesc::Kind::Toroid, 0.5, 1.5, {1, 1, 1}, 1.2, 0.3});
    add(RatioquadricDesc{RatioquadricDesc::Kind::Ellipsoid, 0.5, 1.5, {1, 2, 0.5}, 1, 0.25});
    add(SuperellipsoidDesc{0.25, 3, {1, 0.5, 2}});
    add(TorusDesc{0.5, 0.75, TorusDesc::Sheets::Inner});
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    EXPECT_NE(text.find("supertorus: {major: 1.5, minor: 0.4, e: 0.7, n: 2.2}"), std::string::npos)
        << text;
    EXPECT_NE(text.find("batman: {depth: 0.7}"), std::string::npos) << text;
    EXPECT_NE(text.find("# a supertorus, written as a general isosurface"), std::string::npos)
        << text;
    EXPECT_EQ(std::get<IsosurfaceDesc>(back.objects[0].shape).form, "supertorus");
    EXPECT_EQ(std::get<IsosurfaceDesc>(back.objects[1].shape).params,
              std::get<IsosurfaceDesc>(s.objects[1].shape).params);
    EXPECT_EQ(std::get<IsosurfaceDesc>(back.objects[2].shape).threshold, 0.01);
    EXPECT_EQ(std::get<TorusDesc>(back.objects[6].shape).sheets, TorusDesc::Sheets::Inner);
}

// Every finish value, the interior's caustics and a texture's layers read back as written.
TEST(NativeExport, FinishInteriorAndLayersRoundTrip) {
    SceneDesc s;
    Material m;
    m.ambient = {0.1, 0.2, 0.3};
    m.emission = {0.05, 0.05, 0.05};
    m.diffuseBack = 0.25;
    m.metallic = 0.5;
    m.crand = 0.1;
    m.irid = 0.3;
    m.iridThickness = 0.4;
    m.iridTurbulence = 0.2;
    m.reflectionMax = {0.8, 0.7, 0.6};
    m.fresnel = true;
    m.reflectionFalloff = 2;
    m.reflectionExponent = 0.5;
    m.reflectionMetallic = 1;
    m.conserveEnergy = true;
    m.caustics = 0.7;
    Material below;
    below.color = {1, 0, 0};
    below.reflectionMin = below.reflectionMax = {0.3, 0.3, 0.3};
    m.under = {below, Material{}};
    Material backside;
    backside.color = {0, 0, 1};
    backside.phong = 0.5;
    m.inside = std::make_shared<const Material>(backside);
    s.materials["m"] = m;
    s.settings.iridWavelength = {0.6, 0.5, 0.4};
    s.settings.adaptive = {2, 0.125, 4, 0.5, 2.2};
    {
        // Patterned textures: a gradient map whose second texture is a checker of two.
        auto inner = std::make_shared<TextureMapDesc>();
        inner->pattern.kind = PatternDesc::Kind::Checker;
        Material a, b;
        a.color = {1, 0, 0};
        b.color = {0, 0, 1};
        b.phong = 0.5;
        inner->textures = {a, b};
        inner->objectFromPattern = Transform::Scale({2, 2, 2});
        auto map = std::make_shared<TextureMapDesc>();
        map->pattern.kind = PatternDesc::Kind::Gradient;
        map->pattern.gradient = {0, 1, 0};
        map->pattern.turbulence = {0.2, 0.2, 0.2};
        map->values = {0.25, 0.75};
        Material c;
        c.textureMap = inner;
        c.color = a.color;
        map->textures = {a, c};
        // A pigment with a pigment in a cell and one in a map entry.
        auto sub = std::make_shared<PigmentDesc>();
        sub->pattern.kind = PatternDesc::Kind::Bozo;
        sub->colorMap = {{0, {{1, 0, 0}}, nullptr}, {1, {{0, 1, 0}}, nullptr}};
        sub->objectFromPattern = Transform::Scale({0.5, 0.5, 0.5});
        auto outer = std::make_shared<PigmentDesc>();
        outer->pattern.kind = PatternDesc::Kind::Checker;
        outer->colors = {ColorFT{}, ColorFT{{0, 0, 1}}};
        outer->cellPigments = {sub, nullptr};
        auto mapped = std::make_shared<PigmentDesc>(*sub);
        mapped->colorMap = {{0, {{1, 1, 1}}, nullptr}, {0.5, ColorFT{}, outer}};
        a.pigment = mapped;
        map->textures[0] = a;
        Material patterned;
        patterned.textureMap = map;
        patterned.color = a.color;
        patterned.ior = 1.5;
        ObjectDesc o = Sphere();
        o.material = patterned;
        s.objects.push_back(o);
        auto avg = std::make_shared<TextureMapDesc>(*map);
        avg->average = true;
        avg->pattern = {};
        avg->pattern.kind = PatternDesc::Kind::Gradient;
        avg->values = {1, 3};
        patterned.textureMap = avg;
        o.material = patterned;
        s.objects.push_back(o);
    }
    ObjectDesc o = Sphere(1, {0, 0, 0});
    o.material = m;
    s.objects.insert(s.objects.begin(), o);
    ASSERT_EQ(s.objects.size(), 3u);
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    ASSERT_TRUE(back.objects[0].material);
    EXPECT_EQ(*back.objects[0].material, m) << text;
    EXPECT_EQ(back.materials.at("m"), m);
    EXPECT_EQ(back.settings.iridWavelength, s.settings.iridWavelength);
    ASSERT_EQ(back.objects.size(), s.objects.size());
    for (size_t i = s.objects.size() - 2; i < s.objects.size(); ++i) {
        ASSERT_TRUE(back.objects[i].material && back.objects[i].material->textureMap) << i;
        EXPECT_EQ(*back.objects[i].material, *s.objects[i].material) << i;
    }
    const AdaptiveAntialias &aa = back.settings.adaptive;
    EXPECT_EQ(aa.method, 2);
    EXPECT_EQ(aa.threshold, 0.125);
    EXPECT_EQ(aa.depth, 4);
    EXPECT_EQ(aa.jitter, 0.5);
    EXPECT_EQ(aa.gamma, 2.2);
    EXPECT_NE(text.find("layers:"), std::string::npos) << text;
}

// Cells, crackle with its modifiers, ripples and waves with their count, pigment_pattern (a
// pigment inside the pattern, as a pigment and as a normal) and an image map write and read back
// the same.
TEST(NativeExport, CellularWaveAndPigmentPatternsRoundTrip) {
    SceneDesc s;
    auto pigment = [](PatternDesc::Kind kind) {
        auto p = std::make_shared<PigmentDesc>();
        p->pattern.kind = kind;
        p->colorMap = {{0, {{1, 0, 0}}, nullptr}, {1, {{0, 0, 1}}, nullptr}};
        return p;
    };
    using K = PatternDesc::Kind;
    auto crackle = pigment(K::Crackle);
    crackle->pattern.crackleForm = {1, -0.5, 0.25};
    crackle->pattern.crackleMetric = 3;
    crackle->pattern.crackleOffset = 0.1;
    crackle->pattern.crackleSolid = true;
    auto waves = pigment(K::Waves);
    waves->pattern.waves = 4;
    auto inner = pigment(K::Cells);
    inner->objectFromPattern = Transform::Scale({0.5, 0.5, 0.5});
    auto outer = pigment(K::PigmentPattern);
    outer->pattern.pigment = inner;
    outer->pattern.turbulence = {0.1, 0.1, 0.1};
    // Every kind of warp, a transform among them.
    {
        WarpDesc turb, transform, repeat, hole;
        turb.kind = WarpDesc::Kind::Turbulence;
        turb.turbulence = {0.3, 0.2, 0.1};
        turb.octaves = 3;
        transform.transform = Transform::Scale({2, 1, 1});
        repeat.kind = WarpDesc::Kind::Repeat;
        repeat.axis = 1, repeat.width = 0.5, repeat.offset = {0.1, 0, 0}, repeat.flip = {-1, 1, 1};
        hole.kind = WarpDesc::Kind::BlackHole;
        hole.center = {1, 1, 1}, hole.radius = 0.5, hole.strength = 2, hole.inverse = true;
        hole.repeats = true, hole.repeat = {3, 3, 0}, hole.uncertain = true;
        hole.uncertainty = {0.2, 0.2, 0};
        crackle->pattern.warps = {turb, transform, repeat, hole};
    }
    auto normal = std::make_shared<NormalDesc>();
    normal->pattern = outer->pattern;
    auto ripples = std::make_shared<NormalDesc>();
    ripples->pattern.kind = K::Ripples;
    ripples->pattern.waves = 7;
    for (const auto &[pig, nd] : {std::pair{crackle, normal}, std::pair{waves, ripples},
                                  std::pair{outer, std::shared_ptr<NormalDesc>()}}) {
        Material m;
        m.pigment = pig;
        m.normal = nd;
        ObjectDesc o = Sphere();
        o.material = m;
        s.objects.push_back(o);
    }
    // An image map, read from a file beside nothing in particular (the written scene names it
    // by its full path).
    const std::filesystem::path png = std::filesystem::temp_directory_path() /
                                      ("zs_export_im_" + std::to_string(getpid()) + ".png");
    StoredImage pixels;
    pixels.width = 2, pixels.height = 2, pixels.channels = 3;
    pixels.sampleType = "uint8", pixels.sampleBytes = 1;
    pixels.bytes = {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120};
    ASSERT_EQ(WriteStoredPng(png.string(), pixels), "");
    SceneDesc withImage = ParseNativeScene(
        "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n    material: {pigment: {pattern: "
        "image_map, file: '" +
            png.string() +
            "', map_type: 5, interpolate: 4, gamma: srgb, "
            "repeat: [1, 2], image_offset: [0.25, 0]}}\n",
        "im.yaml");
    s.objects.push_back(withImage.objects.at(0));
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    std::filesystem::remove(png);
    ASSERT_EQ(back.objects.size(), s.objects.size());
    for (size_t i = 0; i < s.objects.size(); ++i) {
        ASSERT_TRUE(back.objects[i].material) << i;
        EXPECT_EQ(*back.objects[i].material, *s.objects[i].material) << i << "\n" << text;
    }
    EXPECT_NE(text.find("number_of_waves: 7"), std::string::npos) << text;
    const ImagePixels &a = *s.objects.back().material->pigment->pattern.image->pixels;
    const ImagePixels &b = *back.objects.back().material->pigment->pattern.image->pixels;
    EXPECT_EQ(a.rgbft, b.rgbft);
}

// Function patterns (their expression and the pattern and pigment functions it calls), average
// pigments (weights in any order), normal maps (per cell, nested, averaged) and a rainbow read
// back as they were, and render the same.
TEST(NativeExport, FunctionAndAveragePigmentsRoundTrip) {
    const std::string yaml = R"yaml(zeroset: 1
camera: {location: [0, 0, -4], look_at: [0, 0, 0]}
lights: [{position: [3, 4, -5]}]
rainbow:
  - angle: 10
    width: 8
    direction: [0, 0.1, 1]
    arc_angle: 150
    falloff_angle: 90
    color_map: [[0, [1, 0, 0, 0.5, 0.2]], [1, [0, 0, 1, 0.5, 0.2]]]
objects:
  - sphere: {radius: 1}
    material:
      pigment:
        pattern: function
        function: "0.5*wood(x, y, z) + P.gray(2*x, y, z) - P.transmit(x, y, z)"
        functions:
          - name: wood
            pattern: {pattern: wood, turbulence: [0.1, 0.1, 0.1], transform: [{scale: 0.3}]}
          - name: P
            pigment:
              pattern: checker
              colors: [[1, 0, 0], {pattern: bozo, color_map: [[0, [0, 0, 1]], [1, [1, 1, 1]]]}]
        color_map: [[0, [0, 0, 0]], [1, [1, 0.5, 0]]]
  - sphere: {radius: 0.5, center: [-1.5, 0, 0]}
    material:
      color: [0.8, 0.8, 0.8]
      normal:
        pattern: checker
        normal_map:
          - [0, {pattern: bozo, form: bumps, bump_size: 0.6, transform: [{scale: 0.1}]}]
          - [1, null]
  - sphere: {radius: 0.5, center: [0, 1.5, 0]}
    material:
      color: [0.8, 0.8, 0.8]
      normal:
        pattern: average
        normal_map:
          - [2, {pattern: ripples, bump_size: 1}]
          - [1, {pattern: gradient, gradient: [1, 0, 0], bump_size: 0.5,
                 normal_map: [[0, null], [1, {pattern: bozo, form: dents}]]}]
  - sphere: {radius: 0.5, center: [1.5, 0, 0]}
    material:
      pigment:
        pattern: average
        color_map:
          - [2, [1, 0, 0]]
          - - 0.5
            - {pattern: gradient, gradient: [0, 1, 0], color_map: [[0, [0, 0, 0]], [1, [0, 1, 0]]]}
)yaml";
    SceneDesc s = ParseNativeScene(yaml, "fn.yaml");
    const PigmentDesc &fn = *s.objects.at(0).material->pigment;
    ASSERT_TRUE(fn.pattern.function);
    ASSERT_EQ(fn.pattern.function->functions.size(), 2u);
    EXPECT_FALSE(fn.pattern.function->functions[0].pigment);
    EXPECT_TRUE(fn.pattern.function->functions[1].pigment);
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    ASSERT_EQ(back.objects.size(), s.objects.size());
    for (size_t i = 0; i < s.objects.size(); ++i) {
        ASSERT_TRUE(back.objects[i].material) << i;
        EXPECT_EQ(*back.objects[i].material, *s.objects[i].material) << i << "\n" << text;
    }
    ASSERT_EQ(back.rainbows.size(), 1u);
    EXPECT_EQ(back.rainbows[0].arcAngle, 150);
    EXPECT_EQ(back.rainbows[0].falloffAngle, 90);
    EXPECT_EQ(back.rainbows[0].colorMap, s.rainbows[0].colorMap);
    // The pixels too: the expression is compiled again from its text.
    const Image image = RenderSmall(s);
    EXPECT_TRUE(std::any_of(image.pixels.begin(), image.pixels.end(),
                            [&](float v) { return v != image.pixels[0]; }));
    ExpectSameImage(image, RenderSmall(back), "function and average pigments");
    // Bad input is refused where it is.
    for (const auto &[bad, message] : std::vector<std::pair<std::string, std::string>>{
             {"function: \"F(x, y, z)\"", "unknown function 'F'"},
             {"function: \"P.red(x, y, z)\"\n        functions: [{name: P, pattern: {pattern: "
              "bozo}}]",
              "unknown name"},
             {"function: \"x\"\n        functions: [{name: 'a b', pattern: {pattern: bozo}}]",
              "letters, digits"},
             {"function: \"x\"\n        functions: [{name: F, pattern: {pattern: bozo}, "
              "pigment: {pattern: bozo}}]",
              "one of 'pattern'"},
         }) {
        const std::string doc =
            "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n    material:\n"
            "      pigment:\n        pattern: function\n        " +
            bad + "\n        color_map: [[0, [0, 0, 0]], [1, [1, 1, 1]]]\n";
        try {
            ParseNativeScene(doc, "bad.yaml");
            ADD_FAILURE() << doc;
        } catch (const std::exception &e) {
            EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos) << e.what();
        }
    }
}

// A normal's image map is POV-Ray's bump map, a texture map's its material map: the values as
// stored (this sRGB-tagged file is not decoded), and they read back the same.
TEST(NativeExport, BumpAndMaterialMapsRoundTrip) {
    const std::filesystem::path png = std::filesystem::temp_directory_path() /
                                      ("zs_export_bump_" + std::to_string(getpid()) + ".png");
    StoredImage pixels;
    pixels.colorSpace = "sRGB";
    pixels.width = 2, pixels.height = 1, pixels.channels = 1;
    pixels.sampleType = "uint8", pixels.sampleBytes = 1;
    pixels.bytes = {10, 188};
    ASSERT_EQ(WriteStoredPng(png.string(), pixels), "");
    SceneDesc s = ParseNativeScene(
        "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n    material: {normal: {pattern: "
        "image_map, file: '" +
            png.string() + "', map_type: 1, interpolate: 2, bump_size: 2}}\n",
        "bump.yaml");
    const NormalDesc &nd = *s.objects.at(0).material->normal;
    ASSERT_TRUE(nd.pattern.image && nd.pattern.image->bump);
    EXPECT_NEAR(nd.pattern.image->pixels->rgbft[5], 188 / 255.0, 1e-7);
    // A texture map over an image is a material map: its textures listed, its image as stored.
    SceneDesc mm = ParseNativeScene(
        "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n    material: {texture_map: {pattern: "
        "image_map, file: '" +
            png.string() + "', textures: [{color: [1, 0, 0]}, {color: [0, 0, 1]}]}}\n",
        "mm.yaml");
    const TextureMapDesc &map = *mm.objects.at(0).material->textureMap;
    ASSERT_EQ(map.textures.size(), 2u);
    ASSERT_TRUE(map.pattern.image && map.pattern.image->bump);
    EXPECT_NEAR(map.pattern.image->pixels->rgbft[5], 188 / 255.0, 1e-7);
    s.objects.push_back(mm.objects.at(0));
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    std::filesystem::remove(png);
    ASSERT_EQ(back.objects.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        ASSERT_TRUE(back.objects.at(i).material);
        EXPECT_EQ(*back.objects.at(i).material, *s.objects.at(i).material) << text;
    }
}

// A mesh's texture coordinates and a uv_mapping pigment come back as they went.
TEST(NativeExport, MeshTextureCoordinatesRoundTrip) {
    SceneDesc s = ParseNativeScene(R"(zeroset: 1
objects:
  - mesh: {vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]],
           uvs: [[0.25, 0.5, 2, 0, -1, 3.125]]}
    material: {pigment: {pattern: checker, colors: [[1, 1, 1], [0, 0, 0]], uv_mapping: true,
                         transform: [{scale: 0.5}]}}
)",
                                   "uv.yaml");
    const MeshData &d = *std::get<MeshDesc>(s.objects.at(0).shape).data;
    ASSERT_EQ(d.uvs.size(), 1u);
    EXPECT_EQ(d.uvs[0], (std::array<float, 6>{0.25f, 0.5f, 2, 0, -1, 3.125f}));
    ASSERT_TRUE(s.objects.at(0).material->pigment->uvMapping);
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    EXPECT_EQ(std::get<MeshDesc>(back.objects.at(0).shape).data->uvs, d.uvs) << text;
    EXPECT_EQ(*back.objects.at(0).material, *s.objects.at(0).material) << text;
    // One item per triangle, six numbers each; uv_mapping only on a material's own pigment.
    EXPECT_THROW(ParseNativeScene("zeroset: 1\nobjects:\n  - mesh: {vertices: [[0, 0, 0], [1, 0, "
                                  "0], [0, 1, 0]], triangles: [[0, 1, 2]], uvs: []}\n",
                                  "bad.yaml"),
                 SceneError);
    try {
        ParseNativeScene(
            "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n    material: {pigment: "
            "{pattern: checker, colors: [{pattern: bozo, uv_mapping: true, "
            "color_map: [[0, [1, 1, 1]]]}, [0, 0, 0]]}}\n",
            "nested.yaml");
        ADD_FAILURE() << "a nested uv_mapping was accepted";
    } catch (const SceneError &e) {
        EXPECT_NE(std::string(e.what()).find("uv_mapping belongs on a material's pigment"),
                  std::string::npos)
            << e.what();
    }
}

// A blob component's own material, inline or by name, comes back on that component.
TEST(NativeExport, BlobComponentMaterialsRoundTrip) {
    SceneDesc s = ParseNativeScene(R"(zeroset: 1
materials:
  blue: {color: [0, 0, 1], phong: 0.5}
objects:
  - blob:
      threshold: 0.5
      components:
        - {point: [-0.6, 0, 0], radius: 1, strength: 1,
           material: {pigment: {pattern: checker, colors: [[1, 0, 0], [1, 1, 1]],
                                transform: [{scale: 0.25}]}}}
        - {point: [0.6, 0, 0], radius: 1, strength: 1, material: blue}
        - {point: [0, 1, 0], radius: 1, strength: 1}
    material: {color: [0, 1, 0]}
)",
                                   "blobtex.yaml");
    const BlobDesc &b = std::get<BlobDesc>(s.objects.at(0).shape);
    ASSERT_EQ(b.components.size(), 3u);
    ASSERT_TRUE(b.components[0].material && b.components[0].material->pigment);
    ASSERT_TRUE(b.components[1].material);
    EXPECT_EQ(b.components[1].material->phong, 0.5);
    EXPECT_FALSE(b.components[2].material);
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    const BlobDesc &bb = std::get<BlobDesc>(back.objects.at(0).shape);
    ASSERT_EQ(bb.components.size(), 3u);
    for (size_t i = 0; i < 2; ++i) {
        ASSERT_TRUE(bb.components[i].material) << i << text;
        EXPECT_EQ(*bb.components[i].material, *b.components[i].material) << i << text;
    }
    EXPECT_FALSE(bb.components[2].material) << text;
    EXPECT_THROW(ParseNativeScene("zeroset: 1\nobjects:\n  - blob: {components: [{point: [0, 0, "
                                  "0], material: nosuch}]}\n",
                                  "bad.yaml"),
                 SceneError);
}

TEST(NativeExport, StringsAndNumbers) {
    SceneDesc s;
    Material m;
    m.color = {0.1, 1.0 / 3, 2.0 / 3};
    m.phong = 1e-300;
    m.diffuseBack = -0.0;
    s.materials["true"] = m;      // a word YAML would read as a boolean
    s.materials["a: b # c"] = m;  // a key that needs quotes
    ObjectDesc o = Sphere(std::nextafter(1.0, 2.0), {1e22, -0.0, 1e-300});
    o.name = "say \"hi\"\n\tback\\slash: #1";
    o.materialName = "true";
    o.material = m;
    ObjectDesc p;
    IsosurfaceDesc iso;
    iso.expression = "sqrt(x*x + y*y + z*z) - r";
    iso.constants = {{"r", 0.7}};
    p.shape = iso;
    p.materialName = "a: b # c";
    p.material = m;
    ObjectDesc ghost = Sphere();
    ghost.materialName = "ghost";  // names a material the scene does not define
    s.objects = {o, p, ghost};
    s.settings.width = 33;
    s.settings.solver = "newton-bisection";
    s.camera.angle = 1.0 / 7;
    s.camera.lookAt = Point3{0, 0, 1};
    s.lights.push_back(LightDesc::PointLight({1e-5, 123456789.125, -7}, {0.25, 0.5, 1}));
    std::string text;
    SceneDesc back = RoundTrip(s, &text);
    const ObjectDesc &bo = back.objects[0];
    EXPECT_EQ(bo.name, o.name);
    EXPECT_EQ(bo.materialName, "true");
    ASSERT_TRUE(bo.material);
    EXPECT_EQ(*bo.material, m);
    EXPECT_TRUE(std::signbit(bo.material->diffuseBack));
    const auto &sp = std::get<SphereDesc>(bo.shape);
    EXPECT_EQ(sp.radius, std::nextafter(1.0, 2.0));
    EXPECT_EQ(sp.center, (Point3{1e22, -0.0, 1e-300}));
    EXPECT_TRUE(std::signbit(sp.center.y));
    EXPECT_EQ(back.settings.width, 33);
    EXPECT_EQ(back.settings.solver, "newton-bisection");
    EXPECT_EQ(*back.camera.angle, 1.0 / 7);
    EXPECT_EQ(back.lights[0].position, s.lights[0].position);
    EXPECT_NE(text.find("color: [0.1, 0.3333333333333333, 0.6666666666666666]"), std::string::npos)
        << text;
    EXPECT_NE(text.find("settings: {width: 33, solver: newton-bisection}\n"), std::string::npos)
        << text;
    EXPECT_EQ(text.find("height:"), std::string::npos) << "defaults are left out\n" << text;
    EXPECT_NE(text.find("# material 'ghost' left out: the scene defines none of that name"),
              std::string::npos)
        << text;
}

TEST(NativeExport, NonFiniteNumberIsAnError) {
    ObjectDesc o = Sphere(std::numeric_limits<double>::infinity());
    o.loc = {"x.pov", 3, 4};
    EXPECT_THROW(WriteNativeScene(OneObject(o)), SceneError);
}

}  // namespace
}  // namespace zs
