// Renders exports with the real povray and checks the pixels against analytic answers: the
// camera model (as read from POV-Ray 3.7's Parse_Camera and TracePixel::CreateCameraRay), the
// geometry encodings, and that every object kind parses and renders without warnings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include "core/render/image_io.h"
#include "exporters/pov/pov_exporter.h"
#include "system/povray_runner.h"
#include "tests/povray_available.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

using testing_util::HavePovray;

#define REQUIRE_POVRAY() \
    if (!HavePovray()) GTEST_SKIP() << "povray not on PATH (apt-get install povray)"

fs::path WorkDir() {
    // /tmp: POV-Ray's default I/O restrictions allow reading and writing there. Removed at exit
    // unless ZS_KEEP_POV_FILES is set (to look at the scenes and images).
    struct Dir {
        fs::path path = fs::temp_directory_path() / ("zs_pov_test_" + std::to_string(getpid()));
        Dir() { fs::create_directories(path); }
        ~Dir() {
            std::error_code ec;
            if (!std::getenv("ZS_KEEP_POV_FILES")) fs::remove_all(path, ec);
        }
    };
    static const Dir dir;
    return dir.path;
}

struct Rendered {
    PovRunResult run;
    Image image;
};

Rendered Render(const SceneDesc &scene, PovExportOptions opt, int w, int h,
                const std::string &name) {
    opt.width = w;
    opt.height = h;
    Rendered r;
    const fs::path pov = WorkDir() / (name + ".pov");
    const fs::path png = WorkDir() / (name + ".png");
    {
        std::ofstream f(pov);
        f << ExportPov(scene, opt);
    }
    PovRunOptions ro;
    ro.linear16 = opt.mode != PovExportOptions::Mode::Beauty;
    ro.threads = 2;
    r.run = RunPovray(pov.string(), png.string(), w, h, ro);
    if (r.run.Ok()) {
        std::string err;
        EXPECT_TRUE(ReadImage(png.string(), &r.image, &err)) << err;
    }
    return r;
}

std::string Warnings(const PovRunResult &r) {
    std::string s;
    for (const std::string &w : r.warnings) s += w + "\n";
    return s;
}

// ---- POV-Ray's camera, re-derived from its source for checking ---------------------------------

struct PovCamera {
    bool ortho = false;
    Point3 location;
    Vec3 d, r, u;
};

PovCamera SetupPovCamera(const CameraDesc &c, int w, int h) {
    PovCamera pc;
    pc.ortho = c.type == CameraDesc::Type::Orthographic;
    pc.location = c.location;
    Vec3 D = c.direction, R = c.right ? *c.right : Vec3(double(w) / h, 0, 0), U = c.up;
    if (c.angle && *c.angle > 0)  // |direction| = 0.5 |right| / tan(angle / 2)
        D = Normalize(D) * (Length(R) / std::tan(Radians(*c.angle) / 2) / 2);
    if (c.lookAt) {
        const double dl = Length(D), ul = Length(U), rl = Length(R);
        const double handedness = Dot(Cross(U, D), R);  // from the vectors as given
        const Vec3 dn = Normalize(*c.lookAt - c.location);
        const Vec3 rn = Normalize(Cross(c.sky, dn));
        U = Cross(dn, rn) * ul;
        D = dn * dl;
        R = rn * (handedness > 0 ? rl : -rl);
    }
    // Orthographic with an angle (right and up are always written by the exporter): the view
    // is resized to the perspective one's width at the look_at distance (<0,0,1> by default).
    if (pc.ortho && c.angle) {
        const double k1 = Length(c.lookAt.value_or(Point3{0, 0, 1}) - c.location), k2 = Length(D);
        if (k1 > 1e-10 && k2 > 1e-10) {
            R = R * (k1 / k2);
            U = U * (k1 / k2);
        }
    }
    pc.d = D;
    pc.r = R;
    pc.u = U;
    return pc;
}

// The ray through the centre of pixel (x, y), row 0 at the top.
Ray PixelRay(const PovCamera &c, int x, int y, int w, int h) {
    const double u = (x + 0.5) / w - 0.5, v = 0.5 - (y + 0.5) / h;
    if (c.ortho) return {c.location + c.r * u + c.u * v, Normalize(c.d)};
    return {c.location, Normalize(c.d + c.r * u + c.u * v)};
}

// Nearest t > 0 on a unit-speed ray; `margin` > 0 reports rays within margin of grazing.
std::optional<double> HitSphere(const Ray &ray, const Point3 &c, double rad, bool *grazing) {
    const Vec3 oc = ray.o - c;
    const double b = Dot(oc, ray.d), cc = Dot(oc, oc) - rad * rad;
    const double disc = b * b - cc;
    if (grazing) *grazing = std::abs(disc) < 1e-3 * rad * rad;
    if (disc < 0) return std::nullopt;
    const double t = -b - std::sqrt(disc);
    if (t > 0) return t;
    return std::nullopt;
}

