// importers/pov: object blocks, CSG, transforms, bounds and clips, camera, lights, settings and
// textures as they land in the scene model. Geometry is checked by building the scene into shapes
// (core/build/build.h) and asking Inside() or shooting rays. Colour values from POV-Ray's include
// files and colour keywords were measured with POV-Ray 3.7.0.10 (#debug vstr(5, C, ...)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "core/build/build.h"
#include "core/render/camera.h"
#include "core/render/image_io.h"
#include "core/render/image_png.h"
#include "tests/importers/pov_test_util.h"

namespace zs {
namespace {

using povtest::ErrorOf;
using povtest::Import;
using povtest::ShapeAs;

#define EXPECT_HAS(haystack, needle)                                 \
    EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
        << "expected to find: " << (needle) << "\nin: " << (haystack)

std::string Joined(const std::vector<std::string> &v) {
    std::string s;
    for (const std::string &x : v) s += x + "\n";
    return s;
}

// The scene built into shapes.
struct Built {
    PovImportResult r;
    BuiltObjects b;
    explicit Built(const std::string &text, PovImportOptions opt = {})
        : r(Import(text, opt)), b(BuildObjects(r.scene, "")) {}
    const Shape &operator[](size_t i) const { return *b.shapes.at(i); }
};

// The nearest hit of a ray, or -1.
double Hit(const Shape &s, Point3 o, Vec3 d) {
    auto h = s.Intersect(Ray{o, d}, 1e-9, 1e30);
    return h ? h->t : -1;
}

// ---- primitives ------------------------------------------------------------------------------

TEST(PovImport, SphereBoxPlane) {
    PovImportResult r = Import(R"(
sphere { <1, 2, 3>, 0.5 }
box { <1, -2, 3>, <-1, 2, -3> }
plane { <0, 0, 2>, 1.5 }
)");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    const auto &s = ShapeAs<SphereDesc>(r.scene.objects[0]);
    EXPECT_EQ(s.center.x, 1);
    EXPECT_EQ(s.center.y, 2);
    EXPECT_EQ(s.center.z, 3);
    EXPECT_EQ(s.radius, 0.5);
    EXPECT_EQ(r.scene.objects[0].loc.ToString(), "test.pov:2:1");
    const auto &b = ShapeAs<BoxDesc>(r.scene.objects[1]);  // corners in any order
    EXPECT_EQ(b.corner1.x, -1);
    EXPECT_EQ(b.corner1.y, -2);
    EXPECT_EQ(b.corner1.z, -3);
    EXPECT_EQ(b.corner2.x, 1);
    EXPECT_EQ(b.corner2.y, 2);
    EXPECT_EQ(b.corner2.z, 3);
    // POV-Ray makes the normal a unit vector and keeps the distance: the plane z = 1.5.
    const auto &p = ShapeAs<PlaneDesc>(r.scene.objects[2]);
    EXPECT_EQ(p.normal.z, 1);
    EXPECT_EQ(p.distance, 1.5);
}

TEST(PovImport, CylinderCappedAndOpen) {
    Built s(R"(
cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 }
cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 open }
)");
    ASSERT_EQ(s.b.shapes.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        SCOPED_TRACE(i == 0 ? "capped" : "open");
        EXPECT_TRUE(s[i].Inside({0, 1, 0}));
        EXPECT_TRUE(s[i].Inside({0.45, 1.9, 0}));
        EXPECT_FALSE(s[i].Inside({0.55, 1, 0}));
        EXPECT_FALSE(s[i].Inside({0, 2.1, 0}));
        EXPECT_FALSE(s[i].Inside({0, -0.1, 0}));
        EXPECT_NEAR(Hit(s[i], {-5, 1, 0}, {1, 0, 0}), 4.5, 1e-9);  // the side
    }
    EXPECT_NEAR(Hit(s[0], {0, 5, 0}, {0, -1, 0}), 3, 1e-9);         // the cap at y = 2
    EXPECT_NEAR(Hit(s[0], {0, -5, 0}, {0, 1, 0}), 5, 1e-9);         // the base at y = 0
    EXPECT_EQ(Hit(s[1], {0, 5, 0}, {0, -1, 0}), -1);                // open: through both ends
    EXPECT_NEAR(Hit(s[1], {0, 2.5, 0}, {0.25, -1, 0}), 2, 1e-9);    // the inside of the tube
    EXPECT_NEAR(Hit(s[0], {0, 2.5, 0}, {0.25, -1, 0}), 0.5, 1e-9);  // capped: the cap first
}

TEST(PovImport, CylinderAndConeAreQuadricsCutToASlab) {
    // Read as what they are, in the frame of base -> cap: no CSG to recognise later.
    PovImportResult r =
        Import("cylinder { <0, 0, 0>, <0, 2, 0>, 0.5 }\ncone { 0, 1, <0, 2, 0>, 0.5 open }\n");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    const auto &cyl = ShapeAs<QuadricDesc>(r.scene.objects[0]);
    ASSERT_TRUE(cyl.slab);
    EXPECT_EQ(cyl.slab->ylo, 0);
    EXPECT_EQ(cyl.slab->yhi, 1);
    EXPECT_FALSE(cyl.slab->open);
    EXPECT_EQ(cyl.form, "cylinder");
    const auto &cone = ShapeAs<QuadricDesc>(r.scene.objects[1]);
    ASSERT_TRUE(cone.slab);
    EXPECT_TRUE(cone.slab->open);
    EXPECT_EQ(cone.form, "cone");
    EXPECT_FALSE(r.scene.objects[1].clippedBy);
}

TEST(PovImport, ConeCappedAndOpen) {
    // Radius 1 at y = 0 to 0.5 at y = 2: 0.75 at y = 1; the double cone's apex (y = 4) is cut off.
    Built s(R"(
cone { <0, 0, 0>, 1, <0, 2, 0>, 0.5 }
cone { <0, 0, 0>, 1, <0, 2, 0>, 0.5 open }
)");
    ASSERT_EQ(s.b.shapes.size(), 2u);
    for (int i = 0; i < 2; ++i) {
        SCOPED_TRACE(i == 0 ? "capped" : "open");
        EXPECT_TRUE(s[i].Inside({0.7, 1, 0}));
        EXPECT_FALSE(s[i].Inside({0.8, 1, 0}));
        EXPECT_FALSE(s[i].Inside({0, 3, 0}));
        EXPECT_FALSE(s[i].Inside({0, 5, 0}));  // the other nappe
        EXPECT_NEAR(Hit(s[i], {-5, 1, 0}, {1, 0, 0}), 4.25, 1e-9);
    }
    EXPECT_NEAR(Hit(s[0], {0, 5, 0}, {0, -1, 0}), 3, 1e-9);
    EXPECT_NEAR(Hit(s[0], {0, -5, 0}, {0, 1, 0}), 5, 1e-9);
    EXPECT_EQ(Hit(s[1], {0, 3, 0}, {0, -1, 0}), -1);
}

TEST(PovImport, CylinderAlongAnyAxis) {
    Built s("cylinder { <1, 1, 1>, <4, 5, 1>, 0.5 }\n");  // length 5 along (0.6, 0.8, 0)
    EXPECT_TRUE(s[0].Inside({2.5, 3, 1}));
    EXPECT_TRUE(s[0].Inside({2.5, 3, 1.45}));
    EXPECT_FALSE(s[0].Inside({2.5, 3, 1.55}));
    EXPECT_FALSE(s[0].Inside({4.6, 5.8, 1}));
    EXPECT_FALSE(s[0].Inside({0.4, 0.2, 1}));
}

TEST(PovImport, TorusQuadric) {
    PovImportResult r = Import(R"(
torus { 2, 0.5 sturm }
quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, -10 }
)");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    const auto &t = ShapeAs<TorusDesc>(r.scene.objects[0]);
    EXPECT_EQ(t.major, 2);
    EXPECT_EQ(t.minor, 0.5);
    const auto &q = ShapeAs<QuadricDesc>(r.scene.objects[1]);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(q.coef[i], i + 1) << "coefficient " << i;
    EXPECT_EQ(q.coef[9], -10);
}

std::map<std::array<int, 3>, double> Terms(const PolyDesc &p) {
    std::map<std::array<int, 3>, double> m;
    for (const Monomial &t : p.terms) m[{t.i, t.j, t.k}] = t.c;
    return m;
}

TEST(PovImport, PolyCoefficientOrder) {
    // POV-Ray's order: descending lexicographic (i, j, k); the quartic's 1st is x^4, the 35th
    // the constant. poly 2: x², xy, xz, x, y², yz, y, z², z, 1.
    std::string quartic = "quartic { <1";
    for (int i = 0; i < 33; ++i) quartic += ", 0";
    quartic += ", -1> sturm }\n";
    PovImportResult r = Import(quartic + "poly { 2, <1,2,3,4,5,6,7,8,9,10> }\n" +
                               "cubic { <1, 0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,0,0,0, 2> }\n");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    const auto &q = ShapeAs<PolyDesc>(r.scene.objects[0]);
    EXPECT_EQ(q.degree, 4);
    auto qt = Terms(q);
    EXPECT_EQ(qt.size(), 2u);
    EXPECT_EQ((qt[{4, 0, 0}]), 1);
    EXPECT_EQ((qt[{0, 0, 0}]), -1);
    auto p2 = Terms(ShapeAs<PolyDesc>(r.scene.objects[1]));
    const std::array<int, 3> order2[] = {{2, 0, 0}, {1, 1, 0}, {1, 0, 1}, {1, 0, 0}, {0, 2, 0},
                                         {0, 1, 1}, {0, 1, 0}, {0, 0, 2}, {0, 0, 1}, {0, 0, 0}};
    for (int n = 0; n < 10; ++n)
        EXPECT_EQ(p2[order2[n]], n + 1) << "coefficient " << n + 1 << " is x^" << order2[n][0]
                                        << " y^" << order2[n][1] << " z^" << order2[n][2];
    const auto &c = ShapeAs<PolyDesc>(r.scene.objects[2]);
    EXPECT_EQ(c.degree, 3);
    auto ct = Terms(c);
    EXPECT_EQ((ct[{3, 0, 0}]), 1);  // 20 coefficients: the 20th is the constant
    EXPECT_EQ((ct[{0, 0, 0}]), 2);
    EXPECT_EQ(ct.size(), 2u);
}

TEST(PovImport, PolyErrors) {
    std::string big = "poly { 17, <1";
    for (int i = 0; i < 1139; ++i) big += ",0";  // (17+1)(17+2)(17+3)/6 coefficients
    big += "> }\n";
    const std::string e = ErrorOf(big);
    EXPECT_HAS(e, "test.pov:1:1: error:");
    EXPECT_HAS(e, "17");
    const std::string few = ErrorOf("quartic { <1, 2, 3> }\n");
    EXPECT_HAS(few, "test.pov:1:19: error:");  // the '>' where a 4th coefficient should be
    std::string many = "quartic { <1";
    for (int i = 0; i < 35; ++i) many += ", 0";
    const std::string e36 = ErrorOf(many + "> }\n");
    EXPECT_HAS(e36, "test.pov:1:");
    EXPECT_HAS(e36, "35 coefficients");
}

