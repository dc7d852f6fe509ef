#include "importers/native/native_importer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/render/image_io.h"
#include "core/render/image_png.h"
#include "core/solvers/root_solver.h"

namespace zs {
namespace {

// 1-based line and column of the first occurrence of `needle` in `text`, found independently of
// yaml-cpp so that the tests pin the reported place exactly.
std::pair<int, int> Where(const std::string &text, const std::string &needle) {
    size_t pos = text.find(needle);
    EXPECT_NE(pos, std::string::npos) << "test bug: '" << needle << "' not in the text";
    int line = 1;
    size_t lineStart = 0;
    for (size_t i = 0; i < pos; ++i)
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    return {line, static_cast<int>(pos - lineStart) + 1};
}

struct Err {
    bool thrown = false;
    FileLoc loc;
    std::string message, what;
};

Err ParseError(const std::string &text) {
    Err e;
    try {
        ParseNativeScene(text, "t.yaml");
    } catch (const SceneError &x) {
        e = {true, x.Loc(), x.Message(), x.what()};
    }
    return e;
}

// Expects an error at the first occurrence of `at` whose message contains `part`.
void ExpectErrorAt(const std::string &text, const std::string &at, const std::string &part) {
    SCOPED_TRACE(text);
    Err e = ParseError(text);
    ASSERT_TRUE(e.thrown) << "no error";
    auto [line, col] = Where(text, at);
    EXPECT_EQ(e.loc.file, "t.yaml");
    EXPECT_EQ(e.loc.line, line) << e.what;
    EXPECT_EQ(e.loc.column, col) << e.what;
    EXPECT_NE(e.message.find(part), std::string::npos) << e.what;
    EXPECT_EQ(e.what, "t.yaml:" + std::to_string(line) + ":" + std::to_string(col) +
                          ": error: " + e.message);
}

// A scene around one object line, for the many one-object error tests.
std::string WithObject(const std::string &object) {
    return "zeroset: 1\nobjects:\n  - " + object + "\n";
}

const ObjectDesc &Only(const SceneDesc &s) {
    EXPECT_EQ(s.objects.size(), 1u);
    return s.objects.at(0);
}

SceneDesc Parse(const std::string &text) { return ParseNativeScene(text, "t.yaml"); }

// F(p) for a quadric in POV-Ray's coefficient order.
double EvalQuadric(const std::array<double, 10> &c, const Point3 &p) {
    return c[0] * p.x * p.x + c[1] * p.y * p.y + c[2] * p.z * p.z + c[3] * p.x * p.y +
           c[4] * p.x * p.z + c[5] * p.y * p.z + c[6] * p.x + c[7] * p.y + c[8] * p.z + c[9];
}

// ---- round trip ---------------------------------------------------------------------------------

const char *kFullScene = R"(zeroset: 1
camera:
  type: orthographic
  location: [0, 2, -6]
  look_at: [0, 0.5, 0]
  direction: [0, 0, 2]
  right: [1.5, 0, 0]
  up: [0, 1.25, 0]
  sky: [0, 1, 0.1]
  angle: 50
lights:
  - {position: [10, 20, -20], color: [1, 0.9, 0.8]}
  - position: [-5, 5, -5]
background: [0.1, 0.2, 0.3]
ambient_light: 0.5
settings: {width: 640, height: 480, antialias: 3, max_depth: 7, solver: sturm}
materials:
  gold: {color: [0.9, 0.6, 0.1], ambient: 0.2, diffuse: 0.7, brilliance: 2, phong: 0.8,
         phong_size: 60, specular: 0.3, roughness: 0.01, reflection: 0.25}
objects:
  - sphere: {center: [1, 2, 3], radius: 0.5}
    name: ball
    material: gold
    transform: [{translate: [1, 0, 0]}, {rotate: [0, 90, 0]}, {scale: 2}, {scale: [1, 2, 3]},
                {matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1, 4, 5, 6]}]
    inverse: true
    solver: laguerre
  - plane: {normal: [0, 0, 1], distance: -2}
    material: {color: 0.5, phong: 1}
  - box: {corner1: [0, 0, 0], corner2: [1, 2, 3]}
  - box: [[-1, -1, -1], [2, 2, 2]]
  - quadric: {coefficients: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}
  - torus: {major: 1, minor: 1.5, sheets: both}
    bounded_by: {sphere: {radius: 3}}
    clipped_by: {box: [[-3, -3, -3], [3, 0, 3]], transform: [{translate: [0, 1, 0]}]}
  - poly: {degree: 4, terms: {"x4": 1, x2y2: 2, z: -1.5, "1": 3}}
  - difference:
      - sphere: {}
      - union:
          - cylinder: {radius: 0.2}
          - cone: {slope: 0.5}
  - intersection: [{paraboloid: {a: 2}}, {hyperboloid: {a: 1, b: 2}}]
  - merge: [{hyperboloid2: {a: 1, b: 2}}, {torus: {}}]
)";