ObjectDesc Obj(ShapeDesc shape, std::string name = "") {
    ObjectDesc o;
    o.shape = std::move(shape);
    o.name = std::move(name);
    o.loc = {"render_test", 1, 1};
    return o;
}

SceneDesc SphereScene(const Point3 &c, double r) {
    SceneDesc s;
    s.camera.location = {0, 0, -5};
    s.camera.lookAt = Point3{0, 0, 0};
    s.lights.push_back(LightDesc::PointLight({5, 5, -5}, {1, 1, 1}));
    s.objects.push_back(Obj(SphereDesc{c, r}, "ball"));
    return s;
}

// Compares a mask render with the analytic sphere seen through POV-Ray's camera model.
void ExpectMaskMatchesSphere(const SceneDesc &scene, const Point3 &c, double r, int w, int h,
                             const std::string &name, int allowedMismatches = 0,
                             const char *expectedWarning = nullptr) {
    PovExportOptions opt;
    opt.mode = PovExportOptions::Mode::Mask;
    Rendered out = Render(scene, opt, w, h, name);
    ASSERT_TRUE(out.run.Ok()) << out.run.message << "\n" << out.run.output;
    if (expectedWarning) {
        ASSERT_EQ(out.run.warnings.size(), 1u) << Warnings(out.run);
        EXPECT_NE(out.run.warnings[0].find(expectedWarning), std::string::npos);
    } else {
        EXPECT_TRUE(out.run.warnings.empty()) << Warnings(out.run);
    }
    const PovCamera cam = SetupPovCamera(scene.camera, w, h);
    int mismatches = 0, covered = 0, grazingSkipped = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool grazing = false;
            const bool hit = HitSphere(PixelRay(cam, x, y, w, h), c, r, &grazing).has_value();
            const bool pov = out.image.At(x, y)[0] > 0.5f;
            covered += pov;
            if (hit != pov) {
                if (grazing)
                    ++grazingSkipped;
                else
                    ++mismatches;
            }
        }
    EXPECT_LE(mismatches, allowedMismatches)
        << name << ": " << covered << " covered, " << grazingSkipped << " grazing";
    EXPECT_GT(covered, 0) << name;
}

// ---- tests ---------------------------------------------------------------------------------

TEST(PovRender, MaskSphereCoversTheAnalyticDisc) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({0, 0, 0}, 1);
    PovExportOptions opt;
    opt.mode = PovExportOptions::Mode::Mask;
    const int w = 64, h = 64;
    Rendered out = Render(s, opt, w, h, "mask_disc");
    ASSERT_TRUE(out.run.Ok()) << out.run.message << "\n" << out.run.output;
    EXPECT_TRUE(out.run.warnings.empty()) << Warnings(out.run);
    int covered = 0, bad = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = out.image.At(x, y)[0];
            covered += v > 0.5f;
            bad += !(v == 0.0f || v == 1.0f);  // a mask is exactly 0 or 1
        }
    EXPECT_EQ(bad, 0);
    // From distance 5 the silhouette is a cone of half-angle asin(1/5); on the image plane at
    // |direction| = 1 it is a disc of radius tan(asin(0.2)); the image plane spans 1 x 1.
    const double radiusPx = std::tan(std::asin(0.2)) * w;
    const double area = kPi * radiusPx * radiusPx;  // 536.1 pixels
    const double perimeter = 2 * kPi * radiusPx;
    EXPECT_NEAR(covered, area, 0.1 * perimeter) << "disc radius " << radiusPx << " px";
    EXPECT_GT(out.run.traceSeconds, -1);
}

TEST(PovRender, CameraPerspectiveAngleLookAtSky) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({0.4, 0.3, 0.2}, 0.8);
    s.camera.location = {3, 2, -4};
    s.camera.lookAt = Point3{0.2, 0.1, 0};
    s.camera.sky = {0.3, 1, 0.1};
    s.camera.angle = 50;
    s.camera.up = {0, 2, 0};  // only its length survives look_at
    ExpectMaskMatchesSphere(s, {0.4, 0.3, 0.2}, 0.8, 48, 32, "cam_persp");
}

TEST(PovRender, CameraWithoutLookAtMirroredRightAndLongDirection) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({1, 0.5, 0}, 0.5);
    s.camera.lookAt.reset();
    s.camera.direction = {0, 0, 1.5};
    s.camera.right = Vec3{-1.5, 0, 0};  // right-handed style: the image is mirrored
    s.camera.sky = {1, 0, 0};           // ignored without look_at
    ExpectMaskMatchesSphere(s, {1, 0.5, 0}, 0.5, 48, 32, "cam_mirror");
}

TEST(PovRender, CameraAngleRescalesATiltedDirectionWithoutLookAt) {
    REQUIRE_POVRAY();
    // angle normalises direction and sets its length to 0.5 |right| / tan(angle / 2), keeping
    // its orientation; up and right stay as given (here not even perpendicular to it).
    SceneDesc s = SphereScene({0.8, 0.4, 0}, 0.7);
    s.camera.lookAt.reset();
    s.camera.location = {0, 0, -5};
    s.camera.direction = {0.15, 0.05, 3};
    s.camera.right = Vec3{1.2, 0, 0.1};
    s.camera.up = {0, 0.9, 0};
    s.camera.angle = 70;
    ExpectMaskMatchesSphere(s, {0.8, 0.4, 0}, 0.7, 36, 30, "cam_angle_tilted", 0,
                            "Camera vectors are not");
}

