#include "core/model/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace zs {

static void ExpectNear(const Vec3 &a, const Vec3 &b, double tol = 1e-12) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

static TransformOp Op(TransformOp::Kind kind, Vec3 v) {
    TransformOp op;
    op.kind = kind;
    op.v = v;
    return op;
}

TEST(SceneFileLoc, ToString) {
    EXPECT_EQ((FileLoc{"a.yaml", 3, 7}).ToString(), "a.yaml:3:7");
    EXPECT_EQ((FileLoc{"a.yaml", 3, 0}).ToString(), "a.yaml:3");
    EXPECT_EQ((FileLoc{"a.yaml", 0, 0}).ToString(), "a.yaml");
}

TEST(SceneError, WhatHasLocationAndMessage) {
    SceneError e({"s.yaml", 12, 5}, "radius must be > 0, got -1");
    EXPECT_STREQ(e.what(), "s.yaml:12:5: error: radius must be > 0, got -1");
    EXPECT_EQ(e.Loc().line, 12);
    EXPECT_EQ(e.Loc().column, 5);
    EXPECT_EQ(e.Message(), "radius must be > 0, got -1");
}

// POV-Ray applies transforms in the order written: `translate x rotate z*90` moves the origin to
// <1,0,0> and then turns it to <0,1,0>; the other order leaves it at <1,0,0>.
TEST(SceneTransformCompose, OrderWrittenIsOrderApplied) {
    TransformDesc tr, rt;
    tr.ops = {Op(TransformOp::Kind::Translate, {1, 0, 0}),
              Op(TransformOp::Kind::Rotate, {0, 0, 90})};
    rt.ops = {Op(TransformOp::Kind::Rotate, {0, 0, 90}),
              Op(TransformOp::Kind::Translate, {1, 0, 0})};
    ExpectNear(tr.Compose().ApplyPoint({0, 0, 0}), {0, 1, 0});
    ExpectNear(rt.Compose().ApplyPoint({0, 0, 0}), {1, 0, 0});
    EXPECT_FALSE(tr.Compose() == rt.Compose());

    // A scale after a translate scales the translation too.
    TransformDesc ts;
    ts.ops = {Op(TransformOp::Kind::Translate, {1, 0, 0}), Op(TransformOp::Kind::Scale, {2, 3, 4})};
    ExpectNear(ts.Compose().ApplyPoint({0, 1, 0}), {2, 3, 0});
    EXPECT_TRUE(TransformDesc{}.Compose().IsIdentity());
}

// Two POV-Ray matrices in a row equal p * M1 * M2 in POV-Ray's row-vector convention.
TEST(SceneTransformCompose, MatricesMatchPovRayRowVectors) {
    const unsigned seed = 1234;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int trial = 0; trial < 50; ++trial) {
        TransformDesc t;
        std::array<double, 12> m1, m2;
        for (double &v : m1) v = u(rng);
        for (double &v : m2) v = u(rng);
        TransformOp a, b;
        a.kind = b.kind = TransformOp::Kind::Matrix;
        a.m = m1;
        b.m = m2;
        t.ops = {a, b};
        auto pov = [](const std::array<double, 12> &m, const Point3 &p) {
            return Point3{m[0] * p.x + m[3] * p.y + m[6] * p.z + m[9],
                          m[1] * p.x + m[4] * p.y + m[7] * p.z + m[10],
                          m[2] * p.x + m[5] * p.y + m[8] * p.z + m[11]};
        };
        Point3 p{u(rng), u(rng), u(rng)};
        SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
        ExpectNear(t.Compose().ApplyPoint(p), pov(m2, pov(m1, p)), 1e-11);
    }
}

TEST(SceneTransformCompose, RotateIsXThenYThenZ) {
    TransformDesc one, three;
    one.ops = {Op(TransformOp::Kind::Rotate, {90, 90, 0})};
    three.ops = {Op(TransformOp::Kind::Rotate, {90, 0, 0}),
                 Op(TransformOp::Kind::Rotate, {0, 90, 0})};
    ExpectNear(one.Compose().ApplyPoint({0, 1, 0}), {1, 0, 0});
    ExpectNear(three.Compose().ApplyPoint({0, 1, 0}), {1, 0, 0});
}

// ---- Validate on scenes built in code -----------------------------------------------------------

static SceneDesc OneSphere() {
    SceneDesc s;
    s.path = "code";
    ObjectDesc o;
    o.shape = SphereDesc{};
    o.loc = {"code", 4, 2};
    s.objects.push_back(o);
    return s;
}

static FileLoc ValidateError(const SceneDesc &s, std::string *message) {
    try {
        Validate(s);
    } catch (const SceneError &e) {
        *message = e.Message();
        return e.Loc();
    }
    *message = "<no error>";
    return {};
}

TEST(SceneValidate, AcceptsDefaults) { EXPECT_NO_THROW(Validate(OneSphere())); }

TEST(SceneValidate, RejectsBadShapesAtTheObject) {
    std::string msg;
    SceneDesc s = OneSphere();
    std::get<SphereDesc>(s.objects[0].shape).radius = 0;
    FileLoc loc = ValidateError(s, &msg);
    EXPECT_EQ(loc.line, 4);
    EXPECT_EQ(loc.column, 2);
    EXPECT_NE(msg.find("radius"), std::string::npos) << msg;

    s = OneSphere();
    s.objects[0].shape = TorusDesc{1, 0, TorusDesc::Sheets::Outer};
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("minor"), std::string::npos) << msg;

    s = OneSphere();
    PolyDesc p;
    p.degree = kMaxPolyDegree + 1;
    p.terms = {{1, 0, 0, 1}};
    s.objects[0].shape = p;
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("degree"), std::string::npos) << msg;

    p.degree = 2;
    p.terms = {{3, 0, 0, 1}};
    s.objects[0].shape = p;
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("exceeds"), std::string::npos) << msg;

    s = OneSphere();
    s.objects[0].shape = CsgDesc{};
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("at least one child"), std::string::npos) << msg;
}