TEST(NativeImporter, RoundTripsEveryKey) {
    SceneDesc s = Parse(kFullScene);
    EXPECT_EQ(s.version, 1);
    EXPECT_EQ(s.path, "t.yaml");

    const CameraDesc &c = s.camera;
    EXPECT_EQ(c.type, CameraDesc::Type::Orthographic);
    EXPECT_EQ(c.location, (Point3{0, 2, -6}));
    ASSERT_TRUE(c.lookAt);
    EXPECT_EQ(*c.lookAt, (Point3{0, 0.5, 0}));
    EXPECT_EQ(c.direction, (Vec3{0, 0, 2}));
    ASSERT_TRUE(c.right);
    EXPECT_EQ(*c.right, (Vec3{1.5, 0, 0}));
    EXPECT_EQ(c.up, (Vec3{0, 1.25, 0}));
    EXPECT_EQ(c.sky, (Vec3{0, 1, 0.1}));
    ASSERT_TRUE(c.angle);
    EXPECT_EQ(*c.angle, 50);
    EXPECT_EQ(c.loc.line, 3);

    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].position, (Point3{10, 20, -20}));
    EXPECT_EQ(s.lights[0].color, (RGB{1, 0.9, 0.8}));
    EXPECT_EQ(s.lights[1].position, (Point3{-5, 5, -5}));
    EXPECT_EQ(s.lights[1].color, (RGB{1, 1, 1}));
    EXPECT_EQ(s.lights[1].loc.line, 13);
    EXPECT_EQ(s.background, (RGB{0.1, 0.2, 0.3}));
    EXPECT_EQ(s.ambientLight, (RGB{0.5, 0.5, 0.5}));

    EXPECT_EQ(s.settings.width, 640);
    EXPECT_EQ(s.settings.height, 480);
    EXPECT_EQ(s.settings.antialias, 3);
    EXPECT_EQ(s.settings.maxDepth, 7);
    EXPECT_EQ(s.settings.solver, "sturm");

    ASSERT_EQ(s.materials.count("gold"), 1u);
    const Material &gold = s.materials.at("gold");
    EXPECT_EQ(gold.color, (RGB{0.9, 0.6, 0.1}));
    EXPECT_EQ(gold.ambient, (RGB{0.2, 0.2, 0.2}));
    EXPECT_EQ(gold.diffuse, 0.7);
    EXPECT_EQ(gold.brilliance, 2);
    EXPECT_EQ(gold.phong, 0.8);
    EXPECT_EQ(gold.phongSize, 60);
    EXPECT_EQ(gold.specular, 0.3);
    EXPECT_EQ(gold.roughness, 0.01);
    EXPECT_EQ(gold.reflectionMax, (RGB{0.25, 0.25, 0.25}));
    EXPECT_EQ(gold.reflectionMin, gold.reflectionMax);

    ASSERT_EQ(s.objects.size(), 10u);
    const ObjectDesc &ball = s.objects[0];
    const auto &sphere = std::get<SphereDesc>(ball.shape);
    EXPECT_EQ(sphere.center, (Point3{1, 2, 3}));
    EXPECT_EQ(sphere.radius, 0.5);
    EXPECT_EQ(ball.name, "ball");
    EXPECT_EQ(ball.materialName, "gold");
    ASSERT_TRUE(ball.material);
    EXPECT_EQ(*ball.material, gold);
    EXPECT_TRUE(ball.inverse);
    EXPECT_EQ(ball.solver, "laguerre");
    EXPECT_EQ(ball.loc.line, Where(kFullScene, "sphere: {center").first);
    EXPECT_EQ(ball.loc.column, 5);
    const auto &ops = ball.transform.ops;
    ASSERT_EQ(ops.size(), 5u);
    EXPECT_EQ(ops[0].kind, TransformOp::Kind::Translate);
    EXPECT_EQ(ops[0].v, (Vec3{1, 0, 0}));
    EXPECT_EQ(ops[1].kind, TransformOp::Kind::Rotate);
    EXPECT_EQ(ops[1].v, (Vec3{0, 90, 0}));
    EXPECT_EQ(ops[2].kind, TransformOp::Kind::Scale);
    EXPECT_EQ(ops[2].v, (Vec3{2, 2, 2}));
    EXPECT_EQ(ops[3].v, (Vec3{1, 2, 3}));
    EXPECT_EQ(ops[4].kind, TransformOp::Kind::Matrix);
    EXPECT_EQ(ops[4].m, (std::array<double, 12>{1, 0, 0, 0, 1, 0, 0, 0, 1, 4, 5, 6}));
    EXPECT_EQ(ops[4].loc.line, Where(kFullScene, "{matrix").first);
    EXPECT_EQ(ops[4].loc.column, Where(kFullScene, "{matrix").second);
    EXPECT_FALSE(s.objects[1].inverse);

    const auto &plane = std::get<PlaneDesc>(s.objects[1].shape);
    EXPECT_EQ(plane.normal, (Vec3{0, 0, 1}));
    EXPECT_EQ(plane.distance, -2);
    ASSERT_TRUE(s.objects[1].material);
    EXPECT_TRUE(s.objects[1].materialName.empty());
    EXPECT_EQ(s.objects[1].material->color, (RGB{0.5, 0.5, 0.5}));
    EXPECT_EQ(s.objects[1].material->phong, 1);
    EXPECT_EQ(s.objects[1].material->diffuse, Material{}.diffuse);

    const auto &box = std::get<BoxDesc>(s.objects[2].shape);
    EXPECT_EQ(box.corner1, (Point3{0, 0, 0}));
    EXPECT_EQ(box.corner2, (Point3{1, 2, 3}));
    const auto &box2 = std::get<BoxDesc>(s.objects[3].shape);
    EXPECT_EQ(box2.corner1, (Point3{-1, -1, -1}));
    EXPECT_EQ(box2.corner2, (Point3{2, 2, 2}));

    const auto &q = std::get<QuadricDesc>(s.objects[4].shape);
    EXPECT_EQ(q.form, "quadric");
    EXPECT_EQ(q.coef, (std::array<double, 10>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));

    const ObjectDesc &tor = s.objects[5];
    const auto &torus = std::get<TorusDesc>(tor.shape);
    EXPECT_EQ(torus.major, 1);
    EXPECT_EQ(torus.minor, 1.5);
    EXPECT_EQ(torus.sheets, TorusDesc::Sheets::Both);
    ASSERT_TRUE(tor.boundedBy);
    EXPECT_EQ(std::get<SphereDesc>(tor.boundedBy->shape).radius, 3);
    ASSERT_TRUE(tor.clippedBy);
    EXPECT_EQ(std::get<BoxDesc>(tor.clippedBy->shape).corner2, (Point3{3, 0, 3}));
    EXPECT_EQ(tor.clippedBy->transform.ops.size(), 1u);

    const auto &poly = std::get<PolyDesc>(s.objects[6].shape);
    EXPECT_EQ(poly.degree, 4);
    // Sorted in POV-Ray's order, descending (i, j, k).
    std::vector<Monomial> want = {{4, 0, 0, 1}, {2, 2, 0, 2}, {0, 0, 1, -1.5}, {0, 0, 0, 3}};
    EXPECT_EQ(poly.terms, want);
    EXPECT_TRUE(poly.expression.empty());

    const auto &diff = std::get<CsgDesc>(s.objects[7].shape);
    EXPECT_EQ(diff.op, CsgDesc::Op::Difference);
    ASSERT_EQ(diff.children.size(), 2u);
    EXPECT_EQ(std::get<SphereDesc>(diff.children[0].shape).radius, 1);
    const auto &uni = std::get<CsgDesc>(diff.children[1].shape);
    EXPECT_EQ(uni.op, CsgDesc::Op::Union);
    ASSERT_EQ(uni.children.size(), 2u);
    EXPECT_EQ(std::get<QuadricDesc>(uni.children[0].shape).form, "cylinder");
    EXPECT_EQ(std::get<QuadricDesc>(uni.children[1].shape).form, "cone");
    EXPECT_EQ(uni.children[1].loc.line, Where(kFullScene, "cone").first);
    EXPECT_EQ(uni.children[1].loc.column, Where(kFullScene, "cone").second);

    const auto &inter = std::get<CsgDesc>(s.objects[8].shape);
    EXPECT_EQ(inter.op, CsgDesc::Op::Intersection);
    EXPECT_EQ(std::get<QuadricDesc>(inter.children[0].shape).form, "paraboloid");
    EXPECT_EQ(std::get<QuadricDesc>(inter.children[1].shape).form, "hyperboloid");
    const auto &mer = std::get<CsgDesc>(s.objects[9].shape);
    EXPECT_EQ(mer.op, CsgDesc::Op::Merge);
    EXPECT_EQ(std::get<QuadricDesc>(mer.children[0].shape).form, "hyperboloid2");
    const auto &defTorus = std::get<TorusDesc>(mer.children[1].shape);
    EXPECT_EQ(defTorus.major, 1);
    EXPECT_EQ(defTorus.minor, 0.25);
    EXPECT_EQ(defTorus.sheets, TorusDesc::Sheets::Outer);
}