TEST(PovRender, CameraLookAtKeepsLengthsOfDirectionRightUp) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({-0.5, 0.2, 0.3}, 0.6);
    s.camera.location = {-2, 3, -3};
    s.camera.lookAt = Point3{0, 0, 0};
    s.camera.direction = {0, 0, 1.7};  // its length (zoom) survives look_at
    s.camera.right = Vec3{1.4, 0, 0};
    s.camera.up = {0, 1.1, 0};
    s.camera.sky = {0, 1, 0.4};
    ExpectMaskMatchesSphere(s, {-0.5, 0.2, 0.3}, 0.6, 36, 30, "cam_lookat_lengths");
}

TEST(PovRender, CameraOrthographicWithAngle) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({0.5, 0, 0}, 1);
    s.camera.type = CameraDesc::Type::Orthographic;
    s.camera.location = {0, 1, -6};
    s.camera.lookAt = Point3{0, 0, 0};
    s.camera.angle = 40;
    ExpectMaskMatchesSphere(s, {0.5, 0, 0}, 1, 40, 40, "cam_ortho_angle");
}

TEST(PovRender, CameraOrthographicPlain) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({0.5, 0, 0}, 1);
    s.camera.type = CameraDesc::Type::Orthographic;
    s.camera.right = Vec3{4, 0, 0};
    s.camera.up = {0, 3, 0};
    ExpectMaskMatchesSphere(s, {0.5, 0, 0}, 1, 40, 30, "cam_ortho");
}

// Depth as three fogs (core/render/aov.h): decoded, every pixel's distance along the ray within
// one and a half 16-bit steps of the exact sphere hit, on a translated sphere and a textured,
// rotated one (fog does not care where a texture sits).
TEST(PovRender, DepthFogEncodesDistanceAlongTheRay) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({0, 0, 0}, 1);
    s.objects[0].transform.ops = {
        TransformOp{TransformOp::Kind::Translate, {0.3, -0.2, 0.5}, {}, {}}};
    const Point3 c{0.3, -0.2, 0.5};
    PovExportOptions opt;
    opt.mode = PovExportOptions::Mode::Depth;
    opt.depthFog = DepthFog::Around(5);
    const int w = 48, h = 48;
    Rendered out = Render(s, opt, w, h, "depth");
    ASSERT_TRUE(out.run.Ok()) << out.run.message << "\n" << out.run.output;
    EXPECT_TRUE(out.run.warnings.empty()) << Warnings(out.run);
    const PovCamera cam = SetupPovCamera(s.camera, w, h);
    double worstInSteps = 0, worstRelative = 0;
    int n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool grazing;
            auto t = HitSphere(PixelRay(cam, x, y, w, h), c, 1, &grazing);
            if (grazing || !t) continue;
            double step;
            const double d = DecodeFogDepth(out.image.At(x, y), opt.depthFog, &step);
            worstInSteps = std::max(worstInSteps, std::abs(d - *t) / step);
            worstRelative = std::max(worstRelative, std::abs(d - *t) / *t);
            ++n;
        }
    EXPECT_GT(n, 100);
    EXPECT_LT(worstInSteps, 1.5);
    EXPECT_LT(worstRelative, 1e-4);
}

TEST(PovRender, NormalEncodesSlopeFacingTheRay) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({0, 0, 0}, 1);
    s.objects[0].transform.ops = {
        TransformOp{TransformOp::Kind::Translate, {-0.3, 0.2, 0}, {}, {}}};
    const Point3 c{-0.3, 0.2, 0};
    PovExportOptions opt;
    opt.mode = PovExportOptions::Mode::Normal;
    const int w = 48, h = 48;
    Rendered out = Render(s, opt, w, h, "normal");
    ASSERT_TRUE(out.run.Ok()) << out.run.message << "\n" << out.run.output;
    EXPECT_TRUE(out.run.warnings.empty()) << Warnings(out.run);
    const PovCamera cam = SetupPovCamera(s.camera, w, h);
    double maxErr = 0, maxAngle = 0;
    int n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool grazing;
            const Ray ray = PixelRay(cam, x, y, w, h);
            auto t = HitSphere(ray, c, 1, &grazing);
            const float *p = out.image.At(x, y);
            if (grazing) continue;
            if (!t) {
                for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(p[ch], 0.0f);
                continue;
            }
            const Vec3 nrm = FaceForward(Normalize(ray(*t) - c), -ray.d);
            Vec3 decoded;
            for (int ch = 0; ch < 3; ++ch) {
                const double want = std::asin(nrm[ch]) / kPi + 0.5;
                maxErr = std::max(maxErr, std::abs(p[ch] - want));
                decoded[ch] = std::sin((2 * p[ch] - 1) * kPi / 2);
            }
            maxAngle =
                std::max(maxAngle, Degrees(std::acos(std::min(1.0, Dot(Normalize(decoded), nrm)))));
            ++n;
        }
    EXPECT_GT(n, 100);
    EXPECT_LT(maxErr, 1e-4);
    EXPECT_LT(maxAngle, 0.05);
}