TEST(PovImport, Polynomial) {
    PovImportResult r =
        Import("polynomial { 4, xyz(4,0,0): 1, xyz(0,2,1): -2.5, xyz(0,0,0): -1 sturm }\n");
    const auto &p = ShapeAs<PolyDesc>(r.scene.objects.at(0));
    EXPECT_EQ(p.degree, 4);
    auto t = Terms(p);
    EXPECT_EQ(t.size(), 3u);
    EXPECT_EQ((t[{4, 0, 0}]), 1);
    EXPECT_EQ((t[{0, 2, 1}]), -2.5);
    EXPECT_EQ((t[{0, 0, 0}]), -1);
    EXPECT_HAS(ErrorOf("polynomial { 2, xyz(3,0,0): 1 }\n"), "exceeds the order 2");
}

TEST(PovImport, Blob) {
    PovImportResult r = Import(R"(
blob {
  threshold 0.6
  sphere { <0, 0, 0>, 1, 2 }
  sphere { <1, 0, 0>, 1.5, strength -1 }
  cylinder { <0, 0, 0>, <0, 1, 0>, 0.5, 3 }
  sphere { 0, 1, 1 translate <0, 0, 4> }
  sphere { 0, 1, 1 scale 2 }
}
blob { sphere { 0, 1, 1 } }
)");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    const auto &b = ShapeAs<BlobDesc>(r.scene.objects[0]);
    EXPECT_EQ(b.kernel, BlobKernel::Pov);
    EXPECT_EQ(b.threshold, 0.6);
    ASSERT_EQ(b.components.size(), 5u);
    EXPECT_EQ(b.components[0].type, BlobComponentDesc::Type::Point);
    EXPECT_EQ(b.components[0].radius, 1);
    EXPECT_EQ(b.components[0].strength, 2);
    EXPECT_EQ(b.components[1].a.x, 1);
    EXPECT_EQ(b.components[1].radius, 1.5);
    EXPECT_EQ(b.components[1].strength, -1);
    EXPECT_EQ(b.components[2].type, BlobComponentDesc::Type::Segment);
    EXPECT_EQ(b.components[2].b.y, 1);
    EXPECT_EQ(b.components[2].radius, 0.5);
    EXPECT_EQ(b.components[2].strength, 3);
    EXPECT_EQ(b.components[3].a.z, 4);     // the component's translate moves its centre
    EXPECT_EQ(b.components[4].radius, 2);  // a uniform scale scales its radius
    EXPECT_EQ(b.components[4].strength, 1);
    EXPECT_EQ(ShapeAs<BlobDesc>(r.scene.objects[1]).threshold, 1);  // POV-Ray's default
}

TEST(PovImport, Superellipsoid) {
    PovImportResult r = Import("superellipsoid { <0.5, 0.25> }\n");
    const auto &s = ShapeAs<SuperellipsoidDesc>(r.scene.objects.at(0));
    EXPECT_EQ(s.e, 0.5);
    EXPECT_EQ(s.n, 0.25);
    EXPECT_HAS(ErrorOf("superellipsoid { <0, 1> }\n"), "test.pov:1:1: error:");
}

TEST(PovImport, IsosurfaceBoxAndSphereContainers) {
    Built s(R"(
#declare R = 1.5;
isosurface { function { x*x + y*y + z*z - R*R } contained_by { box { -2, <2, 2, 3> } }
             threshold 0.25 open }
isosurface { function { sqrt(x*x + y*y + z*z) - 1 } contained_by { sphere { <0, 0, 0>, 2 } } }
)");
    ASSERT_EQ(s.r.scene.objects.size(), 2u);
    const auto &a = ShapeAs<IsosurfaceDesc>(s.r.scene.objects[0]);
    EXPECT_FALSE(a.sphereContainer);
    EXPECT_EQ(a.boxMin.x, -2);
    EXPECT_EQ(a.boxMax.z, 3);
    EXPECT_EQ(a.threshold, 0.25);
    EXPECT_TRUE(a.open);
    EXPECT_TRUE(a.program != nullptr);
    EXPECT_HAS(a.expression, "x");
    const auto &b = ShapeAs<IsosurfaceDesc>(s.r.scene.objects[1]);
    EXPECT_TRUE(b.sphereContainer);
    EXPECT_EQ(b.sphereRadius, 2);
    EXPECT_FALSE(b.open);
    EXPECT_EQ(b.threshold, 0);
    // x² + y² + z² - 2.25 < 0.25: radius sqrt(2.5) = 1.58.
    EXPECT_TRUE(s[0].Inside({1.55, 0, 0}));
    EXPECT_FALSE(s[0].Inside({1.6, 0, 0}));
    EXPECT_NEAR(Hit(s[0], {-5, 0, 0}, {1, 0, 0}), 5 - std::sqrt(2.5), 1e-6);
    EXPECT_NEAR(Hit(s[1], {0, -5, 0}, {0, 1, 0}), 4, 1e-6);
    EXPECT_HAS(ErrorOf("isosurface { contained_by { box { -1, 1 } } }\n"), "without a function");
}

// ---- CSG, object copies, inverse ------------------------------------------------------------

TEST(PovImport, CsgKinds) {
    PovImportResult r = Import(R"(
union { sphere { 0, 1 } box { -1, 1 } }
merge { sphere { 0, 1 } sphere { x, 1 } sphere { y, 1 } }
intersection { sphere { 0, 1 } plane { y, 0 } }
difference { box { -1, 1 } sphere { 0, 1.2 } cylinder { -2*x, 2*x, 0.2 } }
)");
    ASSERT_EQ(r.scene.objects.size(), 4u);
    const CsgDesc::Op ops[] = {CsgDesc::Op::Union, CsgDesc::Op::Merge, CsgDesc::Op::Intersection,
                               CsgDesc::Op::Difference};
    const size_t counts[] = {2, 3, 2, 3};
    for (int i = 0; i < 4; ++i) {
        const auto &c = ShapeAs<CsgDesc>(r.scene.objects[i]);
        EXPECT_EQ(c.op, ops[i]) << i;
        EXPECT_EQ(c.children.size(), counts[i]) << i;
    }
    BuiltObjects b = BuildObjects(r.scene, "");
    EXPECT_TRUE(b.shapes[2]->Inside({0, -0.5, 0}));
    EXPECT_FALSE(b.shapes[2]->Inside({0, 0.5, 0}));
    EXPECT_TRUE(b.shapes[3]->Inside({0.95, 0.95, 0.95}));
    EXPECT_FALSE(b.shapes[3]->Inside({0, 0, 0}));
}

TEST(PovImport, ObjectCopiesAndModifies) {
    PovImportResult r = Import(R"(
#declare Ball = sphere { 0, 1 pigment { rgb <1, 0, 0> } }
object { Ball translate <3, 0, 0> }
object { Ball pigment { rgb <0, 1, 0> } inverse }
object { Ball }
)");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    EXPECT_EQ(r.scene.objects[0].transform.ops.size(), 1u);
    EXPECT_EQ(r.scene.objects[0].transform.ops[0].v.x, 3);
    EXPECT_TRUE(r.scene.objects[1].inverse);
    ASSERT_TRUE(r.scene.objects[1].material);
    EXPECT_EQ(r.scene.objects[1].material->color, (RGB{0, 1, 0}));
    // The declared object is not changed by its copies.
    EXPECT_TRUE(r.scene.objects[2].transform.ops.empty());
    EXPECT_FALSE(r.scene.objects[2].inverse);
    ASSERT_TRUE(r.scene.objects[2].material);
    EXPECT_EQ(r.scene.objects[2].material->color, (RGB{1, 0, 0}));
    EXPECT_EQ(r.scene.objects[2].loc.ToString(), "test.pov:5:1");
    EXPECT_HAS(ErrorOf("#declare N = 3;\nobject { N }\n"), "test.pov:2:10: error:");
}

TEST(PovImport, InverseBuilds) {
    Built s("sphere { 0, 1 inverse }\n");
    EXPECT_FALSE(s[0].Inside({0, 0, 0}));
    EXPECT_TRUE(s[0].Inside({2, 0, 0}));
}

// ---- bounds, clips, transforms ---------------------------------------------------------------

TEST(PovImport, ClippedAndBoundedBy) {
    Built s(R"(
sphere { 0, 1 clipped_by { plane { x, 0 } } }
quadric { <1, 1, 1>, 0, 0, -1 bounded_by { box { -1, <1, 1, 0> } } clipped_by { bounded_by } }
)");
    ASSERT_EQ(s.b.shapes.size(), 2u);
    EXPECT_TRUE(s[0].Inside({-0.5, 0, 0}));
    EXPECT_FALSE(s[0].Inside({0.5, 0, 0}));
    ASSERT_TRUE(s.r.scene.objects[1].boundedBy && s.r.scene.objects[1].clippedBy);
    EXPECT_EQ(s.r.scene.objects[1].boundedBy, s.r.scene.objects[1].clippedBy);
    EXPECT_TRUE(s[1].Inside({0, 0, -0.5}));
    EXPECT_FALSE(s[1].Inside({0, 0, 0.5}));
    EXPECT_HAS(ErrorOf("sphere { 0, 1 clipped_by { bounded_by } }\n"), "test.pov:1:15: error:");
}

TEST(PovImport, TransformAfterClipMovesItBeforeDoesNot) {
    Built s(R"(
sphere { 0, 1 clipped_by { plane { x, 0 } } translate x*10 }
sphere { 0, 1 translate x*10 clipped_by { plane { x, 10 } } }
sphere { 0, 1 translate x*10 clipped_by { plane { x, 0 } } }
)");
    EXPECT_TRUE(s[0].Inside({9.5, 0, 0}));
    EXPECT_FALSE(s[0].Inside({10.5, 0, 0}));
    EXPECT_TRUE(s[1].Inside({9.5, 0, 0}));  // the clip written in world space at x = 10
    EXPECT_FALSE(s[1].Inside({10.5, 0, 0}));
    EXPECT_FALSE(s[2].Inside({9.5, 0, 0}));  // all of it is beyond x = 0
    EXPECT_FALSE(s[2].Inside({10.5, 0, 0}));
}

TEST(PovImport, CsgTransformBetweenChildrenAppliesToThoseBefore) {
    Built s("union { sphere { 0, 1 } translate x*10 sphere { 0, 1 } rotate y*90 }\n");
    // The first: moved to x = 10, then turned to z = -10; the second only turned (stays at 0).
    EXPECT_TRUE(s[0].Inside({0, 0, -10}));
    EXPECT_FALSE(s[0].Inside({10, 0, 0}));
    EXPECT_TRUE(s[0].Inside({0, 0, 0}));
    EXPECT_FALSE(s[0].Inside({0, 0, 10}));
}