TEST(NativeImporter, DefaultsWhenOmitted) {
    SceneDesc s = Parse("zeroset: 1\nobjects: [{sphere: {}}]\n");
    CameraDesc c;
    EXPECT_EQ(s.camera.type, c.type);
    EXPECT_EQ(s.camera.location, c.location);
    EXPECT_EQ(s.camera.direction, c.direction);
    EXPECT_FALSE(s.camera.right);
    EXPECT_FALSE(s.camera.lookAt);
    EXPECT_FALSE(s.camera.angle);
    EXPECT_TRUE(s.lights.empty());
    EXPECT_EQ(s.background, (RGB{0, 0, 0}));
    EXPECT_EQ(s.ambientLight, (RGB{1, 1, 1}));
    EXPECT_EQ(s.settings.width, 320);
    EXPECT_EQ(s.settings.solver, "auto");
    const ObjectDesc &o = Only(s);
    EXPECT_FALSE(o.material);
    EXPECT_TRUE(o.transform.Empty());
    EXPECT_FALSE(o.boundedBy);
    EXPECT_TRUE(o.solver.empty());
}

TEST(NativeImporter, JsonLoads) {
    const std::string json = R"({
  "zeroset": 1,
  "camera": {"location": [0, 2, -6], "look_at": [0, 0, 0], "angle": 45},
  "lights": [{"position": [10, 20, -20], "color": [1, 1, 1]}],
  "materials": {"gold": {"color": [0.9, 0.6, 0.1], "phong": 0.8}},
  "objects": [
    {"torus": {"major": 1.0, "minor": 0.3}, "material": "gold",
     "transform": [{"rotate": [30, 0, 0]}, {"translate": [0, 0.5, 0]}], "inverse": false},
    {"poly": {"degree": 4, "terms": {"x4": 1, "x2y2": 2, "z": -1.5}},
     "bounded_by": {"box": [[-2, -2, -2], [2, 2, 2]]}, "solver": "laguerre"}
  ]
})";
    SceneDesc s = Parse(json);
    EXPECT_EQ(*s.camera.angle, 45);
    EXPECT_EQ(s.lights.size(), 1u);
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(std::get<TorusDesc>(s.objects[0].shape).minor, 0.3);
    EXPECT_EQ(s.objects[0].materialName, "gold");
    EXPECT_EQ(s.objects[0].material->phong, 0.8);
    EXPECT_EQ(s.objects[0].transform.ops.size(), 2u);
    EXPECT_EQ(std::get<PolyDesc>(s.objects[1].shape).terms.size(), 3u);
    EXPECT_EQ(s.objects[1].solver, "laguerre");
    EXPECT_EQ(s.objects[1].loc.line, 9);

    // A JSON error still has its place.
    ExpectErrorAt(R"({"zeroset": 1, "objects": [{"sphere": {"radius": "big"}}]})", "\"big\"",
                  "expected a number, got 'big'");
}

// ---- quadrics -----------------------------------------------------------------------------------

TEST(NativeImporter, QuadricMatrixMapsToCoefficients) {
    SceneDesc s = Parse(
        WithObject("quadric: {matrix: [[1, 2, 3, 4], [2, 5, 6, 7], [3, 6, 8, 9], [4, 7, 9, 10]]}"));
    const auto &q = std::get<QuadricDesc>(Only(s).shape);
    EXPECT_EQ(q.form, "matrix");
    // Diagonal A, B, C, J; off-diagonals are half of D, E, F, G, H, I.
    EXPECT_EQ(q.coef, (std::array<double, 10>{1, 5, 8, 4, 6, 12, 8, 14, 18, 10}));

    // Property: X^T M X equals the quadric at random points.
    const unsigned seed = 77;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-3, 3);
    double m[4][4];
    for (int i = 0; i < 4; ++i)
        for (int j = i; j < 4; ++j) m[i][j] = m[j][i] = std::round(u(rng) * 4) / 4;
    std::string text = "quadric: {matrix: [";
    for (int i = 0; i < 4; ++i) {
        text += i ? ", [" : "[";
        for (int j = 0; j < 4; ++j) text += (j ? ", " : "") + std::to_string(m[i][j]);
        text += "]";
    }
    text += "]}";
    SceneDesc s2 = Parse(WithObject(text));
    const auto &q2 = std::get<QuadricDesc>(Only(s2).shape);
    for (int trial = 0; trial < 20; ++trial) {
        double x[4] = {u(rng), u(rng), u(rng), 1};
        double xmx = 0;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) xmx += x[i] * m[i][j] * x[j];
        EXPECT_NEAR(EvalQuadric(q2.coef, {x[0], x[1], x[2]}), xmx, 1e-9)
            << "seed " << seed << " trial " << trial;
    }
}

TEST(NativeImporter, NamedQuadricsHaveTheDocumentedSurfaces) {
    auto coef = [](const std::string &obj) {
        return std::get<QuadricDesc>(Only(Parse(WithObject(obj))).shape).coef;
    };
    auto cyl = coef("cylinder: {radius: 2}");
    EXPECT_EQ(EvalQuadric(cyl, {2, 5, 0}), 0);
    EXPECT_EQ(EvalQuadric(cyl, {0, -7, 2}), 0);
    EXPECT_LT(EvalQuadric(cyl, {1, 100, 0}), 0);
    auto cone = coef("cone: {slope: 0.5}");
    EXPECT_EQ(EvalQuadric(cone, {1, 2, 0}), 0);
    EXPECT_EQ(EvalQuadric(cone, {0, -4, 2}), 0);
    EXPECT_LT(EvalQuadric(cone, {0.5, 2, 0}), 0);
    auto par = coef("paraboloid: {a: 2}");
    EXPECT_EQ(EvalQuadric(par, {2, 2, 0}), 0);
    EXPECT_LT(EvalQuadric(par, {0, 1, 0}), 0);
    auto hyp = coef("hyperboloid: {a: 1, b: 2}");
    EXPECT_EQ(EvalQuadric(hyp, {1, 0, 0}), 0);  // waist radius a
    EXPECT_NEAR(EvalQuadric(hyp, {std::sqrt(2.0), 2, 0}), 0, 1e-15);
    EXPECT_LT(EvalQuadric(hyp, {0, 0, 0}), 0);
    auto hyp2 = coef("hyperboloid2: {a: 1, b: 2}");
    EXPECT_EQ(EvalQuadric(hyp2, {0, 2, 0}), 0);  // vertices at y = ±b
    EXPECT_EQ(EvalQuadric(hyp2, {0, -2, 0}), 0);
    EXPECT_LT(EvalQuadric(hyp2, {0, 3, 0}), 0);
    EXPECT_GT(EvalQuadric(hyp2, {0, 0, 0}), 0);
}

// fuzz_scene_native: yaml-cpp 0.7's LoadAll never returned (and ate all memory) on a stray flow
// indicator at the top level; the importer reports the token instead.
TEST(NativeImporter, StrayFlowIndicatorIsAnErrorNotAHang) {
    ExpectErrorAt(",", ",", "unexpected ','");
    ExpectErrorAt("zeroset: 1\nobjects: []\n,\n", ",", "end of map not found");  // yaml-cpp's own
    ExpectErrorAt("{zeroset: 1},\n", ",", "unexpected ','");
    // Two real documents are still refused as two.
    ExpectErrorAt("zeroset: 1\n---\nzeroset: 2\n", "zeroset: 2", "one YAML document");
}

