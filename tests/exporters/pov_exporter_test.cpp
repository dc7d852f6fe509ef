// Text-level tests of the POV-Ray exporter: what is written, in which order.
#include "exporters/pov/pov_exporter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace zs {
namespace {

SceneDesc BasicScene() {
    SceneDesc s;
    s.path = "test.yaml";
    s.camera.location = {0, 0, -5};
    s.camera.lookAt = Point3{0, 0, 0};
    s.lights.push_back(LightDesc::PointLight({10, 20, -20}, {1, 1, 1}));
    return s;
}

ObjectDesc Obj(ShapeDesc shape, std::string name = "", int line = 0) {
    ObjectDesc o;
    o.shape = std::move(shape);
    o.name = std::move(name);
    o.loc = {"test.yaml", line, 1};
    return o;
}

// The numbers between the first '<' after `from` and the matching '>'.
std::vector<double> NumbersInVector(const std::string &text, size_t from) {
    size_t a = text.find('<', from), b = text.find('>', a);
    std::string body = text.substr(a + 1, b - a - 1);
    std::vector<double> v;
    std::string cur;
    auto flush = [&] {
        if (!cur.empty()) v.push_back(std::stod(cur));
        cur.clear();
    };
    for (size_t i = 0; i < body.size(); ++i) {
        char c = body[i];
        if (c == '/' && i + 1 < body.size() && body[i + 1] == '/') {  // skip a comment
            flush();
            while (i < body.size() && body[i] != '\n') ++i;
        } else if (c == ',' || c == '\n' || c == ' ') {
            flush();
        } else {
            cur += c;
        }
    }
    flush();
    return v;
}

TEST(PovExporterPoly, IndexMatchesPovRayOrderForQuartic) {
    // POV-Ray's order, descending lexicographic in (i, j, k) (checked against POV-Ray's
    // Poly::Set_Coeff): x⁴, x³y, x³z, x³, x²y², ...
    const int order[35][3] = {{4, 0, 0}, {3, 1, 0}, {3, 0, 1}, {3, 0, 0}, {2, 2, 0}, {2, 1, 1},
                              {2, 1, 0}, {2, 0, 2}, {2, 0, 1}, {2, 0, 0}, {1, 3, 0}, {1, 2, 1},
                              {1, 2, 0}, {1, 1, 2}, {1, 1, 1}, {1, 1, 0}, {1, 0, 3}, {1, 0, 2},
                              {1, 0, 1}, {1, 0, 0}, {0, 4, 0}, {0, 3, 1}, {0, 3, 0}, {0, 2, 2},
                              {0, 2, 1}, {0, 2, 0}, {0, 1, 3}, {0, 1, 2}, {0, 1, 1}, {0, 1, 0},
                              {0, 0, 4}, {0, 0, 3}, {0, 0, 2}, {0, 0, 1}, {0, 0, 0}};
    EXPECT_EQ(PovPolyCoefficientCount(4), 35);
    for (int n = 0; n < 35; ++n)
        EXPECT_EQ(PovPolyIndex(4, order[n][0], order[n][1], order[n][2]), n) << "entry " << n;
}

TEST(PovExporterPoly, IndexIsABijectionForEveryDegree) {
    for (int deg = 2; deg <= 16; ++deg) {
        std::vector<int> seen(size_t(PovPolyCoefficientCount(deg)), 0);
        int prev = -1;
        for (int i = deg; i >= 0; --i)
            for (int j = deg - i; j >= 0; --j)
                for (int k = deg - i - j; k >= 0; --k) {
                    int idx = PovPolyIndex(deg, i, j, k);
                    ASSERT_GE(idx, 0);
                    ASSERT_LT(idx, int(seen.size()));
                    EXPECT_EQ(idx, prev + 1) << "degree " << deg;  // descending = consecutive
                    prev = idx;
                    ++seen[size_t(idx)];
                }
        for (int c : seen) EXPECT_EQ(c, 1);
    }
}

TEST(PovExporterPoly, QuarticTermsLandAtTheirIndices) {
    SceneDesc s = BasicScene();
    PolyDesc p;
    p.degree = 4;
    p.terms = {{2, 1, 1, 2.5}, {0, 3, 0, -3}, {0, 0, 0, 5}, {4, 0, 0, 1}, {1, 0, 3, 0.125}};
    s.objects.push_back(Obj(p, "q", 7));
    const std::string text = ExportPov(s, {});
    size_t at = text.find("quartic {");
    ASSERT_NE(at, std::string::npos) << text;
    std::vector<double> c = NumbersInVector(text, at);
    ASSERT_EQ(c.size(), 35u) << text;
    std::vector<double> want(35, 0.0);
    want[0] = 1;       // x⁴
    want[5] = 2.5;     // x²yz
    want[16] = 0.125;  // xz³
    want[22] = -3;     // y³
    want[34] = 5;      // 1
    for (int n = 0; n < 35; ++n) EXPECT_EQ(c[size_t(n)], want[size_t(n)]) << "index " << n;
    EXPECT_NE(text.find("sturm", at), std::string::npos);
    EXPECT_NE(text.find("// poly \"q\" from test.yaml:7"), std::string::npos) << text;
}

TEST(PovExporterPoly, DegreesPickCubicQuarticOrPoly) {
    for (int deg : {2, 3, 4, 5, 6}) {
        SceneDesc s = BasicScene();
        PolyDesc p;
        p.degree = deg;
        p.terms = {{deg, 0, 0, 1}, {0, 0, 0, -1}};
        s.objects.push_back(Obj(p));
        const std::string text = ExportPov(s, {});
        const char *head = deg == 3 ? "cubic {" : deg == 4 ? "quartic {" : "poly {";
        size_t at = text.find(head);
        ASSERT_NE(at, std::string::npos) << text;
        if (deg != 3 && deg != 4) {
            EXPECT_NE(text.find(std::to_string(deg) + ",", at), std::string::npos);
        }
        std::vector<double> c = NumbersInVector(text, at);
        ASSERT_EQ(int(c.size()), PovPolyCoefficientCount(deg));
        EXPECT_EQ(c.front(), 1);
        EXPECT_EQ(c.back(), -1);
    }
}

TEST(PovExporterQuadric, CoefficientsInPovRayOrder) {
    SceneDesc s = BasicScene();
    QuadricDesc q;
    q.coef = {1, 2, 3, 4, 5, 6, 7, 8, 9, -10};
    q.form = "cylinder";
    s.objects.push_back(Obj(q, "cyl", 3));
    const std::string text = ExportPov(s, {});
    size_t at = text.find("quadric {");
    ASSERT_NE(at, std::string::npos);
    EXPECT_EQ(NumbersInVector(text, at), (std::vector<double>{1, 2, 3}));
    size_t second = text.find('>', at);
    EXPECT_EQ(NumbersInVector(text, second), (std::vector<double>{4, 5, 6}));
    size_t third = text.find('>', text.find('<', second));
    EXPECT_EQ(NumbersInVector(text, third), (std::vector<double>{7, 8, 9}));
    EXPECT_NE(text.find("-10", third), std::string::npos);
    EXPECT_NE(text.find("(written as cylinder)"), std::string::npos);
}

TEST(PovExporterQuadric, ASlabIsWrittenAsTheSolidItIs) {
    // POV-Ray has no cut quadric: closed, the intersection with the two planes; open, the
    // quadric clipped by them.
    SceneDesc s = BasicScene();
    QuadricDesc q;
    q.coef = {1, 0, 1, 0, 0, 0, 0, 0, 0, -0.25};
    q.form = "cylinder";
    q.slab = QuadricSlab{0, 2, false};
    s.objects.push_back(Obj(q, "can", 3));
    std::string text = ExportPov(s, {});
    size_t inter = text.find("intersection {");
    ASSERT_NE(inter, std::string::npos) << text;
    size_t quad = text.find("quadric {", inter);
    ASSERT_NE(quad, std::string::npos) << text;
    size_t top = text.find("plane {", quad);
    ASSERT_NE(top, std::string::npos) << text;
    EXPECT_EQ(NumbersInVector(text, top), (std::vector<double>{0, 1, 0})) << text;
    size_t bottom = text.find("plane {", top + 1);
    ASSERT_NE(bottom, std::string::npos) << text;
    EXPECT_EQ(NumbersInVector(text, bottom), (std::vector<double>{0, -1, 0})) << text;
    EXPECT_EQ(text.find("clipped_by"), std::string::npos) << text;

    s = BasicScene();
    q.slab->open = true;
    s.objects.push_back(Obj(q, "tube", 3));
    text = ExportPov(s, {});
    const size_t clip = text.find("clipped_by {");
    ASSERT_NE(clip, std::string::npos) << text;
    EXPECT_LT(text.find("quadric {"), clip) << text;
    EXPECT_GT(text.find("intersection {"), clip) << text;
}

TEST(PovExporterTransforms, WrittenInOrderAfterShapeParameters) {
    SceneDesc s = BasicScene();
    ObjectDesc o = Obj(SphereDesc{{1, 2, 3}, 0.5});
    TransformOp scale{TransformOp::Kind::Scale, {2, 3, 4}, {}, {}};
    TransformOp rot{TransformOp::Kind::Rotate, {10, 20, 30}, {}, {}};
    TransformOp tr{TransformOp::Kind::Translate, {-1, 0, 1}, {}, {}};
    TransformOp mat{TransformOp::Kind::Matrix, {}, {1, 0, 0, 0, 1, 0, 0, 0, 1, 7, 8, 9}, {}};
    o.transform.ops = {rot, scale, mat, tr};
    o.material = Material{};
    s.objects.push_back(o);
    const std::string text = ExportPov(s, {});
    size_t shape = text.find("<1, 2, 3>, 0.5");
    size_t r = text.find("rotate <10, 20, 30>");
    size_t sc = text.find("scale <2, 3, 4>");
    size_t m = text.find("matrix <1, 0, 0,  0, 1, 0,  0, 0, 1,  7, 8, 9>");
    size_t t = text.find("translate <-1, 0, 1>");
    size_t tex = text.find("texture {", shape);
    ASSERT_NE(shape, std::string::npos) << text;
    ASSERT_NE(m, std::string::npos) << text;
    // The texture before the transforms, so that a pattern moves with the object.
    EXPECT_LT(shape, tex);
    EXPECT_LT(tex, r);
    EXPECT_LT(r, sc);
    EXPECT_LT(sc, m);
    EXPECT_LT(m, t);
}

TEST(PovExporterCamera, BlockOrderAndDefaultRight) {
    SceneDesc s = BasicScene();
    s.camera.angle = 45;
    s.camera.sky = {0.5, 1, 0};
    PovExportOptions opt;
    opt.width = 320;
    opt.height = 240;
    const std::string text = ExportPov(s, opt);
    const char *keys[] = {
        "camera {",         "perspective",  "location <0, 0, -5>", "direction <0, 0, 1>",
        "right x*320/240",  "up <0, 1, 0>", "sky <0.5, 1, 0>",     "angle 45",
        "look_at <0, 0, 0>"};
    size_t prev = 0;
    for (const char *k : keys) {
        size_t at = text.find(k, prev);
        ASSERT_NE(at, std::string::npos) << k << "\n" << text;
        prev = at;
    }
}

TEST(PovExporterCamera, OrthographicAndExplicitRight) {
    SceneDesc s = BasicScene();
    s.camera.type = CameraDesc::Type::Orthographic;
    s.camera.right = Vec3{-2, 0, 0};
    const std::string text = ExportPov(s, {});
    size_t cam = text.find("camera {");
    EXPECT_NE(text.find("orthographic", cam), std::string::npos);
    EXPECT_EQ(text.find("perspective", cam), std::string::npos);
    EXPECT_NE(text.find("right <-2, 0, 0>", cam), std::string::npos);
    EXPECT_EQ(text.find("right x*"), std::string::npos);
}

TEST(PovExporterCamera, RejectsWhatPovRayRejects) {
    SceneDesc s = BasicScene();
    s.camera.angle = 180;
    EXPECT_THROW(ExportPov(s, {}), SceneError);
    s.camera.angle.reset();
    s.camera.lookAt = s.camera.location;
    EXPECT_THROW(ExportPov(s, {}), SceneError);
    s.camera.lookAt = Point3{0, 10, -5};  // straight up: parallel to sky
    EXPECT_THROW(ExportPov(s, {}), SceneError);
    PovExportOptions approx;
    approx.approximate = true;
    EXPECT_NE(ExportPov(s, approx).find("// warning:"), std::string::npos);
}

TEST(PovExporterMaterial, FinishWritesEveryField) {
    SceneDesc s = BasicScene();
    ObjectDesc o = Obj(BoxDesc{});
    Material m;
    m.color = {0.25, 0.5, 0.75};
    m.ambient = {0.2, 0.2, 0.2};
    m.diffuse = 0.7;
    m.brilliance = 2;
    m.phong = 0.3;
    m.phongSize = 60;
    m.specular = 0.4;
    m.roughness = 0.01;
    m.reflectionMin = m.reflectionMax = {0.15, 0.15, 0.15};
    o.material = m;
    s.objects.push_back(o);
    s.ambientLight = {0.5, 0.5, 0.5};
    const std::string text = ExportPov(s, {});
    EXPECT_NE(text.find("pigment { rgb <0.25, 0.5, 0.75> } finish { ambient 0.2 diffuse 0.7 "
                        "brilliance 2 phong 0.3 phong_size 60 specular 0.4 roughness 0.01 "
                        "reflection 0.15 }"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("ambient_light rgb <0.5, 0.5, 0.5>"), std::string::npos);
    EXPECT_NE(text.find("#version 3.7;"), std::string::npos);
    EXPECT_NE(text.find("light_source { <10, 20, -20> rgb <1, 1, 1> }"), std::string::npos);
}

TEST(PovExporterMaterial, FullFinishAndLayers) {
    SceneDesc s = BasicScene();
    ObjectDesc o = Obj(BoxDesc{});
    Material m;
    m.color = {0.5, 0.5, 0.5};
    m.ambient = {0.1, 0.2, 0.3};
    m.emission = {0.05, 0.05, 0.05};
    m.diffuseBack = 0.25;
    m.metallic = 0.5;
    m.crand = 0.1;
    m.irid = 0.3;
    m.iridThickness = 0.4;
    m.iridTurbulence = 0.2;
    m.reflectionMax = {0.8, 0.8, 0.8};
    m.fresnel = true;
    m.reflectionFalloff = 2;
    m.reflectionExponent = 0.5;
    m.reflectionMetallic = 1;
    m.conserveEnergy = true;
    Material below;
    below.color = {1, 0, 0};
    m.under.push_back(below);
    o.material = m;
    s.objects.push_back(o);
    const std::string text = ExportPov(s, {});
    EXPECT_NE(text.find("finish { ambient rgb <0.1, 0.2, 0.3> emission 0.05 diffuse 0.6, 0.25 "),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("roughness 0.05 metallic 0.5 crand 0.1 irid { 0.3 thickness 0.4 "
                        "turbulence 0.2 } reflection { 0, 0.8 fresnel on falloff 2 exponent 0.5 "
                        "metallic 1 } conserve_energy }"),
              std::string::npos)
        << text;
    // POV-Ray lays each texture over the ones before it: the lower layer comes first.
    const size_t red = text.find("texture { pigment { rgb <1, 0, 0> }");
    const size_t grey = text.find("texture { pigment { rgb <0.5, 0.5, 0.5> }");
    ASSERT_NE(red, std::string::npos) << text;
    ASSERT_NE(grey, std::string::npos) << text;
    EXPECT_LT(red, grey);
}

TEST(PovExporterModes, GeometryModesEmitAndDropLightsAndTextures) {
    SceneDesc s = BasicScene();
    ObjectDesc o = Obj(SphereDesc{});
    o.material = Material{};
    o.material->color = {0.1, 0.2, 0.3};
    s.objects.push_back(o);
    using Mode = PovExportOptions::Mode;
    for (Mode mode : {Mode::Mask, Mode::Depth, Mode::Normal}) {
        PovExportOptions opt;
        opt.mode = mode;
        opt.depthFog = DepthFog::Around(20);
        const std::string text = ExportPov(s, opt);
        EXPECT_EQ(text.find("light_source"), std::string::npos);
        EXPECT_EQ(text.find("0.1, 0.2, 0.3"), std::string::npos) << "material leaked";
        EXPECT_NE(text.find(mode == Mode::Depth ? "emission 0" : "emission 1"), std::string::npos);
        EXPECT_NE(text.find("diffuse 0 "), std::string::npos);
        if (mode == Mode::Depth) {
            EXPECT_NE(text.find("fog { fog_type 1 distance 8 color rgb <1, 0, 0> }"),
                      std::string::npos)
                << text;
            EXPECT_NE(text.find("fog { fog_type 1 distance 20 color rgb <0, 1, 0> }"),
                      std::string::npos)
                << text;
            EXPECT_NE(text.find("fog { fog_type 1 distance 50 color rgb <0, 0, 1> }"),
                      std::string::npos)
                << text;
        }
        if (mode == Mode::Normal) {
            EXPECT_NE(text.find("slope { x }"), std::string::npos);
            EXPECT_NE(text.find("slope { z }"), std::string::npos);
        }
    }
    const std::string beauty = ExportPov(s, {});
    EXPECT_NE(beauty.find("light_source"), std::string::npos);
    EXPECT_NE(beauty.find("0.1, 0.2, 0.3"), std::string::npos);
}

TEST(PovExporterTorus, SpindleVariants) {
    SceneDesc s = BasicScene();
    TorusDesc ring{1, 0.25, TorusDesc::Sheets::Outer};
    TorusDesc both{0.5, 1, TorusDesc::Sheets::Both};
    TorusDesc outer{0.5, 1, TorusDesc::Sheets::Outer};
    TorusDesc inner{0.5, 1, TorusDesc::Sheets::Inner};
    s.objects = {Obj(ring), Obj(both)};
    std::string text = ExportPov(s, {});
    EXPECT_NE(text.find("torus {"), std::string::npos);
    EXPECT_EQ(text.find("isosurface"), std::string::npos) << text;
    for (const TorusDesc &t : {outer, inner}) {
        s.objects = {Obj(t)};
        text = ExportPov(s, {});
        EXPECT_NE(text.find("isosurface {"), std::string::npos) << text;
        EXPECT_NE(text.find("max_gradient"), std::string::npos);
        EXPECT_NE(text.find("contained_by"), std::string::npos);
    }
    // Both sheets seen from inside the outer sheet: the lemon shows, so not POV-Ray's torus.
    ObjectDesc moved = Obj(both);
    moved.transform.ops = {TransformOp{TransformOp::Kind::Translate, {1, 0, -5}, {}, {}}};
    s.objects = {moved};  // the camera at <0, 0, -5> is inside the apple, near its rim
    text = ExportPov(s, {});
    EXPECT_NE(text.find("isosurface {"), std::string::npos) << text;
    // Both sheets inside a CSG: the inside test matters, so not POV-Ray's torus.
    CsgDesc csg{CsgDesc::Op::Intersection, {Obj(both), Obj(BoxDesc{{-2, 0, -2}, {2, 2, 2}})}};
    s.objects = {Obj(csg)};
    text = ExportPov(s, {});
    EXPECT_NE(text.find("isosurface {"), std::string::npos) << text;
    EXPECT_NE(text.find("all_intersections"), std::string::npos) << text;
}

TEST(PovExporterRestrict, BoundedByWritesClipAndBound) {
    SceneDesc s = BasicScene();
    PolyDesc p;
    p.degree = 4;
    p.terms = {{4, 0, 0, 1}, {0, 4, 0, 1}, {0, 0, 4, 1}, {0, 0, 0, -1}};
    ObjectDesc o = Obj(p);
    o.boundedBy = std::make_shared<ObjectDesc>(Obj(BoxDesc{{-2, -2, -2}, {2, 2, 2}}));
    o.clippedBy = std::make_shared<ObjectDesc>(Obj(SphereDesc{{0, 0, 0}, 1.2}));
    o.inverse = true;
    o.transform.ops = {TransformOp{TransformOp::Kind::Translate, {0, 1, 0}, {}, {}}};
    s.objects.push_back(o);
    const std::string text = ExportPov(s, {});
    size_t clip = text.find("clipped_by {");
    size_t box = text.find("box {", clip);
    size_t sph = text.find("sphere {", clip);
    size_t bound = text.find("bounded_by { clipped_by }");
    size_t tr = text.find("translate <0, 1, 0>");
    ASSERT_NE(clip, std::string::npos) << text;
    EXPECT_LT(clip, box);
    EXPECT_LT(box, sph);
    EXPECT_LT(sph, bound);
    EXPECT_LT(bound, tr);  // restrictions are in object space
    EXPECT_NE(text.find("inverse"), std::string::npos);
}

TEST(PovExporterErrors, NonFiniteAndEmptyCsgThrowAtTheObject) {
    SceneDesc s = BasicScene();
    s.objects.push_back(Obj(SphereDesc{{0, NAN, 0}, 1}, "bad", 42));
    try {
        ExportPov(s, {});
        FAIL() << "no throw";
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().line, 42);
    }
    s.objects = {Obj(CsgDesc{}, "empty", 9)};
    EXPECT_THROW(ExportPov(s, {}), SceneError);
}

TEST(PovExporterNumbers, RoundTripExactly) {
    SceneDesc s = BasicScene();
    const double r = 0.1 + 0.2;  // not a short decimal
    s.objects.push_back(Obj(SphereDesc{{1e-300, -1.0 / 3, 123456789.125}, r}));
    const std::string text = ExportPov(s, {});
    size_t at = text.find("sphere {");
    std::vector<double> c = NumbersInVector(text, at);
    ASSERT_EQ(c.size(), 3u);
    EXPECT_EQ(c[0], 1e-300);
    EXPECT_EQ(c[1], -1.0 / 3);
    EXPECT_EQ(c[2], 123456789.125);
    size_t rpos = text.find(">, ", at) + 3;
    EXPECT_EQ(std::stod(text.substr(rpos)), r);
}

// Antialiasing is a POV-Ray option, not SDL: the export says in a comment which options render
// it as the scene asks, and a geometry image, never antialiased, does not.
TEST(PovExporterSettings, AntialiasingIsNamedInAComment) {
    SceneDesc s = BasicScene();
    s.settings.adaptive = {2, 0.1, 4, 0, 2.5};
    const std::string pov = ExportPov(s, {});
    EXPECT_NE(pov.find("// Render with POV-Ray's antialiasing as the scene asks: +A0.1 +AM2 +R4 "
                       "-J Antialias_Gamma=2.5\n"),
              std::string::npos)
        << pov;
    PovExportOptions mask;
    mask.mode = PovExportOptions::Mode::Mask;
    EXPECT_EQ(ExportPov(s, mask).find("antialiasing"), std::string::npos);
}

}  // namespace
}  // namespace zs