TEST(PovImport, Transforms) {
    Built s(R"(
#declare T = transform { scale 2 translate <1, 0, 0> }
sphere { 0, 1 translate <0, 5, 0> }
sphere { 0, 1 rotate <0, 0, 90> translate x }
sphere { 0, 0.5 translate x rotate <0, 0, 90> }
sphere { 0, 1 scale <2, 1, 1> }
sphere { 0, 1 matrix <1, 0, 0,  0, 1, 0,  0, 0, 1,  0, 0, 7> }
sphere { 0, 1 transform { T } }
sphere { 0, 1 transform T }
sphere { x, 1 transform { T inverse } }
sphere { 0, 1 transform { translate 3*z scale 2 } }
)");
    ASSERT_EQ(s.b.shapes.size(), 9u);
    EXPECT_TRUE(s[0].Inside({0, 5.9, 0}));
    EXPECT_FALSE(s[0].Inside({0, 0, 0}));
    EXPECT_TRUE(s[1].Inside({1.9, 0, 0}));
    EXPECT_TRUE(s[2].Inside({0, 1.4, 0}));  // POV-Ray's order: translate, then rotate
    EXPECT_FALSE(s[2].Inside({1, 0, 0}));
    EXPECT_TRUE(s[3].Inside({1.9, 0, 0}));
    EXPECT_FALSE(s[3].Inside({0, 1.1, 0}));
    EXPECT_TRUE(s[4].Inside({0, 0, 7.9}));
    EXPECT_FALSE(s[4].Inside({0, 0, 0}));
    for (int i : {5, 6}) {  // scale 2 then translate x: centre <1,0,0>, radius 2
        EXPECT_TRUE(s[i].Inside({2.9, 0, 0})) << i;
        EXPECT_FALSE(s[i].Inside({-1.1, 0, 0})) << i;
    }
    // The inverse of T: x -> (x - 1) / 2, so the sphere at <1,0,0> goes to 0, radius 0.5.
    EXPECT_TRUE(s[7].Inside({0.45, 0, 0}));
    EXPECT_FALSE(s[7].Inside({0.55, 0, 0}));
    EXPECT_TRUE(s[8].Inside({0, 0, 7.9}));  // radius 2 around <0, 0, 6>
    EXPECT_FALSE(s[8].Inside({0, 0, 3.9}));
}

// ---- camera, lights, settings ----------------------------------------------------------------

TEST(PovImport, CameraFields) {
    PovImportOptions opt;
    opt.width = 400;
    opt.height = 200;
    PovImportResult r = Import(R"(
camera { location <1, 2, -5> look_at <0, 1, 0> angle 50 right x*image_width/image_height }
sphere { 0, 1 }
)",
                               opt);
    const CameraDesc &c = r.scene.camera;
    EXPECT_EQ(c.type, CameraDesc::Type::Perspective);
    EXPECT_EQ(c.location.x, 1);
    EXPECT_EQ(c.location.z, -5);
    ASSERT_TRUE(c.lookAt);
    EXPECT_EQ(c.lookAt->y, 1);
    ASSERT_TRUE(c.angle);
    EXPECT_EQ(*c.angle, 50);
    ASSERT_TRUE(c.right);
    EXPECT_EQ(c.right->x, 2);
    EXPECT_EQ(r.scene.settings.width, 400);
    EXPECT_EQ(r.scene.settings.height, 200);
}

TEST(PovImport, CameraDefaultsOrthographicAndTransforms) {
    PovImportResult none = Import("sphere { 0, 1 }\n");
    ASSERT_TRUE(none.scene.camera.right);
    EXPECT_DOUBLE_EQ(none.scene.camera.right->x, 1.33);  // POV-Ray's default right
    PovImportResult plain = Import("camera { location -5*z }\nsphere { 0, 1 }\n");
    ASSERT_TRUE(plain.scene.camera.right);
    EXPECT_DOUBLE_EQ(plain.scene.camera.right->x, 1.33);
    PovImportResult ortho = Import("camera { orthographic location -5*z }\nsphere { 0, 1 }\n");
    EXPECT_EQ(ortho.scene.camera.type, CameraDesc::Type::Orthographic);
    PovImportResult moved = Import(
        "#declare C = camera { location <0, 0, -5> look_at 0 }\n"
        "camera { C translate <2, 0, 0> }\nsphere { 0, 1 }\n");
    Camera cam(moved.scene.camera, 320, 240);
    EXPECT_NEAR(cam.Location().x, 2, 1e-12);
    EXPECT_NEAR(cam.Location().z, -5, 1e-12);
    Ray centre = cam.GenerateRay(160, 120);
    EXPECT_NEAR(centre.d.x, 0, 1e-9);  // still looking along +z
    EXPECT_NEAR(centre.d.z, 1, 1e-9);
    PovImportResult turned =
        Import("camera { location <0, 0, -5> look_at 0 rotate y*90 }\nsphere { 0, 1 }\n");
    Camera ct(turned.scene.camera, 320, 240);
    EXPECT_NEAR(ct.Location().x, -5, 1e-9);  // rotate y*90 takes -z to -x
    EXPECT_NEAR(ct.GenerateRay(160, 120).d.x, 1, 1e-9);
}

TEST(PovImport, LightsBackgroundGlobalSettings) {
    PovImportResult r = Import(R"(
light_source { <1, 2, 3> color rgb <1, 0.5, 0.25> }
light_source { <0, 10, 0>, 1 spotlight point_at 0 radius 10 falloff 20 }
light_source { <0, 5, 0> rgb 1 area_light x, z, 3, 3 adaptive 1 jitter }
union { sphere { 0, 1 } light_source { <0, 1, 0> rgb 1 } translate x*4 }
background { color rgb <0.1, 0.2, 0.3> }
global_settings { ambient_light rgb <0.5, 0.5, 1> max_trace_level 12 assumed_gamma 2.2 }
)");
    ASSERT_EQ(r.scene.lights.size(), 4u);
    EXPECT_EQ(r.scene.lights[0].position.z, 3);
    EXPECT_EQ(r.scene.lights[0].color, (RGB{1, 0.5, 0.25}));
    EXPECT_EQ(r.scene.lights[1].position.y, 10);
    EXPECT_EQ(r.scene.lights[2].position.y, 5);
    // A light in a CSG moves with it.
    bool moved = false;
    for (const LightDesc &l : r.scene.lights) moved |= l.position.x == 4 && l.position.y == 1;
    EXPECT_TRUE(moved);
    EXPECT_EQ(r.scene.objects.size(), 1u);
    EXPECT_EQ(r.scene.background, (RGB{0.1, 0.2, 0.3}));
    EXPECT_EQ(r.scene.ambientLight, (RGB{0.5, 0.5, 1}));
    EXPECT_EQ(r.scene.settings.maxDepth, 12);
    // The light kinds are read as POV-Ray reads them.
    const LightDesc &spot = r.scene.lights[1];
    EXPECT_EQ(spot.type, LightDesc::Type::Spot);
    EXPECT_EQ(spot.radius, 10);
    EXPECT_EQ(spot.falloff, 20);
    EXPECT_EQ(spot.pointAt.y, 0);
    const LightDesc &area = r.scene.lights[2];
    EXPECT_TRUE(area.IsArea());
    EXPECT_EQ(area.size1, 3);
    EXPECT_EQ(area.axis1.x, 1);
    EXPECT_EQ(area.axis2.z, 1);
    EXPECT_EQ(area.adaptive, 1);
    EXPECT_TRUE(area.jitter);
    EXPECT_HAS(Joined(r.approximations), "test.pov:4:65: area light jitter");
    // assumed_gamma is the working gamma; without it a scene older than 3.7 has its gamma off.
    EXPECT_EQ(r.scene.settings.workingGamma, 2.2);
    EXPECT_FALSE(r.scene.settings.gammaOff);
    PovImportResult g1 = Import("global_settings { assumed_gamma 1 }\nsphere { 0, 1 }\n");
    EXPECT_TRUE(g1.warnings.empty()) << Joined(g1.warnings);
    PovImportResult off = Import("sphere { 0, 1 }\n");
    EXPECT_TRUE(off.scene.settings.gammaOff);
    EXPECT_HAS(Joined(off.warnings), "test.pov:1:1: warning: no #version 3.7 and no assumed_gamma");
    EXPECT_FALSE(Import("#version 3.7;\nsphere { 0, 1 }\n").scene.settings.gammaOff);
}

// ---- colours and textures --------------------------------------------------------------------

RGB ColorOf(const std::string &pigment) {
    PovImportResult r =
        Import("#include \"colors.inc\"\nsphere { 0, 1 pigment { " + pigment + " } }\n");
    if (!r.scene.objects.at(0).material) return {-1, -1, -1};
    return r.scene.objects[0].material->color;
}

void ExpectColor(const RGB &c, double r, double g, double b, const std::string &what) {
    EXPECT_NEAR(c.r, r, 1e-6) << what;
    EXPECT_NEAR(c.g, g, 1e-6) << what;
    EXPECT_NEAR(c.b, b, 1e-6) << what;
}

TEST(PovImport, Colours) {
    // Values printed by POV-Ray 3.7.0.10 (vstr(5, C, ",", 0, 6)).
    ExpectColor(ColorOf("rgb <0.1, 0.2, 0.3>"), 0.1, 0.2, 0.3, "rgb");
    ExpectColor(ColorOf("rgb 0.5"), 0.5, 0.5, 0.5, "rgb 0.5");
    ExpectColor(ColorOf("srgb <0.5, 0.2, 1>"), 0.214041, 0.033105, 1, "srgb");
    ExpectColor(ColorOf("color red 1 green 0.5"), 1, 0.5, 0, "color red green");
    ExpectColor(ColorOf("White*0.35"), 0.35, 0.35, 0.35, "White*0.35");
    ExpectColor(ColorOf("Gray35"), 0.35, 0.35, 0.35, "Gray35");
    ExpectColor(ColorOf("color Aquamarine"), 0.439216, 0.858824, 0.576471, "Aquamarine");
    ExpectColor(ColorOf("Red + Blue*0.5"), 1, 0, 0.5, "Red + Blue*0.5");
}

TEST(PovImport, FilterTransmitAndInteriorAreRead) {
    struct Case {
        const char *pigment;
        double r, filter, transmit;
    };
    for (const Case &c : {Case{"rgbf <0.1, 0.2, 0.3, 0.4>", 0.1, 0.4, 0},
                          Case{"rgbt <0.1, 0.2, 0.3, 0.4>", 0.1, 0, 0.4},
                          Case{"rgbft <0.1, 0.2, 0.3, 0.4, 0.5>", 0.1, 0.4, 0.5},
                          Case{"color rgb <1, 0, 0> filter 0.5", 1, 0.5, 0}}) {
        PovImportResult r = Import(std::string("sphere { 0, 1 pigment { ") + c.pigment +
                                   " } interior { ior 1.5 fade_distance 2 fade_power 1001 "
                                   "fade_color rgb <0.5, 0, 0> } }\n");
        ASSERT_TRUE(r.scene.objects.at(0).material) << c.pigment;
        const Material &m = *r.scene.objects[0].material;
        EXPECT_NEAR(m.color.r, c.r, 1e-12) << c.pigment;
        EXPECT_NEAR(m.filter, c.filter, 1e-12) << c.pigment;
        EXPECT_NEAR(m.transmit, c.transmit, 1e-12) << c.pigment;
        EXPECT_EQ(m.ior, 1.5);
        EXPECT_EQ(m.fadeDistance, 2);
        EXPECT_EQ(m.fadePower, 1001);
        EXPECT_EQ(m.fadeColor.r, 0.5);
        EXPECT_TRUE(r.approximations.empty()) << Joined(r.approximations);
    }
    // The old syntax, finish { ior }, and a CSG's interior reaching a child with its own texture.
    PovImportResult old = Import(
        "sphere { 0, 1 pigment { rgbf 1 } finish { refraction 1 ior 1.33 } }\n"
        "union { sphere { 0, 1 pigment { rgbt 1 } } sphere { 1, 1 } interior { ior 2 } }\n");
    EXPECT_EQ(old.scene.objects.at(0).material->ior, 1.33);
    const auto &csg = std::get<CsgDesc>(old.scene.objects.at(1).shape);
    EXPECT_EQ(csg.children.at(0).material->ior, 2);
    EXPECT_EQ(old.scene.objects.at(1).material->ior, 2);
}