TEST(NativeImporter, QuadricErrors) {
    std::string t = WithObject(
        "quadric: {matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 5], "
        "[0, 0, 0, -1]]}");
    ExpectErrorAt(t, "5]", "symmetric");
    t = WithObject("quadric: {coefficients: [1, 2, 3]}");
    ExpectErrorAt(t, "[1, 2, 3]", "expected 10 numbers, got 3");
    t = WithObject("quadric: {}");
    ExpectErrorAt(t, "{}", "exactly one of 'coefficients'");
    t = WithObject("quadric: {coefficients: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}");
    ExpectErrorAt(t, "quadric", "all coefficients zero");
    ExpectErrorAt(WithObject("cylinder: {radius: 0}"), "0}", "radius must be > 0, got 0");
    ExpectErrorAt(WithObject("cone: {slop: 1}"), "slop",
                  "unknown key 'slop' in 'cone' (expected: slope, slab, open)");
    ExpectErrorAt(WithObject("cylinder: {radius: 1, open: true}"), "true", "'open' needs a 'slab'");
    ExpectErrorAt(WithObject("cylinder: {radius: 1, slab: [1, 0]}"), "[1, 0]",
                  "slab must have ylo < yhi, got [1, 0]");
    ExpectErrorAt(WithObject("cylinder: {radius: 1, slab: [0]}"), "[0]",
                  "expected 2 numbers, got 1");
}

TEST(NativeImporter, QuadricsCutToASlab) {
    SceneDesc s = Parse(WithObject("cylinder: {radius: 0.5, slab: [0, 2]}"));
    const auto &closed = std::get<QuadricDesc>(s.objects[0].shape);
    ASSERT_TRUE(closed.slab);
    EXPECT_EQ(closed.slab->ylo, 0);
    EXPECT_EQ(closed.slab->yhi, 2);
    EXPECT_FALSE(closed.slab->open);
    s =
        Parse(WithObject("quadric: {coefficients: [1, 0, 1, 0, 0, 0, 0, 0, 0, -1], "
                         "slab: [-1, 0.5], open: true}"));
    const auto &open = std::get<QuadricDesc>(s.objects[0].shape);
    ASSERT_TRUE(open.slab);
    EXPECT_EQ(open.slab->ylo, -1);
    EXPECT_TRUE(open.slab->open);
    s = Parse(WithObject("cylinder: {radius: 0.5}"));
    EXPECT_FALSE(std::get<QuadricDesc>(s.objects[0].shape).slab);
}

// ---- polynomials --------------------------------------------------------------------------------

TEST(NativeImporter, PolyTermsAndDefaults) {
    SceneDesc s = Parse(WithObject("poly: {terms: {yx2: 2, z^3: 1, xyz: -1, y: 0}}"));
    const auto &p = std::get<PolyDesc>(Only(s).shape);
    EXPECT_EQ(p.degree, 3);  // the highest term's, when not given
    std::vector<Monomial> want = {{2, 1, 0, 2}, {1, 1, 1, -1}, {0, 0, 3, 1}};
    EXPECT_EQ(p.terms, want);  // zero coefficients dropped
}

TEST(NativeImporter, PolyErrors) {
    ExpectErrorAt(WithObject("poly: {degree: 2, terms: {x2: 1, x2y: 1}}"), "x2y",
                  "term 'x2y' has degree 3, above the poly's degree 2");
    ExpectErrorAt(WithObject("poly: {degree: 0, terms: {x: 1}}"), "0,", "degree must be in 1..16");
    ExpectErrorAt(WithObject("poly: {degree: 17, terms: {x: 1}}"), "17", "degree must be in 1..16");
    ExpectErrorAt(WithObject("poly: {terms: {x2q: 1}}"), "x2q", "bad monomial 'x2q'");
    ExpectErrorAt(WithObject("poly: {terms: {xx: 1}}"), "xx", "bad monomial 'xx'");
    ExpectErrorAt(WithObject("poly: {terms: {x2y: 1, yx2: 2}}"), "yx2", "repeats 'x2y'");
    ExpectErrorAt(WithObject("poly: {terms: {x: 0}}"), "{x", "no non-zero term");
    ExpectErrorAt(WithObject("poly: {terms: {\"1\": 3}}"), "{terms", "constant");
    ExpectErrorAt(WithObject("poly: {terms: {x: 1}, expression: \"x\"}"), "{terms",
                  "exactly one of 'terms'");
    ExpectErrorAt(WithObject("poly: {terms: {x: one}}"), "one", "expected a number, got 'one'");
}

TEST(NativeImporter, PolyExpression) {
    SceneDesc s = Parse(WithObject("poly: {expression: x^4 + 2*x^2*y^2 - 1.5*z + 3}"));
    const auto &p = std::get<PolyDesc>(Only(s).shape);
    EXPECT_EQ(p.degree, 4);  // the expression's, when not given
    EXPECT_EQ(p.expression, "x^4 + 2*x^2*y^2 - 1.5*z + 3");
    // The same polynomial as the terms form, in the same order.
    SceneDesc t =
        Parse(WithObject("poly: {degree: 4, terms: {x4: 1, x2y2: 2, z: -1.5, \"1\": 3}}"));
    EXPECT_EQ(p.terms, std::get<PolyDesc>(Only(t).shape).terms);

    SceneDesc d = Parse(WithObject("poly: {degree: 6, expression: \"x^2 + y^2 - 1\"}"));
    EXPECT_EQ(std::get<PolyDesc>(Only(d).shape).degree, 6);
}

// The parser's byte offset becomes a line and column inside the YAML scalar.
TEST(NativeImporter, PolyExpressionErrorPlaces) {
    ExpectErrorAt(WithObject("poly: {expression: x^4 + 2*q}"), "q}", "got 'q'");
    ExpectErrorAt(WithObject("poly: {expression: \"x^4 + 2*q\"}"), "q\"", "got 'q'");
    ExpectErrorAt(WithObject("poly: {expression: 'x^4 + 2*q'}"), "q'", "got 'q'");
    ExpectErrorAt(WithObject("poly:\n      expression: |\n        x^4 + y^4\n          + 2*q\n"),
                  "q\n", "got 'q'");
    ExpectErrorAt(WithObject("poly:\n      expression: >\n        x^4 + y^4\n          + 2*q\n"),
                  ">", "got 'q'");  // folded: the scalar's own place
    ExpectErrorAt(WithObject("poly: {degree: 2, expression: x^4}"), "x^4",
                  "expression has degree 4, above the poly's degree 2");
    ExpectErrorAt(WithObject("poly: {expression: x^17}"), "x^17", "above the maximum 16");
    ExpectErrorAt(WithObject("poly: {expression: x - x}"), "x - x", "zero");
    ExpectErrorAt(WithObject("poly: {expression: [x]}"), "[x]", "expected a string, got a list");
}