TEST(PovRender, NormalFacesTheRayFromInside) {
    REQUIRE_POVRAY();
    // From inside a sphere the outward normal points away from the camera; the encoding gives
    // the normal flipped toward the ray, as the native AOV must.
    SceneDesc s = SphereScene({0, 0, 0}, 3);
    s.camera.location = {0.5, 0, -1};
    s.camera.lookAt = Point3{0.5, 0, 0};
    PovExportOptions opt;
    opt.mode = PovExportOptions::Mode::Normal;
    const int w = 24, h = 24;
    Rendered out = Render(s, opt, w, h, "normal_inside");
    ASSERT_TRUE(out.run.Ok()) << out.run.message << "\n" << out.run.output;
    const PovCamera cam = SetupPovCamera(s.camera, w, h);
    double maxErr = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Ray ray = PixelRay(cam, x, y, w, h);
            const Vec3 oc = ray.o;
            const double b = Dot(oc, ray.d), t = -b + std::sqrt(b * b - Dot(oc, oc) + 9);
            const Vec3 nrm = FaceForward(Normalize(ray(t)), -ray.d);
            for (int ch = 0; ch < 3; ++ch)
                maxErr = std::max(
                    maxErr, std::abs(out.image.At(x, y)[ch] - (std::asin(nrm[ch]) / kPi + 0.5)));
        }
    EXPECT_LT(maxErr, 1e-4);
}

// (x-a)^2 + (y-b)^2 + (z-c)^2 raised to `power`, minus 1: a unit sphere as a poly of degree
// 2*power.
PolyDesc SpherePoly(const Point3 &c, int power) {
    using Key = std::tuple<int, int, int>;
    std::map<Key, double> base = {{{2, 0, 0}, 1},
                                  {{1, 0, 0}, -2 * c.x},
                                  {{0, 2, 0}, 1},
                                  {{0, 1, 0}, -2 * c.y},
                                  {{0, 0, 2}, 1},
                                  {{0, 0, 1}, -2 * c.z},
                                  {{0, 0, 0}, LengthSquared(c)}};
    std::map<Key, double> acc = {{{0, 0, 0}, 1}};
    for (int n = 0; n < power; ++n) {
        std::map<Key, double> next;
        for (auto &[ka, va] : acc)
            for (auto &[kb, vb] : base)
                next[{std::get<0>(ka) + std::get<0>(kb), std::get<1>(ka) + std::get<1>(kb),
                      std::get<2>(ka) + std::get<2>(kb)}] += va * vb;
        acc = next;
    }
    acc[{0, 0, 0}] -= 1;
    PolyDesc p;
    p.degree = 2 * power;
    for (auto &[k, v] : acc)
        if (v != 0) p.terms.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), v});
    return p;
}

TEST(PovRender, PolyCoefficientOrderDrawsTheRightSurface) {
    REQUIRE_POVRAY();
    // An off-centre sphere has every kind of term (x³, x²y, xyz, ...): a misplaced coefficient
    // draws another surface.
    const Point3 c{0.3, 0.2, 0.1};
    for (int power : {1, 2}) {
        SceneDesc s = SphereScene(c, 1);
        ObjectDesc o = Obj(SpherePoly(c, power), "poly sphere");
        o.boundedBy = std::make_shared<ObjectDesc>(Obj(BoxDesc{{-2, -2, -2}, {2, 2, 2}}));
        s.objects = {o};
        ExpectMaskMatchesSphere(s, c, 1, 40, 40, "poly" + std::to_string(2 * power));
    }
}