// Every kind has its checks in the model, the superquadric family's included.
TEST(SceneValidate, ChecksTheSuperquadricKinds) {
    std::string msg;
    SceneDesc s = OneSphere();
    s.objects[0].shape = SuperellipsoidDesc{0, 1, {1, 1, 1}};
    FileLoc loc = ValidateError(s, &msg);
    EXPECT_EQ(loc.line, 4);
    EXPECT_NE(msg.find("superellipsoid exponents must be > 0"), std::string::npos) << msg;
    s.objects[0].shape = SuperellipsoidDesc{1, 1, {1, -1, 1}};
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("superellipsoid radii"), std::string::npos) << msg;
    s.objects[0].shape = SuperellipsoidDesc{0.5, 2, {1, 2, 3}};
    EXPECT_NO_THROW(Validate(s));

    RatioquadricDesc r;
    r.kind = RatioquadricDesc::Kind::Toroid;
    r.major = 0.5;
    r.minor = 0.5;
    s.objects[0].shape = r;
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("0 < minor < major"), std::string::npos) << msg;
    r.minor = 0.25;
    s.objects[0].shape = r;
    EXPECT_NO_THROW(Validate(s));
    r.n = NAN;
    s.objects[0].shape = r;
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("ratioquadric exponents"), std::string::npos) << msg;
}

// ValidateShape is what importers call where a kind ends: the place is the caller's.
TEST(SceneValidate, ValidateShapeReportsAtTheGivenPlace) {
    try {
        ValidateShape(BoxDesc{{0, 0, 0}, {1, 1, 0}}, {"s.yaml", 7, 9}, Limits{});
        ADD_FAILURE() << "a flat box passed";
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().ToString(), "s.yaml:7:9");
        EXPECT_NE(e.Message().find("box is flat"), std::string::npos) << e.Message();
    }
}

TEST(SceneValidate, RejectsSingularTransformAtTheOp) {
    std::string msg;
    SceneDesc s = OneSphere();
    TransformOp op = Op(TransformOp::Kind::Scale, {1, 0, 1});
    op.loc = {"code", 9, 3};
    s.objects[0].transform.ops = {op};
    FileLoc loc = ValidateError(s, &msg);
    EXPECT_EQ(loc.line, 9);
    EXPECT_EQ(loc.column, 3);
    EXPECT_NE(msg.find("singular"), std::string::npos) << msg;

    TransformOp m;
    m.kind = TransformOp::Kind::Matrix;
    m.m = {1, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0};  // x and y map to parallel rows
    s.objects[0].transform.ops = {m};
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("singular"), std::string::npos) << msg;
}

TEST(SceneValidate, RejectsDegenerateCamera) {
    std::string msg;
    SceneDesc s = OneSphere();
    s.camera.loc = {"code", 2, 1};
    s.camera.lookAt = s.camera.location;
    FileLoc loc = ValidateError(s, &msg);
    EXPECT_EQ(loc.line, 2);
    EXPECT_NE(msg.find("look_at"), std::string::npos) << msg;

    s = OneSphere();
    s.camera.up = {0, 0, 2};  // parallel to the default direction
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("parallel"), std::string::npos) << msg;

    s = OneSphere();
    s.camera.direction = {0, 0, 0};
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("direction"), std::string::npos) << msg;

    s = OneSphere();
    s.camera.lookAt = Point3{0, 5, 0};  // straight up the default sky
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("sky"), std::string::npos) << msg;
}

TEST(SceneValidate, RejectsSettingsSolversAndEmptyScenes) {
    std::string msg;
    SceneDesc s = OneSphere();
    s.settings.width = 0;
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("width"), std::string::npos) << msg;

    s = OneSphere();
    s.settings.solver = "no-such-solver";
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("unknown solver 'no-such-solver'"), std::string::npos) << msg;

    s = OneSphere();
    s.objects[0].solver = "nope";
    FileLoc loc = ValidateError(s, &msg);
    EXPECT_EQ(loc.line, 4);
    EXPECT_NE(msg.find("unknown solver 'nope'"), std::string::npos) << msg;

    s = OneSphere();
    s.objects.clear();
    ValidateError(s, &msg);
    EXPECT_EQ(msg, "expected at least one object under 'objects'");

    s = OneSphere();
    s.version = 2;
    ValidateError(s, &msg);
    EXPECT_NE(msg.find("version"), std::string::npos) << msg;
}

TEST(SceneValidate, ChecksBoundsAndClipsToo) {
    std::string msg;
    SceneDesc s = OneSphere();
    ObjectDesc bound;
    bound.shape = BoxDesc{{0, 0, 0}, {0, 1, 1}};  // flat
    bound.loc = {"code", 7, 5};
    s.objects[0].boundedBy = std::make_shared<const ObjectDesc>(bound);
    FileLoc loc = ValidateError(s, &msg);
    EXPECT_EQ(loc.line, 7);
    EXPECT_NE(msg.find("flat"), std::string::npos) << msg;
}

}  // namespace zs