// ---- errors, one kind at a time -----------------------------------------------------------------

TEST(NativeImporterErrors, UnknownKeys) {
    std::string t = "zeroset: 1\ncamra: {}\nobjects: [{sphere: {}}]\n";
    ExpectErrorAt(t, "camra",
                  "unknown key 'camra' in the scene (expected: zeroset, camera, lights,");
    ExpectErrorAt(WithObject("sphere: {center: [0, 0, 0], radiuss: 1}"), "radiuss",
                  "unknown key 'radiuss' in 'sphere' (expected: center, radius)");
    ExpectErrorAt(WithObject("sphere: {}\n    materiel: gold"), "materiel",
                  "unknown key 'materiel' in an object");
    ExpectErrorAt("zeroset: 1\ncamera: {location: [0, 0, -5], fov: 40}\nobjects: [{sphere: {}}]\n",
                  "fov",
                  "in 'camera' (expected: type, location, look_at, direction, right, up, "
                  "sky, angle)");
    ExpectErrorAt("zeroset: 1\nsettings: {widht: 10}\nobjects: [{sphere: {}}]\n", "widht",
                  "unknown key 'widht' in 'settings'");
    ExpectErrorAt("zeroset: 1\nmaterials: {m: {colour: 1}}\nobjects: [{sphere: {}}]\n", "colour",
                  "unknown key 'colour' in a material");
    ExpectErrorAt("zeroset: 1\nlights: [{pos: [0, 0, 0]}]\nobjects: [{sphere: {}}]\n", "pos",
                  "unknown key 'pos' in a light (expected: position, color, type");
    ExpectErrorAt(WithObject("sphere: {}\n    transform: [{move: [1, 2, 3]}]"), "move",
                  "unknown transform 'move'");
    ExpectErrorAt(WithObject("sphere: {radius: 1, radius: 2}"), "radius: 2",
                  "duplicate key 'radius'");
    ExpectErrorAt("zeroset: 1\nmaterials: {m: {}, m: {}}\nobjects: [{sphere: {}}]\n", "m: {}}",
                  "material 'm' is defined twice");
}

TEST(NativeImporterErrors, WrongTypes) {
    ExpectErrorAt(WithObject("sphere: {radius: abc}"), "abc", "expected a number, got 'abc'");
    ExpectErrorAt(WithObject("sphere: {radius: \"2\"}"), "\"2\"", "expected a number, got '2'");
    ExpectErrorAt(WithObject("sphere: {radius: [1]}"), "[1]", "expected a number, got a list of 1");
    ExpectErrorAt(WithObject("sphere: {radius: }"), "radius", "expected a number, got nothing");
    ExpectErrorAt(WithObject("sphere:\n      radius:\n      center: [0, 0, 0]"), "radius",
                  "expected a number, got nothing");
    ExpectErrorAt(WithObject("sphere: {radius: 0x10}"), "0x10", "expected a number");
    ExpectErrorAt(WithObject("sphere: {radius: !!str 5}"), "!!str", "expected a number, got '5'");
    EXPECT_EQ(
        std::get<SphereDesc>(Only(Parse(WithObject("sphere: {radius: !!float 5}"))).shape).radius,
        5);
    ExpectErrorAt(WithObject("sphere: {radius: .inf}"), ".inf", "expected a number");
    ExpectErrorAt(WithObject("sphere: {radius: 1e999}"), "1e999", "out of range");
    ExpectErrorAt(WithObject("sphere: [1, 2]"), "[1, 2]",
                  "expected a map for 'sphere', got a list");
    ExpectErrorAt(WithObject("sphere: {}\n    inverse: maybe"), "maybe",
                  "expected true or false, got 'maybe'");
    ExpectErrorAt(WithObject("sphere: {}\n    name: {a: 1}"), "{a: 1}",
                  "expected a string, got a map");
    ExpectErrorAt("zeroset: 1\nsettings: {width: 12.5}\nobjects: [{sphere: {}}]\n", "12.5",
                  "expected an integer, got '12.5'");
    ExpectErrorAt("zeroset: 1\nobjects: {sphere: {}}\n", "{sphere",
                  "expected a list for 'objects'");
    ExpectErrorAt(WithObject("sphere: {}\n    transform: {translate: [1, 0, 0]}"), "{translate",
                  "expected a list for 'transform'");
    ExpectErrorAt("- just\n- a list\n", "- just", "expected a map at the top level");
    ExpectErrorAt("zeroset: 1\ncamera: {type: fisheye}\nobjects: [{sphere: {}}]\n", "fisheye",
                  "unknown camera type 'fisheye'");
    ExpectErrorAt(WithObject("torus: {sheets: middle}"), "middle", "unknown torus sheets 'middle'");
}

TEST(NativeImporterErrors, WrongVectorLengths) {
    ExpectErrorAt(WithObject("sphere: {center: [1, 2]}"), "[1, 2]", "expected 3 numbers, got 2");
    ExpectErrorAt(WithObject("sphere: {center: 5}"), "5}", "expected a list of 3 numbers, got '5'");
    ExpectErrorAt("zeroset: 1\nbackground: [1, 1, 1, 1]\nobjects: [{sphere: {}}]\n", "[1, 1, 1, 1]",
                  "expected 3 numbers, got 4");
    ExpectErrorAt(WithObject("box: [[0, 0, 0]]"), "[[0", "expected 2 corners");
    ExpectErrorAt(WithObject("sphere: {}\n    transform: [{matrix: [1, 0, 0]}]"), "[1, 0, 0]",
                  "expected 12 numbers, got 3");
    ExpectErrorAt(WithObject("sphere: {}\n    transform: [{rotate: [1, 0, 0, 0]}]"), "[1, 0, 0, 0]",
                  "expected 3 numbers, got 4");
}

TEST(NativeImporterErrors, OutOfRangeValues) {
    ExpectErrorAt(WithObject("sphere: {radius: 0}"), "0}", "radius must be > 0, got 0");
    ExpectErrorAt(WithObject("sphere: {radius: -1.5}"), "-1.5", "radius must be > 0, got -1.5");
    ExpectErrorAt(WithObject("torus: {major: 1, minor: 0}"), "0}",
                  "torus minor radius must be > 0, got 0");
    ExpectErrorAt(WithObject("torus: {major: -1}"), "-1", "torus major radius must be > 0");
    ExpectErrorAt(WithObject("torus: {major: 1, minor: 0.5, sheets: inner}"), "inner",
                  "needs a spindle torus");
    ExpectErrorAt(WithObject("plane: {normal: [0, 0, 0]}"), "[0, 0, 0]", "normal must not be zero");
    ExpectErrorAt(WithObject("box: {corner1: [0, 0, 0], corner2: [1, 0, 1]}"), "{corner1", "flat");
    ExpectErrorAt("zeroset: 1\nsettings: {width: 0}\nobjects: [{sphere: {}}]\n", "0}",
                  "width must be in 1..16384, got 0");
    ExpectErrorAt("zeroset: 1\nsettings: {height: 1000000}\nobjects: [{sphere: {}}]\n", "1000000",
                  "height must be in 1..16384, got 1000000");
    ExpectErrorAt("zeroset: 1\nsettings: {antialias: 0}\nobjects: [{sphere: {}}]\n", "0}",
                  "antialias must be in 1..");
    ExpectErrorAt("zeroset: 1\nsettings: {max_depth: 0}\nobjects: [{sphere: {}}]\n", "0}",
                  "max_depth must be in 1..256");
    ExpectErrorAt("zeroset: 1\nmaterials: {m: {roughness: 0}}\nobjects: [{sphere: {}}]\n", "0}",
                  "roughness must be > 0");
    ExpectErrorAt("zeroset: 1\nmaterials: {m: {phong_size: -1}}\nobjects: [{sphere: {}}]\n", "-1",
                  "phong_size must be >= 0");
    ExpectErrorAt(WithObject("union: []"), "[]", "needs at least one object");
}