TEST(PovRender, PolyOrderMatchesPovRaysOwnXyzIndexing) {
    REQUIRE_POVRAY();
    // For degree >= 5 POV-Ray's Sturm solver itself misses pixels of the cubed sphere, so
    // compare with POV-Ray's `polynomial { N, xyz(i,j,k): c }`, which indexes the coefficients
    // itself (Poly::Set_Coeff): the images must be identical.
    const Point3 c{0.3, 0.2, 0.1};
    for (int power : {2, 3}) {
        PolyDesc p = SpherePoly(c, power);
        p.terms.push_back({1, 2, 2 * power - 3, 0.05});  // an odd term, for good measure
        SceneDesc s = SphereScene(c, 1);
        ObjectDesc o = Obj(p, "poly sphere");
        o.clippedBy = std::make_shared<ObjectDesc>(Obj(BoxDesc{{-2, -2, -2}, {2, 2, 2}}));
        s.objects = {o};
        PovExportOptions opt;
        opt.mode = PovExportOptions::Mode::Depth;
        opt.width = opt.height = 40;
        const char *head = p.degree == 4 ? "quartic {" : "poly {";
        std::string xyz = "polynomial { " + std::to_string(p.degree);
        for (const Monomial &m : p.terms)
            xyz += ", xyz(" + std::to_string(m.i) + ", " + std::to_string(m.j) + ", " +
                   std::to_string(m.k) + "): " + std::to_string(m.c);
        // std::to_string rounds to 6 decimals: use the same values in both files.
        PolyDesc rounded = p;
        for (Monomial &m : rounded.terms) m.c = std::stod(std::to_string(m.c));
        o.shape = rounded;
        s.objects = {o};
        const std::string mine = ExportPov(s, opt);
        const size_t a2 = mine.find(head), b2 = mine.find('>', mine.find('<', a2));
        ASSERT_NE(a2, std::string::npos);
        std::string theirs = mine.substr(0, a2) + xyz + mine.substr(b2 + 1);
        const fs::path f1 = WorkDir() / "xyz_mine.pov", f2 = WorkDir() / "xyz_theirs.pov";
        std::ofstream(f1) << mine;
        std::ofstream(f2) << theirs;
        PovRunOptions ro;
        ro.linear16 = true;
        PovRunResult r1 = RunPovray(f1.string(), (WorkDir() / "xyz_mine.png").string(), 40, 40, ro);
        PovRunResult r2 =
            RunPovray(f2.string(), (WorkDir() / "xyz_theirs.png").string(), 40, 40, ro);
        ASSERT_TRUE(r1.Ok() && r2.Ok()) << r1.output << r2.output;
        Image i1, i2;
        std::string err;
        ASSERT_TRUE(ReadImage((WorkDir() / "xyz_mine.png").string(), &i1, &err));
        ASSERT_TRUE(ReadImage((WorkDir() / "xyz_theirs.png").string(), &i2, &err));
        int covered = 0;
        for (float v : i1.pixels) covered += v < 1;
        EXPECT_GT(covered, 100);
        EXPECT_EQ(i1.pixels, i2.pixels) << "degree " << p.degree << "\n" << mine << "\n" << theirs;
    }
}

TEST(PovRender, QuadricMappingDrawsTheRightSurface) {
    REQUIRE_POVRAY();
    // The square and linear slots: an off-centre unit sphere, expanded.
    const Point3 c{-0.2, 0.25, 0.3};
    QuadricDesc q;
    q.coef = {1, 1, 1, 0, 0, 0, -2 * c.x, -2 * c.y, -2 * c.z, LengthSquared(c) - 1};
    SceneDesc s = SphereScene(c, 1);
    ObjectDesc o = Obj(q, "quadric sphere");
    o.clippedBy = std::make_shared<ObjectDesc>(Obj(BoxDesc{{-3, -3, -3}, {3, 3, 3}}));
    s.objects = {o};
    ExpectMaskMatchesSphere(s, c, 1, 40, 40, "quadric");

    // The mixed slots: 4x'^2 + y'^2 + z^2 = 1 with x' = (x + y)/sqrt2, y' = (y - x)/sqrt2 is
    // 2.5x^2 + 2.5y^2 + z^2 + 3xy = 1, the unit sphere scaled by <0.5, 1, 1> and rotated 45°
    // about z. A misplaced xy term turns or breaks the ellipse.
    QuadricDesc e;
    e.coef = {2.5, 2.5, 1, 3, 0, 0, 0, 0, 0, -1};
    SceneDesc s2 = SphereScene({0, 0, 0}, 1);
    s2.objects = {Obj(e, "rotated ellipsoid")};
    s2.objects[0].clippedBy = std::make_shared<ObjectDesc>(Obj(BoxDesc{{-3, -3, -3}, {3, 3, 3}}));
    SceneDesc s3 = SphereScene({0, 0, 0}, 1);
    s3.objects[0].transform.ops = {TransformOp{TransformOp::Kind::Scale, {0.5, 1, 1}, {}, {}},
                                   TransformOp{TransformOp::Kind::Rotate, {0, 0, 45}, {}, {}}};
    PovExportOptions opt;
    opt.mode = PovExportOptions::Mode::Mask;
    Rendered a = Render(s2, opt, 40, 40, "quadric_mixed");
    Rendered b = Render(s3, opt, 40, 40, "quadric_mixed_ref");
    ASSERT_TRUE(a.run.Ok() && b.run.Ok()) << a.run.output << b.run.output;
    int diff = 0, covered = 0;
    for (size_t i = 0; i < a.image.pixels.size(); ++i) {
        diff += (a.image.pixels[i] > 0.5f) != (b.image.pixels[i] > 0.5f);
        covered += a.image.pixels[i] > 0.5f;
    }
    EXPECT_GT(covered, 30);
    EXPECT_LE(diff, 3) << "xy coefficient misplaced?";
}