TEST(PovImport, FinishFieldsAndDefaultTexture) {
    PovImportResult r = Import(R"(
sphere { 0, 1 }
sphere { 0, 1 pigment { rgb <0.2, 0.4, 0.6> }
  finish { ambient 0.2 diffuse 0.8 brilliance 3 phong 0.5 phong_size 60 specular 0.3
           roughness 0.02 reflection 0.25 } }
sphere { 0, 1 finish { reflection { 0.4 } } }
)");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    ASSERT_TRUE(r.scene.objects[0].material);
    const Material &d = *r.scene.objects[0].material;
    EXPECT_EQ(d.color, (RGB{0, 0, 0}));  // POV-Ray's default pigment is black
    EXPECT_EQ(d.ambient, (RGB{0.1, 0.1, 0.1}));
    EXPECT_EQ(d.diffuse, 0.6);
    const Material &m = *r.scene.objects[1].material;
    EXPECT_EQ(m.color, (RGB{0.2, 0.4, 0.6}));
    EXPECT_EQ(m.ambient, (RGB{0.2, 0.2, 0.2}));
    EXPECT_EQ(m.diffuse, 0.8);
    EXPECT_EQ(m.brilliance, 3);
    EXPECT_EQ(m.phong, 0.5);
    EXPECT_EQ(m.phongSize, 60);
    EXPECT_EQ(m.specular, 0.3);
    EXPECT_EQ(m.roughness, 0.02);
    EXPECT_EQ(m.reflectionMin, (RGB{0.25, 0.25, 0.25}));
    EXPECT_EQ(m.reflectionMax, m.reflectionMin);
    EXPECT_EQ(r.scene.objects[2].material->reflectionMin, (RGB{0.4, 0.4, 0.4}));
    EXPECT_EQ(r.scene.objects[2].material->reflectionMax, (RGB{0.4, 0.4, 0.4}));
    EXPECT_EQ(r.scene.objects[2].material->color, (RGB{0, 0, 0}));
}

TEST(PovImport, TexturesIncIdentifiers) {
    PovImportResult r = Import(
        "#include \"textures.inc\"\nsphere { 0, 1 texture { Polished_Chrome } }\n"
        "#declare F = finish { phong 0.7 }\n#declare P = pigment { rgb <0, 0, 1> }\n"
        "sphere { 0, 1 pigment { P } finish { F } }\n");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    const Material &m = *r.scene.objects[0].material;
    // textures.inc: pigment rgb 0.2, ambient 0.1 diffuse 0.7 brilliance 6 reflection 0.6
    // phong 0.8 phong_size 120.
    EXPECT_EQ(m.color, (RGB{0.2, 0.2, 0.2}));
    EXPECT_EQ(m.diffuse, 0.7);
    EXPECT_EQ(m.brilliance, 6);
    EXPECT_EQ(m.reflectionMax, (RGB{0.6, 0.6, 0.6}));
    EXPECT_EQ(m.phong, 0.8);
    EXPECT_EQ(m.phongSize, 120);
    EXPECT_EQ(r.scene.objects[1].material->color, (RGB{0, 0, 1}));
    EXPECT_EQ(r.scene.objects[1].material->phong, 0.7);
}

TEST(PovImport, PatternPigmentsAreReadOrApproximated) {
    PovImportResult r = Import(R"(
sphere { 0, 1 pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> } }
sphere { 0, 1
  pigment { pavement color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } } }
sphere { 0, 1 pigment { rgb 1 } normal { bumps 0.4 scale 0.1 } }
sphere { 0, 1 normal { facets 0.5 } }
)");
    ASSERT_EQ(r.scene.objects.size(), 4u);
    // The checker is modelled: its two colours, its average as the stand-in colour.
    const Material &checker = *r.scene.objects[0].material;
    ASSERT_TRUE(checker.pigment);
    EXPECT_EQ(checker.pigment->pattern.kind, PatternDesc::Kind::Checker);
    ASSERT_EQ(checker.pigment->colors.size(), 2u);
    ExpectColor(checker.pigment->colors[0].rgb, 1, 0, 0, "checker's first colour");
    ExpectColor(checker.pigment->colors[1].rgb, 0, 0, 1, "checker's second colour");
    ExpectColor(checker.color, 0.5, 0, 0.5, "checker's average");
    ExpectColor(r.scene.objects[1].material->color, 0.5, 0.25, 0, "pavement map's average");
    EXPECT_FALSE(r.scene.objects[1].material->pigment);
    ExpectColor(r.scene.objects[2].material->color, 1, 1, 1, "plain colour under a normal");
    // bumps is modelled (its amount and scale); a facets normal is not, and is listed.
    const auto &bumps = r.scene.objects[2].material->normal;
    ASSERT_TRUE(bumps);
    EXPECT_EQ(bumps->form, NormalDesc::Form::Bumps);
    EXPECT_EQ(bumps->amount, 0.4);
    EXPECT_NEAR(bumps->objectFromPattern.ApplyPoint({1, 0, 0}).x, 0.1, 1e-15);
    EXPECT_FALSE(r.scene.objects[3].material->normal);
    const std::string a = Joined(r.approximations);
    EXPECT_HAS(a, "test.pov:4:13: pattern pigment 'pavement'");
    EXPECT_HAS(a, "test.pov:6:24: normal pattern 'facets'");
    EXPECT_EQ(r.approximations.size(), 2u) << a;
}

// ---- unsupported objects and errors ----------------------------------------------------------

TEST(PovImport, UnsupportedObjects) {
    const std::string text = R"(
sphere { 0, 1 }
  lathe { linear_spline 3, <0,0>, <1,1>, <0,2> }
box { -1, 1 }
)";
    const std::string e = ErrorOf(text);
    EXPECT_HAS(e, "test.pov:3:3: error: lathe");
    PovImportOptions opt;
    opt.skipUnsupported = true;
    PovImportResult r = Import(text, opt);
    ASSERT_EQ(r.scene.objects.size(), 2u);
    EXPECT_TRUE(std::holds_alternative<BoxDesc>(r.scene.objects[1].shape));
    ASSERT_EQ(r.skipped.size(), 1u);
    EXPECT_EQ(r.skipped[0], "test.pov:3:3: lathe");
    EXPECT_HAS(Joined(r.warnings), "test.pov:3:3: warning: lathe");
}

// ---- triangle meshes -------------------------------------------------------------------------

TEST(PovImport, MeshSharesVerticesAndKeepsSmoothNormals) {
    PovImportResult r = Import(R"(
mesh {
  triangle { <0,0,0>, <1,0,0>, <0,1,0> }
  triangle { <1,0,0> <1,1,0> <0,1,0> texture { pigment { rgb 1 } } }
  triangle { <0,0,0>, <0,0,0>, <0,1,0> }
  inside_vector z
}
smooth_triangle { <0,0,1>, <0,0,-2>, <1,0,1>, <0,0,-1>, <0,1,1>, <0,1,-1> }
triangle { <0,0,2>, <1,0,2>, <0,1,2> translate x }
)");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    const MeshData &flat = *ShapeAs<MeshDesc>(r.scene.objects[0]).data;
    EXPECT_EQ(flat.triangles.size(), 2u);  // the degenerate one is left out, as in POV-Ray
    EXPECT_EQ(flat.vertices.size(), 4u);   // shared corners are one vertex
    EXPECT_TRUE(flat.normals.empty());
    const std::array<int, 3> second = flat.triangles[1];
    EXPECT_EQ(flat.vertices[second[0]].x, 1);
    EXPECT_EQ(flat.vertices[second[1]].y, 1);
    EXPECT_HAS(Joined(r.warnings), "degenerate triangle");
    EXPECT_HAS(Joined(r.warnings), "a texture per mesh triangle");
    const MeshData &smooth = *ShapeAs<MeshDesc>(r.scene.objects[1]).data;
    ASSERT_EQ(smooth.normals.size(), 3u);
    EXPECT_DOUBLE_EQ(smooth.normals[0].z, -1);  // normalised
    EXPECT_NEAR(Length(smooth.normals[2]), 1, 1e-15);
    EXPECT_EQ(r.scene.objects[2].transform.ops.size(), 1u);
}

TEST(PovImport, Mesh2IndicesNormalsAndTextureIndices) {
    PovImportResult r = Import(R"(
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  normal_vectors { 2, <0,0,-1>, <0,3,-3> }
  texture_list { 2, texture { pigment { rgb x } } texture { pigment { rgb y } } }
  face_indices { 2, <0,1,2>, 0, <0,2,3>, 1 }
  normal_indices { 2, <0,0,0>, <1,1,1> }
}
)");
    const MeshData &m = *ShapeAs<MeshDesc>(r.scene.objects[0]).data;
    ASSERT_EQ(m.triangles.size(), 2u);
    ASSERT_EQ(m.normals.size(), m.vertices.size());
    // Corners with different normals are different vertices: the two faces share none.
    EXPECT_EQ(m.vertices.size(), 6u);
    for (const Normal3 &n : m.normals) {
        EXPECT_LT(n.z, 0);
        EXPECT_NEAR(Length(n), 1, 1e-15);
    }
    EXPECT_HAS(Joined(r.warnings), "texture_list");
}