TEST(NativeImporterErrors, Camera) {
    auto cam = [](const std::string &c) {
        return "zeroset: 1\ncamera: {" + c + "}\nobjects: [{sphere: {}}]\n";
    };
    ExpectErrorAt(cam("location: [0, 1, 2], look_at: [0, 1, 2]"), "[0, 1, 2]}",
                  "look_at equals location");
    ExpectErrorAt(cam("direction: [0, 0, 0]"), "[0, 0, 0]", "direction must not be zero");
    ExpectErrorAt(cam("up: [0, 0, 3]"), "[0, 0, 3]", "up is parallel to direction");
    // With look_at, up is rebuilt from sky (POV-Ray's rule): the same up is fine.
    EXPECT_NO_THROW(ParseNativeScene(cam("up: [0, 0, 3], look_at: [0, 1, 5]"), "cam.yaml"));
    ExpectErrorAt(cam("angle: 180"), "180", "angle must be in (0, 180)");
    // Caught by Validate, at the camera.
    ExpectErrorAt(cam("location: [0, 0, 0], look_at: [0, 5, 0]"), "{location",
                  "sky is parallel to the view direction");
}

TEST(NativeImporterErrors, UnknownMaterial) {
    std::string t =
        "zeroset: 1\nmaterials: {gold: {}, red: {color: [1, 0, 0]}}\nobjects:\n"
        "  - sphere: {}\n    material: silver\n";
    ExpectErrorAt(t, "silver", "unknown material 'silver' (defined: gold, red)");
    ExpectErrorAt(WithObject("sphere: {}\n    material: gold"), "gold",
                  "unknown material 'gold' (defined: none)");
    // Inside a CSG child too.
    ExpectErrorAt(WithObject("union: [{sphere: {}, material: tin}]"), "tin",
                  "unknown material 'tin'");
}

TEST(NativeImporterErrors, UnknownSolver) {
    ExpectErrorAt(WithObject("sphere: {}\n    solver: fastest"), "fastest",
                  "unknown solver 'fastest' (expected one of: ");
    Err e = ParseError(WithObject("sphere: {}\n    solver: fastest"));
    for (std::string_view n : RootSolverNames())
        EXPECT_NE(e.message.find(std::string(n)), std::string::npos) << n;
    ExpectErrorAt("zeroset: 1\nsettings: {solver: Sturm}\nobjects: [{sphere: {}}]\n", "Sturm",
                  "unknown solver 'Sturm'");
}

TEST(NativeImporterErrors, SingularTransform) {
    ExpectErrorAt(WithObject("sphere: {}\n    transform: [{translate: [1, 2, 3]}, {scale: 0}]"),
                  "0}", "singular transform: scale has a zero component");
    ExpectErrorAt(WithObject("sphere: {}\n    transform: [{scale: [1, 0, 2]}]"), "[1, 0, 2]",
                  "singular transform");
    ExpectErrorAt(WithObject("sphere: {}\n    transform: [{matrix: [1, 0, 0, 2, 0, 0, 0, 0, 1, "
                             "0, 0, 0]}]"),
                  "[1, 0, 0, 2", "singular transform: matrix has determinant 0");
    // Each op invertible, the product not: 1e-200 twice underflows.
    ExpectErrorAt(WithObject("sphere: {}\n    transform: [{scale: 1e-200}, {scale: 1e-200}]"),
                  "{scale", "singular transform");
    ExpectErrorAt(
        WithObject("sphere: {}\n    transform: [{translate: [1, 0, 0], rotate: [0, 0, 0]}]"),
        "{translate", "expected one transform per item");
}

TEST(NativeImporterErrors, ShapeCount) {
    ExpectErrorAt(WithObject("sphere: {}\n    box: {}"), "box",
                  "exactly one shape, got 'sphere' and 'box'");
    ExpectErrorAt(WithObject("name: lonely"), "name", "an object needs a shape (one of: sphere,");
    ExpectErrorAt(WithObject("sphere: {}\n    bounded_by: {name: b}"), "{name: b}",
                  "needs a shape");
}

TEST(NativeImporterErrors, VersionEmptyAndNoObjects) {
    ExpectErrorAt("objects: [{sphere: {}}]\n", "objects", "missing 'zeroset: 1'");
    ExpectErrorAt("zeroset: 2\nobjects: [{sphere: {}}]\n", "2", "unsupported format version 2");
    ExpectErrorAt("zeroset: one\nobjects: [{sphere: {}}]\n", "one",
                  "expected an integer, got 'one'");
    // A second document would be silently ignored by a plain Load.
    std::string two = "zeroset: 1\nobjects: [{sphere: {}}]\n---\nzeroset: 2\n";
    Err e2 = ParseError(two);
    ASSERT_TRUE(e2.thrown);
    EXPECT_EQ(e2.what, "t.yaml:4:1: error: a scene file holds one YAML document; found 2");
    ExpectErrorAt("zeroset: 1\n", "zeroset", "expected at least one object under 'objects'");
    ExpectErrorAt("zeroset: 1\nobjects: []\n", "[]",
                  "expected at least one object under 'objects'");
    // An empty value is reported at its key.
    ExpectErrorAt("zeroset: 1\nobjects:\ncamera: {}\n", "objects",
                  "expected at least one object under 'objects'");
    for (const char *empty : {"", "\n\n", "# nothing but a comment\n", "---\n"}) {
        Err e = ParseError(empty);
        ASSERT_TRUE(e.thrown) << "'" << empty << "'";
        EXPECT_EQ(e.loc.line, 0);
        EXPECT_EQ(e.loc.column, 0);
        EXPECT_EQ(e.what, "t.yaml: error: " + e.message);
        EXPECT_NE(e.message.find("empty"), std::string::npos) << e.what;
    }
}