TEST(PovRender, SpindleIsosurfacesMatchTheTorusPrimitive) {
    REQUIRE_POVRAY();
    // Seen from outside, a spindle torus shows only its outer sheet: POV-Ray's torus (both
    // sheets) and the Outer isosurface must give the same mask and depth.
    SceneDesc s;
    s.camera.location = {0, 3, -5};
    s.camera.lookAt = Point3{0, 0, 0};
    ObjectDesc prim = Obj(TorusDesc{0.6, 1, TorusDesc::Sheets::Both});
    ObjectDesc iso = Obj(TorusDesc{0.6, 1, TorusDesc::Sheets::Outer});
    const TransformOp rot{TransformOp::Kind::Rotate, {20, 0, 10}, {}, {}};
    const TransformOp sc{TransformOp::Kind::Scale, {1.2, 0.9, 1}, {}, {}};
    prim.transform.ops = iso.transform.ops = {sc, rot};
    PovExportOptions opt;
    opt.mode = PovExportOptions::Mode::Depth;
    opt.depthFog = DepthFog::Around(5);
    s.objects = {prim};
    Rendered a = Render(s, opt, 40, 30, "spindle_prim");
    s.objects = {iso};
    Rendered b = Render(s, opt, 40, 30, "spindle_iso");
    ASSERT_TRUE(a.run.Ok() && b.run.Ok()) << a.run.output << b.run.output;
    EXPECT_TRUE(b.run.warnings.empty()) << Warnings(b.run);
    int covered = 0, maskDiff = 0;
    double maxDepthErr = 0;
    for (size_t i = 0; i < a.image.pixels.size(); i += 3) {
        const bool ha = a.image.pixels[i] < 1, hb = b.image.pixels[i] < 1;
        covered += ha;
        if (ha != hb) {
            ++maskDiff;
        } else if (ha) {
            double sa, sb;
            const double da = DecodeFogDepth(&a.image.pixels[i], opt.depthFog, &sa);
            const double db = DecodeFogDepth(&b.image.pixels[i], opt.depthFog, &sb);
            maxDepthErr = std::max(maxDepthErr, std::abs(da - db));
        }
    }
    EXPECT_GT(covered, 100);
    EXPECT_LE(maskDiff, 2);
    EXPECT_LT(maxDepthErr, 1e-3) << "world units";

    // The lemon alone is smaller, and inside the outer sheet's silhouette.
    s.objects = {Obj(TorusDesc{0.6, 1, TorusDesc::Sheets::Inner})};
    s.objects[0].transform.ops = {sc, rot};
    Rendered c = Render(s, opt, 40, 30, "spindle_inner");
    ASSERT_TRUE(c.run.Ok()) << c.run.output;
    EXPECT_TRUE(c.run.warnings.empty()) << Warnings(c.run);
    int lemon = 0, outside = 0;
    for (size_t i = 0; i < c.image.pixels.size(); i += 3) {
        const bool hc = c.image.pixels[i] < 1;
        lemon += hc;
        outside += hc && !(a.image.pixels[i] < 1);
    }
    EXPECT_GT(lemon, 10);
    EXPECT_LT(lemon, covered);
    EXPECT_EQ(outside, 0);
}