// uv_vectors: through uv_indices or the face indices, and a mesh triangle's own; uv_mapping
// before or after the pattern, which the object's transforms do not move; uv_mapping on a
// shape without coordinates is listed.
TEST(PovImport, MeshTextureCoordinatesAndUvMapping) {
    PovImportResult r = Import(R"(
mesh2 {
  vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }
  uv_vectors { 3, <0.5,0>, <1,0.25>, <0,1> }
  face_indices { 2, <0,1,2>, <0,2,3> }
  uv_indices { 2, <2,1,0>, <0,0,1> }
  pigment { uv_mapping checker rgb 1, rgb 0 scale 0.25 }
  translate <4, 0, 0>
}
mesh2 {
  vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }
  uv_vectors { 3, <0,0>, <1,0>, <0,1> }
  face_indices { 1, <2,1,0> }
  pigment { checker rgb 1, rgb 0 uv_mapping }
}
mesh {
  triangle { <0,0,0>, <1,0,0>, <0,1,0> uv_vectors <0.1,0.2>, <0.3,0.4>, <0.5,0.6> }
  triangle { <0,0,1>, <1,0,1>, <0,1,1> }
}
sphere { 0, 1 pigment { uv_mapping checker rgb 1, rgb 0 } }
)");
    ASSERT_EQ(r.scene.objects.size(), 4u);
    const MeshData &a = *ShapeAs<MeshDesc>(r.scene.objects[0]).data;
    ASSERT_EQ(a.uvs.size(), 2u);
    EXPECT_EQ(a.uvs[0], (std::array<float, 6>{0, 1, 1, 0.25f, 0.5f, 0}));
    EXPECT_EQ(a.uvs[1], (std::array<float, 6>{0.5f, 0, 0.5f, 0, 1, 0.25f}));
    const Material &ma = *r.scene.objects[0].material;
    ASSERT_TRUE(ma.pigment && ma.pigment->uvMapping);
    // The pigment's own scale, not the object's translate.
    EXPECT_TRUE(ma.pigment->objectFromPattern == Transform::Scale({0.25, 0.25, 0.25}));
    const MeshData &b = *ShapeAs<MeshDesc>(r.scene.objects[1]).data;
    EXPECT_EQ(b.uvs.at(0), (std::array<float, 6>{0, 1, 1, 0, 0, 0}));
    EXPECT_TRUE(r.scene.objects[1].material->pigment->uvMapping);
    const MeshData &c = *ShapeAs<MeshDesc>(r.scene.objects[2]).data;
    ASSERT_EQ(c.uvs.size(), 2u);  // the second triangle has none: (0, 0)
    EXPECT_EQ(c.uvs[0], (std::array<float, 6>{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}));
    EXPECT_EQ(c.uvs[1], (std::array<float, 6>{}));
    // A sphere has POV-Ray's own coordinates (TextureCoordinates.*); a mesh without uv_vectors
    // is listed.
    EXPECT_TRUE(r.approximations.empty()) << Joined(r.approximations);
    EXPECT_HAS(
        Joined(
            Import("mesh { triangle { 0, x, y } pigment { uv_mapping checker } }").approximations),
        "test.pov:1:1: uv_mapping on a mesh without uv_vectors");
    EXPECT_HAS(ErrorOf("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                       "  uv_vectors { 1, <0,0> } face_indices { 1, <0,1,2> } }\n"),
               "test.pov:2:45: error: uv index 1 is not one of the 1 entries");
    EXPECT_HAS(ErrorOf("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                       "  uv_vectors { 1, <0,0> } face_indices { 1, <0,1,2> }\n"
                       "  uv_indices { 2, <0,0,0>, <0,0,0> } }\n"),
               "uv_indices has 2 entries for 1 faces");
    // uv_mapping on the object (before its texture, POV-Ray's rule) and on a texture.
    PovImportResult o = Import(R"(
#declare T = mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }
                     uv_vectors { 3, <0,0>, <1,0>, <0,1> } face_indices { 1, <0,1,2> } }
object { T uv_mapping texture { pigment { checker rgb 1, rgb 0 } } translate x }
object { T texture { uv_mapping pigment { checker rgb 1, rgb 0 } } rotate 30*z }
)");
    ASSERT_EQ(o.scene.objects.size(), 2u);
    for (const ObjectDesc &obj : o.scene.objects) {
        ASSERT_TRUE(obj.material && obj.material->pigment);
        EXPECT_TRUE(obj.material->pigment->uvMapping);
        EXPECT_TRUE(obj.material->pigment->objectFromPattern.IsIdentity());
    }
    EXPECT_HAS(ErrorOf("sphere { 0, 1 pigment { rgb 1 } uv_mapping }\n"),
               "test.pov:1:33: error: uv_mapping must be specified before texture");
}

TEST(PovImport, MeshErrorsAreLocated) {
    EXPECT_HAS(ErrorOf("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                       "  face_indices { 1, <0,1,7> } }\n"),
               "test.pov:2:21: error: vertex index 7 is not one of the 3 entries");
    EXPECT_HAS(ErrorOf("mesh2 { vertex_vectors { 2, <0,0,0>, <1,0,0>, <0,1,0> } }\n"),
               "closing vertex_vectors");
    EXPECT_HAS(ErrorOf("mesh { triangle { <0,0,0>, <0,0,0>, <1,1,1> } }\n"),
               "has no (non-degenerate) triangles");
    EXPECT_HAS(ErrorOf("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
                       "  normal_vectors { 2, y, y } face_indices { 1, <0,1,2> } }\n"),
               "2 normals for 3 vertices and no normal_indices");
}

TEST(PovImport, Errors) {
    EXPECT_HAS(ErrorOf("sphere { 0, 1\n\n"), "test.pov:1:");
    const std::string unknown = ErrorOf("sphere { 0, 1 }\n#declare A = 2 + Nope;\n");
    EXPECT_HAS(unknown, "test.pov:2:18: error:");
    EXPECT_HAS(unknown, "Nope");
    EXPECT_HAS(ErrorOf("sphere { 0, 1 }\nbogus_word\n"), "test.pov:2:1: error:");
    EXPECT_HAS(ErrorOf("sphere { 0 1 frobnicate }\n"), "test.pov:1:");
}

TEST(PovImport, ErrorInMacroInIncludeShowsTheChain) {
    povtest::TempDir dir("chain");
    dir.Write("m.inc", "#macro Bad(A)\n  sphere { 0, A + Undefined_Id }\n#end\n");
    const std::string main = dir.Write("main.pov", "#include \"m.inc\"\n\n  Bad(1)\n");
    try {
        LoadPovScene(main);
        FAIL() << "expected an error";
    } catch (const SceneError &e) {
        const std::string w = e.what();
        EXPECT_HAS(w, (dir.path / "m.inc").string() + ":2:");
        EXPECT_HAS(w, "Undefined_Id");
        EXPECT_HAS(w, "\n  in macro Bad called at " + main + ":3:3");
    }
}

}  // namespace
}  // namespace zs