TEST(NativeImporterErrors, YamlSyntaxUsesYamlCppMark) {
    // An unclosed flow sequence: yaml-cpp reports the end of the stream.
    Err e = ParseError("zeroset: 1\nobjects: [{sphere: {}}\n");
    ASSERT_TRUE(e.thrown);
    EXPECT_EQ(e.what, "t.yaml:3:1: error: end of sequence flow not found");
    // A badly indented key: the place is the offending token.
    ExpectErrorAt("zeroset: 1\nobjects:\n  - sphere: {}\n   bad: 1\n", "bad",
                  "end of sequence not found");
    ExpectErrorAt("zeroset: 1\nobjects:\n  - sphere: {radius: 1]\n", "]", "illegal flow end");
    ExpectErrorAt("zeroset: 1\n\tobjects: []\n", "\t", "illegal tab");
}

TEST(NativeImporterErrors, MissingAndUnreadableFile) {
    const std::string missing = "/nonexistent-dir/scene.yaml";
    try {
        LoadNativeScene(missing);
        FAIL() << "no error";
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().file, missing);
        EXPECT_EQ(e.Loc().line, 0);
        EXPECT_EQ(std::string(e.what()), missing + ": error: " + e.Message());
        EXPECT_NE(e.Message().find("cannot open"), std::string::npos) << e.what();
    }
    const std::string dir = std::filesystem::temp_directory_path().string();
    try {
        LoadNativeScene(dir);
        FAIL() << "no error";
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().file, dir);
        EXPECT_NE(e.Message().find("directory"), std::string::npos) << e.what();
    }
}

TEST(NativeImporter, LoadsFromFileWithItsPath) {
    auto path = std::filesystem::temp_directory_path() /
                ("zeroset_scene_test_" + std::to_string(getpid()) + ".yaml");
    {
        std::ofstream out(path);
        out << "zeroset: 1\nobjects:\n  - sphere: {radius: 2}\n  - sphere: {radius: -2}\n";
    }
    try {
        LoadNativeScene(path.string());
        ADD_FAILURE() << "no error";
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().file, path.string());
        EXPECT_EQ(e.Loc().line, 4);
        EXPECT_EQ(e.Loc().column, 22);
    }
    {
        std::ofstream out(path);
        out << "zeroset: 1\nobjects:\n  - sphere: {radius: 2}\n";
    }
    SceneDesc s = LoadNativeScene(path.string());
    EXPECT_EQ(s.path, path.string());
    EXPECT_EQ(std::get<SphereDesc>(Only(s).shape).radius, 2);
    EXPECT_EQ(s.objects[0].loc.file, path.string());
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace zs

namespace zs {
namespace {

// Every ```yaml example in docs/scene-format.md loads: whole scenes as they are, object snippets
// as the objects of a scene that defines the material they use.
TEST(NativeImporter, DocumentationExamplesLoad) {
    std::ifstream in(std::string(ZEROSET_SOURCE_DIR) + "/docs/scene-format.md");
    ASSERT_TRUE(in) << "docs/scene-format.md not found";
    std::stringstream doc;
    doc << in.rdbuf();
    const std::string text = doc.str();
    int examples = 0;
    for (size_t pos = text.find("```yaml\n"); pos != std::string::npos;
         pos = text.find("```yaml\n", pos)) {
        pos += 8;
        size_t end = text.find("```", pos);
        ASSERT_NE(end, std::string::npos);
        std::string block = text.substr(pos, end - pos);
        pos = end + 3;
        std::string scene = block;
        if (block.rfind("zeroset:", 0) != 0) {
            scene = "zeroset: 1\nmaterials: {gold: {color: [0.9, 0.6, 0.1]}}\nobjects:\n";
            std::istringstream lines(block);
            for (std::string line; std::getline(lines, line);) scene += "  " + line + "\n";
        }
        ++examples;
        try {
            ParseNativeScene(scene, "example");
        } catch (const SceneError &e) {
            ADD_FAILURE() << e.what() << "\n" << scene;
        }
    }
    EXPECT_GE(examples, 9);
}

}  // namespace
}  // namespace zs