// One object of every kind, each restricted or combined the way scenes use them.
std::vector<ObjectDesc> EveryKind() {
    std::vector<ObjectDesc> v;
    auto at = [](ObjectDesc o, Vec3 p) {
        o.transform.ops.push_back(TransformOp{TransformOp::Kind::Translate, p, {}, {}});
        return o;
    };
    auto box = [](double h) {
        return std::make_shared<ObjectDesc>(Obj(BoxDesc{{-h, -h, -h}, {h, h, h}}));
    };
    Material gold;
    gold.color = {0.9, 0.6, 0.1};
    gold.phong = 0.8;
    gold.phongSize = 60;
    gold.reflectionMin = gold.reflectionMax = {0.1, 0.1, 0.1};
    v.push_back(at(Obj(SphereDesc{{0, 0, 0}, 0.5}, "sphere"), {-2, 1, 0}));
    v.back().material = gold;
    v.push_back(Obj(PlaneDesc{{0, 2, 0}, -3}, "floor"));
    v.push_back(at(Obj(BoxDesc{{-0.4, -0.4, -0.4}, {0.4, 0.4, 0.4}}, "box"), {-1, 1, 0}));
    QuadricDesc cyl;
    cyl.coef = {1, 0, 1, 0, 0, 0, 0, 0, 0, -0.09};
    cyl.form = "cylinder";
    ObjectDesc q = Obj(cyl, "cylinder");
    q.clippedBy = box(0.5);
    v.push_back(at(q, {0, 1, 0}));
    ObjectDesc qb = Obj(cyl, "bounded cylinder");
    qb.boundedBy = box(0.4);
    v.push_back(at(qb, {0, -1, 0}));
    v.push_back(at(Obj(TorusDesc{0.4, 0.1, TorusDesc::Sheets::Outer}, "ring"), {1, 1, 0}));
    v.push_back(at(Obj(TorusDesc{0.2, 0.35, TorusDesc::Sheets::Both}, "spindle both"), {2, 1, 0}));
    v.push_back(
        at(Obj(TorusDesc{0.2, 0.35, TorusDesc::Sheets::Outer}, "spindle outer"), {-2, 0, 0}));
    v.push_back(
        at(Obj(TorusDesc{0.2, 0.35, TorusDesc::Sheets::Inner}, "spindle inner"), {-1, 0, 0}));
    for (int deg : {2, 3, 4, 5, 6}) {
        PolyDesc p = SpherePoly({0, 0, 0}, 1);
        p.degree = deg;  // unused top terms are zero: still a sphere
        if (deg > 2) p.terms.push_back({deg, 0, 0, 0.01});
        ObjectDesc o = Obj(p, "poly " + std::to_string(deg));
        o.transform.ops = {TransformOp{TransformOp::Kind::Scale, {0.3, 0.3, 0.3}, {}, {}}};
        o.boundedBy = box(1.2);
        v.push_back(at(o, {-2.0 + deg * 0.7, -1, 0}));
    }
    CsgDesc u{CsgDesc::Op::Union,
              {Obj(SphereDesc{{0, 0, 0}, 0.3}), Obj(BoxDesc{{0, 0, 0}, {0.3, 0.3, 0.3}})}};
    for (auto op : {CsgDesc::Op::Union, CsgDesc::Op::Intersection, CsgDesc::Op::Difference,
                    CsgDesc::Op::Merge}) {
        CsgDesc c = u;
        c.op = op;
        ObjectDesc o = Obj(c, "csg");
        o.material = gold;
        o.boundedBy = box(0.35);
        v.push_back(at(o, {-2.0 + int(op) * 1.0, 0, 1}));
    }
    CsgDesc withSpindle{CsgDesc::Op::Intersection,
                        {Obj(TorusDesc{0.2, 0.35, TorusDesc::Sheets::Both}),
                         Obj(BoxDesc{{-1, -1, -1}, {1, 0, 1}})}};
    v.push_back(at(Obj(withSpindle, "cut spindle"), {2, 0, 1}));
    ObjectDesc inv = Obj(SphereDesc{{0, 0, 0}, 8}, "inverted sky sphere");
    inv.inverse = true;
    inv.clippedBy = std::make_shared<ObjectDesc>(Obj(PlaneDesc{{0, 0, -1}, -4}));
    v.push_back(inv);
    ObjectDesc mat = Obj(SphereDesc{}, "matrix");
    mat.transform.ops = {
        TransformOp{
            TransformOp::Kind::Matrix, {}, {0.2, 0, 0, 0.05, 0.2, 0, 0, 0, 0.2, 2, -1, 1}, {}},
        TransformOp{TransformOp::Kind::Rotate, {0, 30, 0}, {}, {}}};
    v.push_back(mat);
    return v;
}

TEST(PovRender, EveryKindRendersWithoutWarningsInEveryMode) {
    REQUIRE_POVRAY();
    SceneDesc s;
    s.camera.location = {0, 1, -8};
    s.camera.lookAt = Point3{0, 0, 0};
    s.camera.angle = 50;
    s.lights.push_back(LightDesc::PointLight({5, 10, -10}, {1, 1, 1}));
    s.background = {0.1, 0.1, 0.2};
    s.objects = EveryKind();
    using Mode = PovExportOptions::Mode;
    for (Mode mode : {Mode::Beauty, Mode::Mask, Mode::Depth, Mode::Normal}) {
        PovExportOptions opt;
        opt.mode = mode;
        Rendered out = Render(s, opt, 32, 24, "every_kind_" + std::to_string(int(mode)));
        EXPECT_TRUE(out.run.Ok()) << out.run.message << "\n" << out.run.output;
        EXPECT_EQ(out.run.exitCode, 0);
        EXPECT_TRUE(out.run.warnings.empty()) << Warnings(out.run);
    }
    // Each alone too, so that a warning names its object.
    for (const ObjectDesc &o : EveryKind()) {
        SceneDesc one = s;
        one.objects = {o};
        Rendered out = Render(one, {}, 16, 12, "one_kind");
        EXPECT_TRUE(out.run.Ok()) << o.name << ": " << out.run.message;
        EXPECT_TRUE(out.run.warnings.empty()) << o.name << ": " << Warnings(out.run);
    }
}

TEST(PovRunner, MissingExecutableIsReportedWithAnInstallHint) {
    const fs::path pov = WorkDir() / "missing.pov";
    std::ofstream(pov) << "#version 3.7;\n";
    PovRunOptions ro;
    ro.executable = "povray-definitely-not-installed-zs";
    PovRunResult r = RunPovray(pov.string(), (WorkDir() / "missing.png").string(), 8, 8, ro);
    EXPECT_EQ(r.status, PovRunResult::Status::NotFound);
    EXPECT_NE(r.message.find("apt-get install povray"), std::string::npos) << r.message;
}

TEST(PovRunner, ParseErrorIsAFailureAndLeavesNoImage) {
    REQUIRE_POVRAY();
    const fs::path pov = WorkDir() / "broken.pov";
    const fs::path png = WorkDir() / "broken.png";
    std::ofstream(pov) << "#version 3.7;\nsphere { <0, 0, 0> 1 nonsense_keyword }\n";
    PovRunResult r = RunPovray(pov.string(), png.string(), 8, 8, {});
    EXPECT_EQ(r.status, PovRunResult::Status::Failed);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_FALSE(r.message.empty());
    EXPECT_FALSE(fs::exists(png));
}

