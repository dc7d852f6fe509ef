#include "exporters/pov/superquadric_export.h"

#include <gtest/gtest.h>

#include <random>

#include "exporters/pov/pov_exporter.h"
#include "importers/native/native_importer.h"

namespace zs {
namespace {

std::string Export(const std::string &objects) {
    SceneDesc s = ParseNativeScene("zeroset: 1\nobjects:\n" + objects, "t.yaml");
    return ExportPov(s, PovExportOptions{});
}

double MaxGradient(const std::string &pov) {
    size_t at = pov.find("max_gradient ");
    EXPECT_NE(at, std::string::npos) << pov;
    return std::stod(pov.substr(at + 13));
}

TEST(SuperquadricExportTest, SuperellipsoidIsExact) {
    std::string pov = Export("  - superellipsoid: { e: 0.25, n: 3, radii: [1, 2, 0.5] }\n");
    EXPECT_NE(pov.find("superellipsoid {"), std::string::npos) << pov;
    EXPECT_NE(pov.find("<0.25, 3>"), std::string::npos) << pov;
    EXPECT_NE(pov.find("scale <1, 2, 0.5>"), std::string::npos) << pov;
    EXPECT_EQ(pov.find("isosurface"), std::string::npos);
}

TEST(SuperquadricExportTest, SteepIsosurfaceGetsItsGradientBound) {
    std::string pov = Export("  - isosurface: { function: \"20*(x^2 + y^2 + z^2 - 0.64)\" }\n");
    EXPECT_NE(pov.find("isosurface {"), std::string::npos);
    EXPECT_EQ(pov.find('^'), std::string::npos) << pov;  // POV-Ray has no ^
    double g = MaxGradient(pov);
    // |∇F| = 40|p| reaches 40·√3 at the container's corners: the bound must cover it.
    EXPECT_GE(g, 40 * std::sqrt(3.0));
    EXPECT_LT(g, 2 * 40 * std::sqrt(3.0));
}

TEST(SuperquadricExportTest, BoundsCoverSampledGradients) {
    const unsigned seed = 41;
    std::mt19937 rng(seed);
    for (const char *text : {"sin(3*x)*cos(2*y) + z^3", "exp(-x*x) * max(y, z*z) - abs(x)",
                             "select(x, y*y, sin(y + z))"}) {
        ExprProgram f = std::get<ExprProgram>(ParseExpression(text));
        double g = GradientBoundOverBox(f, {-1, -1, -1}, {1, 1, 1}, 8, 2);
        std::uniform_real_distribution<double> u(-1, 1);
        for (int i = 0; i < 2000; ++i) {
            Point3 p(u(rng), u(rng), u(rng));
            EXPECT_LE(Length(f.Gradient(p)), g) << text << " seed " << seed;
        }
    }
}

TEST(SuperquadricExportTest, SupertorusAndBatmanAreSafeIsosurfaces) {
    std::string pov = Export("  - supertorus: { major: 1, minor: 0.3, e: 0.5, n: 1.5 }\n");
    EXPECT_NE(pov.find("(safe)"), std::string::npos) << pov;
    EXPECT_NEAR(MaxGradient(pov), 1.01 * std::pow(2.0, 1 / (2 / 1.5) - 0.5), 1e-9);
    pov = Export("  - batman: { depth: 1 }\n");
    EXPECT_NE(pov.find("(safe)"), std::string::npos) << pov;
    EXPECT_EQ(pov.find("sqrt"), std::string::npos);  // the bounded-gradient form
    pov = Export("  - ratioquadric: { shape: toroid, e: 0.5, n: 0.7 }\n");
    EXPECT_NE(pov.find("(safe)"), std::string::npos) << pov;
}

TEST(SuperquadricExportTest, OpenAndSphereContainer) {
    std::string pov = Export(
        "  - isosurface:\n"
        "      function: \"10*(x*x + y*y + z*z) - 1\"\n"
        "      open: true\n"
        "      contained_by: { sphere: { center: [0, 0.5, 0], radius: 2 } }\n");
    EXPECT_NE(pov.find("contained_by { sphere { <0, 0.5, 0>, 2 } }"), std::string::npos) << pov;
    EXPECT_NE(pov.find("\n    open\n"), std::string::npos) << pov;
    // |∇F| = 20|p| reaches 20·|<2, 2.5, 2>| at the corner of the sphere's box, 20·2.5 on the
    // sphere: the bound covers the sphere.
    EXPECT_GE(MaxGradient(pov), 20 * 2.5);
    std::string closed = Export("  - isosurface: { function: \"y\" }\n");
    EXPECT_EQ(closed.find("open"), std::string::npos) << closed;
    EXPECT_NE(closed.find("contained_by { box {"), std::string::npos) << closed;
}

}  // namespace
}  // namespace zs