namespace zs {
namespace {

TEST(NativeImporter, MeshInlineAndFromAFile) {
    SceneDesc s = ParseNativeScene(
        WithObject("mesh: {vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]], "
                   "normals: [[0, 0, -1], [0, 0, -1], [0, 0, -1]]}"),
        "m.yaml");
    const MeshDesc &m = std::get<MeshDesc>(s.objects[0].shape);
    EXPECT_EQ(m.data->vertices.size(), 3u);
    EXPECT_EQ(m.data->normals.size(), 3u);
    EXPECT_TRUE(m.file.empty());
    ExpectErrorAt(WithObject("mesh: {vertices: [[0, 0, 0], [1, 0, 0]], triangles: [[0, 1, 2]]}"),
                  "[0, 1, 2]", "triangle vertex index 2 is not one of the 2 vertices");
    ExpectErrorAt(WithObject("mesh: {vertices: [[0, 0, 0]], triangles: [], normals: [[0, 0, 1], "
                             "[0, 0, 1]]}"),
                  "[[0, 0, 1]", "one normal per vertex");
    // A file is read relative to the scene's folder and remembered by its full path.
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("zs_mesh_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir / "models");
    std::ofstream(dir / "models" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                                 "f 1 2 3\nf 2 4 3\n";
    std::ofstream(dir / "scene.yaml") << WithObject("mesh: {file: models/tri.obj}");
    SceneDesc f = LoadNativeScene((dir / "scene.yaml").string());
    const MeshDesc &fm = std::get<MeshDesc>(f.objects[0].shape);
    EXPECT_EQ(fm.data->triangles.size(), 2u);
    EXPECT_EQ(fm.file, (dir / "models" / "tri.obj").string());
    std::ofstream(dir / "bad.yaml") << WithObject("mesh: {file: models/none.ply}");
    try {
        LoadNativeScene((dir / "bad.yaml").string());
        ADD_FAILURE() << "a missing mesh file must be an error";
    } catch (const SceneError &e) {
        EXPECT_NE(std::string(e.what()).find("bad.yaml:3:"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
// A blob's `generate` is held to the blob_components limit before it makes a component, so a
// count over the limit costs no time or memory in proportion to it (regression:
// tests/fuzz/regressions/fuzz_scene_native/generate-count-over-the-limit-*). The message is the
// generator's, at the count, not Validate()'s after the work.
TEST(NativeImporterErrors, GenerateIsHeldToTheLimitBeforeItsWork) {
    const auto blob = [](const std::string &count) {
        return WithObject(
            "blob: { components: [ { point: [0, 0, 0], radius: 1, "
            "strength: 1 } ], generate: { count: " +
            count + ", seed: 3 } }");
    };
    // The default limit, 10,000,000: refused at once, where making them would take a gigabyte.
    ExpectErrorAt(blob("10000000"), "10000000",
                  "generate count 10000000 makes more components than the limit "
                  "blob_components = 10000000");
    ExpectErrorAt(blob("0"), "0, seed", "generate count must be at least 1");
    // A limit of the caller's: the listed component counts.
    Limits limits;
    limits.blobComponents = 1000;
    try {
        ParseNativeScene(blob("1000"), "t.yaml", limits);
        ADD_FAILURE() << "1,001 components were accepted under a limit of 1,000";
    } catch (const SceneError &e) {
        EXPECT_NE(e.Message().find("limit blob_components = 1000"), std::string::npos) << e.what();
        EXPECT_EQ(e.Loc().line, 3);
    }
    const SceneDesc s = ParseNativeScene(blob("999"), "t.yaml", limits);
    EXPECT_EQ(std::get<BlobDesc>(Only(s).shape).components.size(), 1000u);
}

TEST(NativeImporter, FinishAndLayerErrors) {
    const std::string head = "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n    material: ";
    ExpectErrorAt(head + "{layers: [{layers: [{}]}]}\n", "[{}]", "cannot have layers");
    ExpectErrorAt(head + "{layers: {color: 1}}\n", "{color: 1}", "list of materials");
    ExpectErrorAt(head + "{reflection: {max: 1, exponent: 0}}\n", "0}", "must not be 0");
    ExpectErrorAt(head + "{reflection: {fresnell: true}}\n", "fresnell", "fresnell");
    ExpectErrorAt(head + "{irid: {amount: 1, thick: 2}}\n", "thick", "thick");
    ExpectErrorAt(head + "{texture_map: {pattern: checker, textures: [{}]}}\n", "[{}]",
                  "needs 2 textures, got 1");
    ExpectErrorAt(head + "{texture_map: {pattern: bozo, textures: [[0.5, {}], [0.2, {}]]}}\n",
                  "[0.2", "must not decrease");
    ExpectErrorAt(head + "{color: 1, texture_map: {pattern: checker, textures: [{}, {}]}}\n", "1,",
                  "no 'color' of its own");
    ExpectErrorAt(head + "{texture_map: {pattern: bozo}}\n", "{pattern: bozo}", "needs 'textures'");
    ExpectErrorAt(head + "{pigment: {pattern: bozo, metric: 2}}\n", "2}",
                  "'metric' belongs to the crackle pattern");
    ExpectErrorAt(head + "{pigment: {pattern: crackle, metric: 0}}\n", "0}", "metric");
    ExpectErrorAt(head + "{pigment: {pattern: waves, number_of_waves: 0}}\n", "0}",
                  "number_of_waves");
    ExpectErrorAt(head + "{pigment: {pattern: pigment_pattern}}\n", "{pattern: pigment_pattern}",
                  "needs a 'pigment'");
    ExpectErrorAt(head + "{pigment: {pattern: pigment_pattern, pigment: 7}}\n", "7}",
                  "expected a map");
}

// image_map: the file relative to the scene's folder, read and decoded (sRGB by default, a
// power law where the scene names a gamma), its keys read; errors at their place.
TEST(NativeImporter, ImageMaps) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("zs_native_im_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    StoredImage grey;
    grey.width = 2, grey.height = 1, grey.channels = 2;
    grey.sampleType = "uint8", grey.sampleBytes = 1;
    grey.bytes = {0, 255, 188, 64};
    grey.colorSpace = "sRGB";  // an sRGB chunk
    ASSERT_EQ(WriteStoredPng((dir / "g.png").string(), grey), "");
    const std::string scene = (dir / "s.yaml").string();
    auto material = [&](const std::string &pigment) {
        return ParseNativeScene(
            "zeroset: 1\nobjects:\n  - sphere: {radius: 1}\n    material: "
            "{pigment: " +
                pigment + "}\n",
            scene);
    };
    SceneDesc s = material(
        "{pattern: image_map, file: g.png, map_type: 2, once: true, "
        "interpolate: 3, filter_all: 0.1, transmit_all: 0.2, repeat: [2, 1], "
        "image_offset: [0.5, 0], transform: [{scale: 2}]}");
    const ImageMapDesc &im = *s.objects.at(0).material->pigment->pattern.image;
    EXPECT_EQ(im.path, (dir / "g.png").string());
    EXPECT_EQ(im.mapType, 2);
    EXPECT_TRUE(im.once);
    EXPECT_EQ(im.interpolate, 3);
    EXPECT_EQ(im.transmitAll, 0.2);
    EXPECT_EQ(im.repeatU, 2);
    EXPECT_EQ(im.offsetU, 0.5);
    ASSERT_TRUE(im.pixels);
    EXPECT_NEAR(im.pixels->rgbft[5], std::pow((188 / 255.0 + 0.055) / 1.055, 2.4), 1e-7);
    EXPECT_NEAR(im.pixels->rgbft[9], 1 - 64 / 255.0, 1e-7);  // transmit: 1 - alpha
    SceneDesc g = material("{pattern: image_map, file: g.png, gamma: 2}");
    EXPECT_NEAR(g.objects.at(0).material->pigment->pattern.image->pixels->rgbft[5],
                std::pow(188 / 255.0, 2), 1e-7);
    auto error = [&](const std::string &pigment) {
        try {
            material(pigment);
        } catch (const SceneError &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error("{pattern: image_map}").find("needs a 'file'"), std::string::npos);
    EXPECT_NE(error("{pattern: image_map, file: none.png}").find("cannot read image 'none.png'"),
              std::string::npos);
    EXPECT_NE(error("{pattern: image_map, file: g.png, map_type: 4}").find("map_type must be"),
              std::string::npos);
    EXPECT_NE(error("{pattern: bozo, once: true, color_map: [[0, 1]]}")
                  .find("'once' belongs to the image_map pattern"),
              std::string::npos);
    EXPECT_NE(
        error("{pattern: image_map, file: g.png, color_map: [[0, 1]]}").find("not a color_map"),
        std::string::npos);
    std::filesystem::remove_all(dir);
}

// settings: povray_antialias, POV-Ray's antialiasing options; its defaults are POV-Ray's.
TEST(NativeImporter, PovrayAntialias) {
    const std::string tail = "objects: [{sphere: {}}]\n";
    SceneDesc s = ParseNativeScene(
        "zeroset: 1\nsettings: {povray_antialias: {method: 2, depth: 4}}\n" + tail, "aa.yaml");
    EXPECT_EQ(s.settings.adaptive.method, 2);
    EXPECT_EQ(s.settings.adaptive.depth, 4);
    EXPECT_EQ(s.settings.adaptive.threshold, 0.3);
    EXPECT_EQ(s.settings.adaptive.gamma, 2.5);
    EXPECT_EQ(s.settings.adaptive.jitter, 0);
    s = ParseNativeScene("zeroset: 1\nsettings: {povray_antialias: {threshold: 0.1}}\n" + tail,
                         "aa.yaml");
    EXPECT_EQ(s.settings.adaptive.method, 1);
    EXPECT_EQ(s.settings.adaptive.threshold, 0.1);
    ExpectErrorAt("zeroset: 1\nsettings: {povray_antialias: {method: 3}}\n" + tail, "3}", "method");
    ExpectErrorAt("zeroset: 1\nsettings: {povray_antialias: {depth: 10}}\n" + tail, "10}", "depth");
    ExpectErrorAt("zeroset: 1\nsettings: {povray_antialias: {treshold: 0.3}}\n" + tail, "treshold",
                  "unknown key 'treshold'");
    ExpectErrorAt("zeroset: 1\nsettings: {antialias: 2, povray_antialias: {}}\n" + tail, "{}}",
                  "exclude each other");
}

}  // namespace zs