// A POV-Ray that fails without an error line: the message keeps its last words.
TEST(PovRunner, FailureWithoutAnErrorLineKeepsTheLastLines) {
    const fs::path fake = WorkDir() / "fake-povray.sh";
    std::ofstream(fake) << "#!/bin/sh\necho 'Persistence of Vision(tm) Ray Tracer'\n"
                           "echo '  first words'\necho '  then it went sideways  '\nexit 1\n";
    fs::permissions(fake, fs::perms::owner_all);
    const fs::path pov = WorkDir() / "sideways.pov";
    std::ofstream(pov) << "#version 3.7;\n";
    PovRunOptions ro;
    ro.executable = fake.string();
    PovRunResult r = RunPovray(pov.string(), (WorkDir() / "sideways.png").string(), 8, 8, ro);
    EXPECT_EQ(r.status, PovRunResult::Status::Failed);
    EXPECT_NE(r.message.find("exit code 1: Persistence of Vision(tm) Ray Tracer | first words | "
                             "then it went sideways"),
              std::string::npos)
        << r.message;
    EXPECT_FALSE(fs::exists(WorkDir() / "sideways.png"));
}

TEST(PovRunner, ArgumentsAreNotInterpretedByAShell) {
    REQUIRE_POVRAY();
    // A file name with shell metacharacters renders like any other.
    SceneDesc s = SphereScene({0, 0, 0}, 1);
    const fs::path pov = WorkDir() / "we ird;$(touch zs_injected)'.pov";
    const fs::path png = WorkDir() / "we ird;out.png";
    std::ofstream(pov) << ExportPov(s, {});
    PovRunResult r = RunPovray(pov.string(), png.string(), 8, 8, {});
    EXPECT_TRUE(r.Ok()) << r.message << r.output;
    EXPECT_TRUE(fs::exists(png));
    EXPECT_FALSE(fs::exists(WorkDir() / "zs_injected"));
}

TEST(PovRunner, AntialiasOptionsAreDeterministic) {
    REQUIRE_POVRAY();
    SceneDesc s = SphereScene({0, 0, 0}, 1);
    const fs::path pov = WorkDir() / "aa.pov";
    PovExportOptions mask;
    mask.mode = PovExportOptions::Mode::Mask;
    std::ofstream(pov) << ExportPov(s, mask);
    PovRunOptions ro;
    ro.antialias = 3;
    ro.linear16 = true;
    PovRunResult a = RunPovray(pov.string(), (WorkDir() / "aa1.png").string(), 24, 24, ro);
    ro.threads = 1;
    PovRunResult b = RunPovray(pov.string(), (WorkDir() / "aa2.png").string(), 24, 24, ro);
    ASSERT_TRUE(a.Ok() && b.Ok()) << a.message << b.message;
    Image ia, ib;
    std::string err;
    ASSERT_TRUE(ReadImage((WorkDir() / "aa1.png").string(), &ia, &err)) << err;
    ASSERT_TRUE(ReadImage((WorkDir() / "aa2.png").string(), &ib, &err)) << err;
    EXPECT_EQ(ia.pixels, ib.pixels);
    int partial = 0;  // a mask has values strictly between 0 and 1 only where antialiased
    for (float v : ia.pixels) partial += v > 0.0f && v < 1.0f;
    EXPECT_GT(partial, 0);
    EXPECT_EQ(b.traceThreads, 1);
    EXPECT_GE(b.traceCpuSeconds, 0);
}

TEST(PovRunner, ParsesStatisticsAndMultiLineWarnings) {
    const std::string text =
        "File 'a.pov' line 4: Parse Warning: Unnecessary bounding object removed.\n"
        "  Warning Stream to console.......On\n"
        "Warning: The maximum gradient found was 2.000, but max_gradient of the\n"
        "isosurface was set to 1.100. The isosurface may contain holes!\n"
        "Adjust max_gradient to get a proper rendering of the isosurface.\n"
        "\n"
        "  Parse Time:       0 hours  0 minutes  0 seconds (0.250 seconds)\n"
        "              using 1 thread(s) with 0.240 CPU-seconds total\n"
        "  Trace Time:       0 hours  0 minutes  2 seconds (2.125 seconds)\n"
        "              using 2 thread(s) with 4.000 CPU-seconds total\n";
    PovRunResult r;
    ParsePovrayOutput(text, &r);
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_NE(r.warnings[1].find("may contain holes"), std::string::npos) << r.warnings[1];
    EXPECT_DOUBLE_EQ(r.parseSeconds, 0.25);
    EXPECT_DOUBLE_EQ(r.traceSeconds, 2.125);
    EXPECT_DOUBLE_EQ(r.traceCpuSeconds, 4.0);
    EXPECT_EQ(r.traceThreads, 2);
}

}  // namespace
}  // namespace zs