namespace zs {
namespace {

TEST(PovImport, InexpressibleIsosurfaceIsUnsupported) {
    const std::string text = R"(#include "functions.inc"
sphere { 0, 1 }
isosurface { function { x*x + y*y + z*z - 1 + f_noise3d(x, y, z) } }
)";
    const std::string e = povtest::ErrorOf(text);
    EXPECT_NE(e.find("test.pov:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("--skip-unsupported leaves this isosurface out"), std::string::npos) << e;
    PovImportOptions opt;
    opt.skipUnsupported = true;
    PovImportResult r = povtest::Import(text, opt);
    ASSERT_EQ(r.scene.objects.size(), 1u);
    ASSERT_EQ(r.skipped.size(), 1u);
    EXPECT_NE(r.skipped[0].find("test.pov:3:1: isosurface (f_noise3d"), std::string::npos)
        << r.skipped[0];
}

}  // namespace

TEST(PovImport, FullFinishAsPovRayReadsIt) {
    PovImportResult r = Import(R"(
sphere { 0, 1 finish { ambient rgb <0.1, 0.2, 0.3> emission 0.5 diffuse albedo 0.8, 0.2
                       brilliance 3 phong albedo 0.5 phong_size 9 specular albedo 1 roughness 0.5
                       metallic
                       reflection { 0.1, <0.5, 0.6, 0.7> falloff 2 exponent 4 metallic 0.5 }
                       irid { 0.3 thickness 0.4 turbulence <0.2, 0, 0> } conserve_energy } }
sphere { 0, 1 finish { reflection { 0.6 fresnel } metallic 0.25 reflection_exponent 2 } }
sphere { 0, 1 finish { caustics 0.9 } }
)");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    const Material &m = *r.scene.objects[0].material;
    EXPECT_EQ(m.ambient, (RGB{0.1, 0.2, 0.3}));
    EXPECT_EQ(m.emission, (RGB{0.5, 0.5, 0.5}));
    // albedo: diffuse and its backside value × (brilliance + 1) / 2, phong × (phong_size + 1) / 2,
    // specular × (e + 2) / (4 (2 - 2^(-e/2))) for e = 1 / roughness.
    EXPECT_DOUBLE_EQ(m.diffuse, 0.8 * 2);
    EXPECT_DOUBLE_EQ(m.diffuseBack, 0.2 * 2);
    EXPECT_DOUBLE_EQ(m.phong, 0.5 * 5);
    EXPECT_DOUBLE_EQ(m.specular, 4.0 / (4 * (2 - std::pow(2.0, -1.0))));
    EXPECT_EQ(m.metallic, 1);
    EXPECT_EQ(m.reflectionMin, (RGB{0.1, 0.1, 0.1}));
    EXPECT_EQ(m.reflectionMax, (RGB{0.5, 0.6, 0.7}));
    EXPECT_EQ(m.reflectionFalloff, 2);
    EXPECT_EQ(m.reflectionExponent, 4);
    EXPECT_EQ(m.reflectionMetallic, 0.5);
    EXPECT_FALSE(m.fresnel);
    EXPECT_EQ(m.irid, 0.3);
    EXPECT_EQ(m.iridThickness, 0.4);
    EXPECT_EQ(m.iridTurbulence, 0.2);
    EXPECT_TRUE(m.conserveEnergy);
    // With one colour, fresnel blends from none to it.
    const Material &f = *r.scene.objects[1].material;
    EXPECT_TRUE(f.fresnel);
    EXPECT_EQ(f.reflectionMin, (RGB{0, 0, 0}));
    EXPECT_EQ(f.reflectionMax, (RGB{0.6, 0.6, 0.6}));
    EXPECT_EQ(f.metallic, 0.25);
    EXPECT_EQ(f.reflectionExponent, 2);
    // The old finish { caustics } is the interior's without its factor of 45.
    EXPECT_DOUBLE_EQ(r.scene.objects[2].material->caustics, 0.9 / 45);
    EXPECT_TRUE(r.approximations.empty());
    EXPECT_NE(ErrorOf("sphere { 0, 1 finish { reflection { 1 exponent 0 } } }")
                  .find("test.pov:1:39: error: reflection exponent must be a non-zero number"),
              std::string::npos);
}

TEST(PovImport, InteriorTexture) {
    PovImportResult r = Import(R"(
sphere { 0, 1 pigment { rgb 1 } interior_texture { pigment { rgb <0, 0, 1> } finish { phong 1 } } }
union { sphere { 0, 1 pigment { rgb <1, 0, 0> } } sphere { 1, 1 }
        interior_texture { pigment { rgb <0, 1, 0> } } }
)");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    const Material &a = *r.scene.objects[0].material;
    ASSERT_TRUE(a.inside);
    EXPECT_EQ(a.inside->color, (RGB{0, 0, 1}));
    EXPECT_EQ(a.inside->phong, 1);
    // The textured child takes its parent's interior_texture; the other shares the parent's.
    const ObjectDesc &u = r.scene.objects[1];
    ASSERT_TRUE(u.material && u.material->inside);
    EXPECT_EQ(u.material->inside->color, (RGB{0, 1, 0}));
    const auto &kids = std::get<CsgDesc>(u.shape).children;
    ASSERT_TRUE(kids[0].material && kids[0].material->inside);
    EXPECT_EQ(kids[0].material->inside->color, (RGB{0, 1, 0}));
    EXPECT_FALSE(kids[1].material);
    EXPECT_TRUE(r.approximations.empty());
}

// Patterned textures: a discrete pattern's list, tiles (whose first texture is the checker's
// second cell), a texture_map with its values and an average (a weight left out is 1); the
// textures' patterns sit in the map's pattern space (their transforms composed with its).
TEST(PovImport, PatternedTextures) {
    PovImportResult r = Import(R"(
#declare A = texture { pigment { rgb <1, 0, 0> } }
sphere { 0, 1 texture { checker texture { A } texture { pigment { rgb <0, 0, 1> } } scale 2 } }
sphere { 0, 1 texture { tiles { texture { A } tile2 texture { pigment { rgb 1 } } } } }
sphere { 0, 1 texture { gradient y texture_map { [0.2 A] [0.8 pigment { bozo scale 0.5 }] }
                        scale 3 } translate x }
sphere { 0, 1 texture { average texture_map { [A] [3 pigment { rgb 0 }] } } }
)");
    ASSERT_EQ(r.scene.objects.size(), 4u);
    EXPECT_TRUE(r.approximations.empty());
    auto map = [&](size_t i) -> const TextureMapDesc & {
        const Material &m = *r.scene.objects[i].material;
        EXPECT_TRUE(m.textureMap);
        return *m.textureMap;
    };
    const TextureMapDesc &checker = map(0);
    EXPECT_EQ(checker.pattern.kind, PatternDesc::Kind::Checker);
    ASSERT_EQ(checker.textures.size(), 2u);
    EXPECT_EQ(checker.textures[0].color, (RGB{1, 0, 0}));
    EXPECT_EQ(checker.textures[1].color, (RGB{0, 0, 1}));
    EXPECT_EQ(checker.objectFromPattern.ApplyPoint({1, 1, 1}), (Point3{2, 2, 2}));
    const TextureMapDesc &tiles = map(1);
    EXPECT_EQ(tiles.textures[0].color, (RGB{1, 1, 1}));  // tile2
    EXPECT_EQ(tiles.textures[1].color, (RGB{1, 0, 0}));
    const TextureMapDesc &grad = map(2);
    EXPECT_EQ(grad.pattern.kind, PatternDesc::Kind::Gradient);
    EXPECT_EQ(grad.values, (std::vector<double>{0.2, 0.8}));
    // The object's translate moves the object, whose space the patterns are fixed in.
    EXPECT_EQ(grad.objectFromPattern.ApplyPoint({1, 1, 1}), (Point3{3, 3, 3}));
    ASSERT_TRUE(grad.textures[1].pigment);
    // bozo's scale 0.5, then the map's scale 3.
    const Point3 q = grad.textures[1].pigment->objectFromPattern.ApplyPoint({1, 1, 1});
    EXPECT_NEAR(q.x, 1.5, 1e-12);
    EXPECT_NEAR(q.y, 1.5, 1e-12);
    const TextureMapDesc &avg = map(3);
    EXPECT_TRUE(avg.average);
    EXPECT_EQ(avg.values, (std::vector<double>{1, 3}));
    // A patterned texture written after the object's transforms is not moved by them
    // (wineglass.pov's chess board), nor are its textures' patterns.
    PovImportResult after = Import(R"(
box { 0, 1 scale 10 texture { tiles { texture { pigment { bozo scale 0.5 } } tile2
                                      texture { pigment { rgb 1 } } } scale 2 } }
)");
    const TextureMapDesc &moved = *after.scene.objects.at(0).material->textureMap;
    const Point3 m = moved.objectFromPattern.ApplyPoint({1, 1, 1});
    EXPECT_NEAR(m.x, 0.2, 1e-12);  // scale 2 in the scene = 0.2 in the object's space
    EXPECT_NEAR(m.z, 0.2, 1e-12);
    const Point3 b = moved.textures.at(1).pigment->objectFromPattern.ApplyPoint({1, 1, 1});
    EXPECT_NEAR(b.x, 0.1, 1e-12);  // bozo's 0.5, then the map's 2, in the object's space
}

// A blob component's texture (POV-Ray's Element_Texture): pigment, finish and normal build on
// the default texture or the one before; the component's transforms after it move its patterns,
// those before it do not; a component without one has none (the blob's is used).
TEST(PovImport, BlobComponentTextures) {
    PovImportResult r = Import(R"(
blob { threshold 0.5
  sphere { <-1, 0, 0>, 1, 1 pigment { checker rgb 1, rgb 0 } translate x }
  sphere { <1, 0, 0>, 1, 1 translate y pigment { checker rgb <0, 0, 1>, rgb 1 }
           finish { phong 1 } }
  cylinder { <0, 2, 0>, <1, 2, 0>, 1, 1 }
  pigment { rgb <1, 0, 0> } }
)");
    ASSERT_EQ(r.scene.objects.size(), 1u);
    EXPECT_TRUE(r.approximations.empty()) << Joined(r.approximations);
    EXPECT_EQ(Joined(r.warnings).find("blob"), std::string::npos) << Joined(r.warnings);
    const BlobDesc &b = std::get<BlobDesc>(r.scene.objects[0].shape);
    ASSERT_EQ(b.components.size(), 3u);
    const Material *first = b.components[0].material.get();
    ASSERT_TRUE(first && first->pigment);
    EXPECT_EQ(first->pigment->objectFromPattern.ApplyPoint({0, 0, 0}), (Point3{1, 0, 0}));
    EXPECT_EQ(b.components[0].a, (Point3{0, 0, 0}));  // the sphere moved too
    const Material *second = b.components[1].material.get();
    ASSERT_TRUE(second && second->pigment);
    EXPECT_EQ(second->pigment->objectFromPattern.ApplyPoint({0, 0, 0}), (Point3{0, 0, 0}));
    EXPECT_EQ(second->phong, 1);
    EXPECT_EQ(second->diffuse, 0.6);  // the default texture's, under the finish
    EXPECT_FALSE(b.components[2].material);
    EXPECT_EQ(r.scene.objects[0].material->color, (RGB{1, 0, 0}));
    // A second texture block is a layer over the first.
    PovImportResult layered = Import(R"(
blob { sphere { 0, 1, 2 texture { pigment { rgb 1 } }
                texture { pigment { rgbt <0, 0, 1, 0.5> } } } }
)");
    const Material &m =
        *std::get<BlobDesc>(layered.scene.objects.at(0).shape).components.at(0).material;
    EXPECT_EQ(m.color, (RGB{0, 0, 1}));
    ASSERT_EQ(m.under.size(), 1u);
    EXPECT_EQ(m.under[0].color, (RGB{1, 1, 1}));
}

// A pattern in a pattern's list or in a pigment_map is a pigment of its own, its transforms
// relative to the outer pattern; the entry's colour is its average (for previews).
TEST(PovImport, NestedPigments) {
    PovImportResult r = Import(R"(
sphere { 0, 1 pigment { checker pigment { gradient x scale 2 }, rgb 1 } }
sphere { 0, 1 pigment { bozo pigment_map { [0 rgb 0] [1 checker rgb 1, rgb 0] } scale 3 } }
)");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    EXPECT_TRUE(r.approximations.empty());
    const PigmentDesc &a = *r.scene.objects[0].material->pigment;
    ASSERT_EQ(a.cellPigments.size(), 2u);
    ASSERT_TRUE(a.cellPigments[0]);
    EXPECT_FALSE(a.cellPigments[1]);
    EXPECT_EQ(a.cellPigments[0]->pattern.kind, PatternDesc::Kind::Gradient);
    EXPECT_EQ(a.cellPigments[0]->objectFromPattern.ApplyPoint({1, 0, 0}), (Point3{2, 0, 0}));
    EXPECT_EQ(a.colors[1].rgb, (RGB{1, 1, 1}));
    const PigmentDesc &b = *r.scene.objects[1].material->pigment;
    ASSERT_EQ(b.colorMap.size(), 2u);
    EXPECT_FALSE(b.colorMap[0].pigment);
    ASSERT_TRUE(b.colorMap[1].pigment);
    EXPECT_EQ(b.colorMap[1].pigment->pattern.kind, PatternDesc::Kind::Checker);
    EXPECT_EQ(b.colorMap[1].color.rgb, (RGB{0.5, 0.5, 0.5}));
    // The outer scale is the outer pattern's; the inner checker has none of its own.
    EXPECT_TRUE(b.colorMap[1].pigment->objectFromPattern.IsIdentity());
    EXPECT_EQ(b.objectFromPattern.ApplyPoint({1, 1, 1}), (Point3{3, 3, 3}));
}

// Crackle's modifiers, the scene's number_of_waves for ripples and waves (also as normals),
// pigment_pattern's pigment in the pattern's space, and patterns on a cylinder staying where
// they are in the scene (the cylinder is built in its axis frame).
TEST(PovImport, CellularWaveAndPigmentPatterns) {
    PovImportResult r = Import(R"(
sphere { 0, 1 pigment { crackle form <1, 0, 0> metric 1 offset 0.2 solid } }
sphere { 0, 1 pigment { waves } normal { ripples 0.3 } }
sphere { 0, 1 pigment { pigment_pattern { cells scale 2 } scale 3 } }
cylinder { <-1, 0, 0>, <1, 0, 0>, 0.5 pigment { gradient y scale 0.5 } }
global_settings { number_of_waves 4 }
)");
    ASSERT_EQ(r.scene.objects.size(), 4u);
    EXPECT_TRUE(r.approximations.empty()) << r.approximations.front();
    const PatternDesc &c = r.scene.objects[0].material->pigment->pattern;
    EXPECT_EQ(c.kind, PatternDesc::Kind::Crackle);
    EXPECT_EQ(c.crackleForm, (Vec3{1, 0, 0}));
    EXPECT_EQ(c.crackleMetric, 1);
    EXPECT_EQ(c.crackleOffset, 0.2);
    EXPECT_TRUE(c.crackleSolid);
    EXPECT_EQ(r.scene.objects[1].material->pigment->pattern.waves, 4);
    ASSERT_TRUE(r.scene.objects[1].material->normal);
    EXPECT_EQ(r.scene.objects[1].material->normal->pattern.kind, PatternDesc::Kind::Ripples);
    EXPECT_EQ(r.scene.objects[1].material->normal->pattern.waves, 4);
    const PigmentDesc &pp = *r.scene.objects[2].material->pigment;
    ASSERT_TRUE(pp.pattern.pigment);
    EXPECT_EQ(pp.pattern.pigment->pattern.kind, PatternDesc::Kind::Cells);
    EXPECT_EQ(pp.pattern.pigment->objectFromPattern.ApplyPoint({1, 1, 1}), (Point3{2, 2, 2}));
    EXPECT_EQ(pp.objectFromPattern.ApplyPoint({1, 1, 1}), (Point3{3, 3, 3}));
    // The cylinder's gradient: pattern space through the object's transform is the scene's.
    const ObjectDesc &cyl = r.scene.objects[3];
    const Transform sceneFromPattern =
        cyl.transform.Compose() * cyl.material->pigment->objectFromPattern;
    const Point3 q = sceneFromPattern.ApplyPoint({0.3, 0.7, -0.2});
    EXPECT_NEAR(q.x, 0.15, 1e-12);
    EXPECT_NEAR(q.y, 0.35, 1e-12);
    EXPECT_NEAR(q.z, -0.1, 1e-12);
    EXPECT_NE(ErrorOf("sphere { 0, 1 pigment { crackle metric 0 } }")
                  .find("test.pov:1:33: error: crackle's metric must be > 0"),
              std::string::npos);
    EXPECT_NE(ErrorOf("global_settings { number_of_waves 5000 }")
                  .find("test.pov:1:35: error: number_of_waves above 1000 is not supported"),
              std::string::npos);
}

// image_map: the file found beside the scene (or in -L folders and POV-Ray's library), read
// and decoded (an 8-bit grey PNG: sRGB for a 3.7 scene, as stored where gamma handling is off),
// its modifiers read; a missing file and bad values are errors at their place; an image made of
// a function is drawn in its average and listed.
TEST(PovImport, ImageMaps) {
    povtest::TempDir dir("imagemap");
    StoredImage grey;
    grey.width = 2, grey.height = 1, grey.channels = 1;
    grey.sampleType = "uint8", grey.sampleBytes = 1;
    grey.bytes = {0, 188};
    grey.colorSpace = "sRGB";  // an sRGB chunk
    ASSERT_EQ(WriteStoredPng((dir.path / "g.png").string(), grey), "");
    PovImportOptions opt;
    opt.includePaths = {dir.path.string()};
    const std::string body =
        "sphere { 0, 1 pigment { image_map { png \"g.png\" map_type 1 once interpolate 2 "
        "filter all 0.25 transmit all 0.5 repeat <2, 3> offset <0.1, 0.2> } } }\n";
    PovImportResult r = Import("#version 3.7;\n" + body, opt);
    const PatternDesc &p = r.scene.objects.at(0).material->pigment->pattern;
    ASSERT_EQ(p.kind, PatternDesc::Kind::ImageMap);
    ASSERT_TRUE(p.image && p.image->pixels);
    const ImageMapDesc &im = *p.image;
    EXPECT_EQ(im.file, "g.png");
    EXPECT_EQ(im.mapType, 1);
    EXPECT_TRUE(im.once);
    EXPECT_EQ(im.interpolate, 2);
    EXPECT_EQ(im.filterAll, 0.25);
    EXPECT_EQ(im.transmitAll, 0.5);
    EXPECT_EQ(im.repeatU, 2);
    EXPECT_EQ(im.offsetV, 0.2);
    ASSERT_EQ(im.pixels->width, 2);
    EXPECT_NEAR(im.pixels->rgbft[5], std::pow((188 / 255.0 + 0.055) / 1.055, 2.4), 1e-7);
    // A file named twice is read once.
    PovImportResult twice = Import("#version 3.7;\n" + body + body, opt);
    EXPECT_EQ(twice.scene.objects.at(0).material->pigment->pattern.image->pixels,
              twice.scene.objects.at(1).material->pigment->pattern.image->pixels);
    // A scene older than 3.7 without assumed_gamma: the values as stored.
    PovImportResult old = Import(body, opt);
    EXPECT_NEAR(old.scene.objects.at(0).material->pigment->pattern.image->pixels->rgbft[5],
                188 / 255.0, 1e-7);
    // gamma 2.2 named: a power law.
    PovImportResult named = Import(
        "#version 3.7;\nsphere { 0, 1 pigment { image_map { png \"g.png\" gamma 2.2 } } }", opt);
    EXPECT_NEAR(named.scene.objects.at(0).material->pigment->pattern.image->pixels->rgbft[5],
                std::pow(188 / 255.0, 2.2), 1e-7);
    EXPECT_NE(ErrorOf("sphere { 0, 1 pigment { image_map { png \"missing.png\" } } }", opt)
                  .find("test.pov:1:41: error: cannot find image file 'missing.png'"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 pigment { image_map { png \"g.png\" map_type 3 } } }", opt)
                  .find("test.pov:1:49: error: map_type 3 is not one of POV-Ray's"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 pigment { image_map { png \"g.png\" interpolate 1 } } }", opt)
                  .find("test.pov:1:49: error: interpolate 1 is not one of POV-Ray's"),
              std::string::npos);
    PovImportOptions small = opt;
    small.limits.imagePixels = 1;  // the 2 x 1 image is refused before its pixels are read
    EXPECT_NE(ErrorOf("sphere { 0, 1 pigment { image_map { png \"g.png\" } } }", small)
                  .find("cannot read image 'g.png': 2 x 1 pixels, more than the image_pixels "
                        "limit (1)"),
              std::string::npos);
    dir.Write("bad.png", "not a png");
    EXPECT_NE(ErrorOf("sphere { 0, 1 pigment { image_map { png \"bad.png\" } } }", opt)
                  .find("test.pov:1:41: error: cannot read image 'bad.png'"),
              std::string::npos);
    // A bump map: the values as stored (no gamma decoding), its bump_size; a named gamma
    // decodes to linear.
    PovImportResult bump = Import(
        "#version 3.7;\nsphere { 0, 1 normal { bump_map { png \"g.png\" bump_size 3 } } }", opt);
    const NormalDesc &bn = *bump.scene.objects.at(0).material->normal;
    ASSERT_TRUE(bn.pattern.image && bn.pattern.image->bump);
    EXPECT_EQ(bn.amount, 3);
    EXPECT_NEAR(bn.pattern.image->pixels->rgbft[5], 188 / 255.0, 1e-7);
    PovImportResult bump22 = Import(
        "#version 3.7;\nsphere { 0, 1 normal { bump_map { png \"g.png\" gamma 2.2 } 2 } }", opt);
    const NormalDesc &bn22 = *bump22.scene.objects.at(0).material->normal;
    EXPECT_EQ(bn22.amount, 2);
    EXPECT_NEAR(bn22.pattern.image->pixels->rgbft[5], std::pow(188 / 255.0, 2.2), 1e-7);
    EXPECT_NE(ErrorOf("sphere { 0, 1 normal { bump_map { png \"g.png\" filter all 1 } } }", opt)
                  .find("unexpected 'filter' in bump_map"),
              std::string::npos);
    PovImportResult fn =
        Import("sphere { 0, 1 pigment { image_map { function 8, 8 { x } } } }", opt);
    ASSERT_EQ(fn.approximations.size(), 1u);
    EXPECT_NE(fn.approximations[0].find("pattern pigment 'image_map' drawn in its average"),
              std::string::npos);
}

// Function patterns: the body translated with the pattern and pigment functions it calls, each
// once (two #local functions of one name from two macro calls stay two); a function a macro's
// function names is the one it meant there (math.inc's fn_Gradient); a function's name alone is
// a value; pattern functions in an isosurface and an average without a map are errors at their
// place; a body zeroset cannot evaluate is listed. (Values: PovPattern tests.)
TEST(PovImport, FunctionPatterns) {
    PovImportResult r = Import(R"(
#version 3.7;
#declare W = function { pattern { wood scale 0.5 } }
#declare P = function { pigment { checker rgb 1, rgb 0 } }
#macro Local(S) #local L = function { pattern { bozo scale S } } function { L(x, y, z) } #end
#declare F1 = Local(1)
#declare F2 = Local(2)
#macro Doubled(Fn) function { Fn(x, y, z) * 2 } #end
#declare D = Doubled(W)
#declare Same = W;
sphere { 0, 1 pigment { function { W(x, y, z) + W(y, x, z) + P(x, y, z).gray + P(x, y, z).x } } }
sphere { 0, 1 pigment { function { F1(x, y, z) + F2(x, y, z) + D(x, y, z) + Same(x, y, z) } } }
)");
    ASSERT_TRUE(r.approximations.empty()) << r.approximations.front();
    const PatternDesc &a = r.scene.objects.at(0).material->pigment->pattern;
    ASSERT_EQ(a.kind, PatternDesc::Kind::Function);
    ASSERT_TRUE(a.function);
    ASSERT_EQ(a.function->functions.size(), 2u);
    EXPECT_EQ(a.function->functions[0].name, "W");
    EXPECT_FALSE(a.function->functions[0].pigment);
    EXPECT_EQ(a.function->functions[1].name, "P");
    EXPECT_TRUE(a.function->functions[1].pigment);
    EXPECT_EQ(a.function->expression, "W(x, y, z) + W(y, x, z) + P.gray(x, y, z) + P.red(x, y, z)");
    const FunctionPatternDesc &b = *r.scene.objects.at(1).material->pigment->pattern.function;
    // L, L again (another function), W by the name the macro called it (Same is W too).
    ASSERT_EQ(b.functions.size(), 3u);
    EXPECT_EQ(b.functions[0].name, "L");
    EXPECT_EQ(b.functions[1].name, "L_2");
    EXPECT_EQ(b.functions[2].name, "Fn");
    EXPECT_EQ(*b.functions[2].source, *a.function->functions[0].source);
    EXPECT_NE(b.functions[0].source, b.functions[1].source);
    EXPECT_NE(ErrorOf("#declare W = function { pattern { bozo } }\n"
                      "isosurface { function { W(x, y, z) - 0.5 } }")
                  .find("test.pov:2:25: error: 'W' is a pattern function: zeroset models those in "
                        "pigments"),
              std::string::npos);
    // A body zeroset cannot evaluate is drawn at its map's middle and listed, with why.
    auto listed = [](const std::string &text) {
        PovImportResult bad = Import(text);
        return bad.approximations.empty() ? std::string() : bad.approximations[0];
    };
    EXPECT_NE(listed("#declare P = function { pigment { bozo } }\n"
                     "sphere { 0, 1 pigment { function { P(x, y, z) } } }")
                  .find("test.pov:2:36: function pattern drawn at its map's middle value ('P' is "
                        "a pigment function: it needs a member"),
              std::string::npos);
    EXPECT_NE(listed("#declare P = function { pigment { bozo } }\n"
                     "sphere { 0, 1 pigment { function { P(x, y, z).q } } }")
                  .find("unknown member .q of pigment function 'P'"),
              std::string::npos);
    EXPECT_NE(listed("#include \"functions.inc\"\n"
                     "sphere { 0, 1 pigment { function { f_ridged_mf(x, y, z, 0.1, 3, 8, 0.7, "
                     "0.8, 2) } } }")
                  .find("f_ridged_mf: noise/pattern functions are not modelled"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 pigment { average } }")
                  .find("test.pov:1:25: error: an average pigment needs a pigment_map"),
              std::string::npos);
}

// Normal maps: entries with their values and normals (in the outer pattern's space), a normal
// per cell of a discrete pattern, an average's weights (1 where left out); a normal_map on a
// discrete pattern and an average without one are errors at their place. (Images:
// CompareAppearance.NormalMapsCellsAndAverages.)
TEST(PovImport, NormalMaps) {
    PovImportResult r = Import(R"(
#version 3.7;
sphere { 0, 1 normal { gradient y normal_map { [0.2 bumps 0.5 scale 0.1] [0.8 dents 1] } } }
sphere { 0, 1 normal { checker normal { bumps 0.3 }, normal { ripples 0.4 translate x } } }
sphere { 0, 1 normal { average normal_map { [2 bumps 1] [waves 0.5] } } }
)");
    ASSERT_TRUE(r.approximations.empty()) << r.approximations.front();
    const NormalDesc &map = *r.scene.objects.at(0).material->normal;
    ASSERT_EQ(map.normalMap.size(), 2u);
    EXPECT_EQ(map.normalMap[0].value, 0.2);
    ASSERT_TRUE(map.normalMap[0].normal);
    EXPECT_EQ(map.normalMap[0].normal->form, NormalDesc::Form::Bumps);
    EXPECT_EQ(map.normalMap[0].normal->objectFromPattern.ApplyPoint({1, 1, 1}),
              (Point3{0.1, 0.1, 0.1}));
    EXPECT_EQ(map.normalMap[1].normal->form, NormalDesc::Form::Dents);
    const NormalDesc &cells = *r.scene.objects.at(1).material->normal;
    EXPECT_EQ(cells.pattern.kind, PatternDesc::Kind::Checker);
    ASSERT_EQ(cells.normalMap.size(), 2u);
    EXPECT_EQ(cells.normalMap[1].value, 1);
    EXPECT_EQ(cells.normalMap[1].normal->pattern.kind, PatternDesc::Kind::Ripples);
    const NormalDesc &avg = *r.scene.objects.at(2).material->normal;
    EXPECT_EQ(avg.pattern.kind, PatternDesc::Kind::Average);
    ASSERT_EQ(avg.normalMap.size(), 2u);
    EXPECT_EQ(avg.normalMap[0].value, 2);
    EXPECT_EQ(avg.normalMap[1].value, 1);
    EXPECT_NE(ErrorOf("sphere { 0, 1 normal { checker normal_map { [0 bumps 1] } } }")
                  .find("test.pov:1:32: error: a normal_map on checker"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 normal { average } }")
                  .find("test.pov:1:15: error: an average normal needs a normal_map"),
              std::string::npos);
}

// Rainbows: read with POV-Ray's rules (a falloff angle from the arc angle when only that is
// given; a jitter listed), and its checks as errors at the rainbow.
TEST(PovImport, Rainbows) {
    PovImportResult r = Import(
        "#version 3.7;\nrainbow { angle 42 width 5 direction z "
        "arc_angle 100 jitter 0.1 color_map { [0 rgbt 1] [1 rgbt 0.5] } }" +
        std::string(povtest::kOneObject));
    ASSERT_EQ(r.scene.rainbows.size(), 1u);
    const RainbowDesc &rb = r.scene.rainbows[0];
    EXPECT_EQ(rb.angle, 42);
    EXPECT_EQ(rb.arcAngle, 100);
    EXPECT_EQ(rb.falloffAngle, 100);
    EXPECT_EQ(rb.colorMap.size(), 2u);
    ASSERT_EQ(r.approximations.size(), 1u);
    EXPECT_NE(r.approximations[0].find("rainbow jitter"), std::string::npos);
    EXPECT_NE(ErrorOf("rainbow { direction y up y color_map { [0 rgb 1] } }")
                  .find("test.pov:1:1: error: rainbow's up and direction vectors are co-linear"),
              std::string::npos);
    EXPECT_NE(ErrorOf("rainbow { direction z arc_angle 30 falloff_angle 60 }")
                  .find("arc angle is smaller than falloff angle"),
              std::string::npos);
    EXPECT_NE(ErrorOf("rainbow { direction z arc_angle 400 }").find("illegal arc angle"),
              std::string::npos);
}

// Colours as POV-Ray 3.7 reads them (each value measured with its function { pigment { } }):
// component keywords after any colour, an rgb vector's 4th and 5th numbers as filter and
// transmit, a pigment identifier followed by a colour replacing its colour from black; a
// declared finish changing the finish only; a plane's normal made a unit vector with the
// distance kept; an interior's dispersion listed only where an object uses it; a declared
// sky_sphere.
TEST(PovImport, ColoursFinishesPlanesAndSkiesAsPovRayReadsThem) {
    PovImportResult r = Import(R"(
#version 3.7;
#declare Steel = rgb <0.1373, 0.4196, 0.5569>;
#declare C1 = color Steel filter 0.6;
#declare Q = pigment { rgb <1, 0, 0> }
#declare F = finish { specular 1 }
#declare Unused = interior { ior 1.5 dispersion 1.02 }
#declare Used = interior { ior 1.3 dispersion 1.1 }
#declare Sky = sky_sphere { pigment { rgb <0.2, 0.3, 0.9> } }
sphere { 0, 1 pigment { Steel filter 0.6 } }
sphere { 0, 1 pigment { rgb <0.1, 0.2, 0.3, 1> } }
sphere { 0, 1 pigment { rgb <0.1, 0.2, 0.3, 0.4, 0.5> } }
sphere { 0, 1 pigment { C1 red 0.9 } }
sphere { 0, 1 pigment { Q transmit 0.68 filter 0.1 } }
sphere { 0, 1 pigment { rgbf <0.9, 0.1, 0.2, 0.8> } finish { F } }
plane { <0, 2, 0>, 1 }
sphere { 0, 1 interior { Used } }
sky_sphere { Sky }
)");
    ASSERT_EQ(r.scene.objects.size(), 8u);
    auto color = [&](size_t i) { return r.scene.objects[i].material->PlainColor(); };
    EXPECT_NEAR(color(0).filter, 0.6, 1e-12);
    EXPECT_NEAR(color(0).rgb.b, 0.5569, 1e-12);
    EXPECT_EQ(color(1).filter, 1);
    EXPECT_EQ(color(2).filter, 0.4);
    EXPECT_EQ(color(2).transmit, 0.5);
    EXPECT_EQ(color(3).rgb.r, 0.9);
    EXPECT_NEAR(color(3).filter, 0.6, 1e-12);
    EXPECT_EQ(color(4).rgb, (RGB{0, 0, 0}));
    EXPECT_EQ(color(4).filter, 0.1);
    EXPECT_EQ(color(4).transmit, 0.68);
    EXPECT_EQ(color(5).filter, 0.8);
    EXPECT_EQ(r.scene.objects[5].material->specular, 1);
    const auto &plane = std::get<PlaneDesc>(r.scene.objects[6].shape);
    EXPECT_EQ(plane.normal, (Vec3{0, 1, 0}));
    EXPECT_EQ(plane.distance, 1);
    ASSERT_EQ(r.approximations.size(), 1u);
    EXPECT_NE(r.approximations[0].find("test.pov:8:36: interior dispersion"), std::string::npos)
        << r.approximations[0];
    ASSERT_TRUE(r.scene.skySphere);
    ASSERT_EQ(r.scene.skySphere->layers.size(), 1u);
    EXPECT_EQ(r.scene.skySphere->layers[0].color.rgb, (RGB{0.2, 0.3, 0.9}));
}

// A declared object's name alone at the top level is the object, as POV-Ray 3.7 reads it.
TEST(PovImport, BareObjectIdentifierIsTheObject) {
    PovImportResult r = Import(
        "#declare S = sphere { <1, 0, 0>, 0.5 pigment { rgb <1, 0, 0> } }\nS\nobject { S }\n");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    EXPECT_EQ(ShapeAs<SphereDesc>(r.scene.objects[0]).radius, 0.5);
    EXPECT_EQ(*r.scene.objects[0].material, *r.scene.objects[1].material);
}

TEST(PovImport, PatternedTextureErrors) {
    EXPECT_NE(ErrorOf("sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } } }")
                  .find("test.pov:1:25: error: checker needs 2 textures, got 1"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 texture { gradient x texture_map { [0.5 pigment { rgb 1 }]\n"
                      "[0.2 pigment { rgb 0 }] } } }")
                  .find("test.pov:2:1: error: texture_map values must not decrease"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 texture { gradient x } }")
                  .find("test.pov:1:25: error: patterned texture 'gradient' needs a texture_map"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 texture { tiles { texture { } tile3 } } }")
                  .find("test.pov:1:45: error: unexpected 'tile3' in tiles"),
              std::string::npos);
    EXPECT_NE(ErrorOf("sphere { 0, 1 texture { bozo texture_map { [0 pigment { rgb 1 }] } "
                      "finish { phong 1 } } }")
                  .find("error: unexpected 'finish' in a patterned texture"),
              std::string::npos);
    // A patterned texture in a layered one is POV-Ray's parse error too, either way round.
    const std::string checker =
        "texture { checker texture { pigment { rgb 1 } } "
        "texture { pigment { rgb 0 } } }";
    EXPECT_HAS(ErrorOf("sphere { 0, 1 " + checker + "\n  texture { pigment { rgbt 0.5 } } }"),
               "test.pov:2:3: error: cannot layer over a patterned texture");
    EXPECT_HAS(ErrorOf("sphere { 0, 1 texture { pigment { rgbt 0.5 } }\n  " + checker + " }"),
               "test.pov:2:3: error: cannot layer a patterned texture over another");
}

TEST(PovImport, LayeredTexturesTopFirst) {
    PovImportResult r = Import(R"(
#declare T = texture { pigment { rgb <1, 0, 0> } } texture { pigment { rgbt <0, 1, 0, 0.5> } }
sphere { 0, 1 texture { T finish { phong 1 } scale 2 } }
sphere { 0, 1 texture { pigment { rgb 1 } } texture { T } }
sphere { 0, 1 material { texture { pigment { rgb 0.5 } }
                         texture { pigment { rgbf <0, 0, 1, 1> } } } }
)");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    // A later texture lies on top: T's green layer first, then its red one.
    const Material &a = *r.scene.objects[0].material;
    EXPECT_EQ(a.color, (RGB{0, 1, 0}));
    EXPECT_EQ(a.transmit, 0.5);
    EXPECT_EQ(a.phong, 1);  // the finish changes the top layer
    ASSERT_EQ(a.under.size(), 1u);
    EXPECT_EQ(a.under[0].color, (RGB{1, 0, 0}));
    EXPECT_EQ(a.under[0].phong, 0);
    const Material &b = *r.scene.objects[1].material;
    ASSERT_EQ(b.under.size(), 2u);
    EXPECT_EQ(b.color, (RGB{0, 1, 0}));
    EXPECT_EQ(b.under[0].color, (RGB{1, 0, 0}));
    EXPECT_EQ(b.under[1].color, (RGB{1, 1, 1}));
    const Material &c = *r.scene.objects[2].material;
    ASSERT_EQ(c.under.size(), 1u);
    EXPECT_EQ(c.color, (RGB{0, 0, 1}));
    EXPECT_EQ(c.under[0].color, (RGB{0.5, 0.5, 0.5}));
    EXPECT_TRUE(r.approximations.empty());
}

}  // namespace zs
