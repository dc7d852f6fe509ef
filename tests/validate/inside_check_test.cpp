// The arbitration's checks that use only the objects' Inside() (validate/retrace.h): they decide
// whether a hit lies on a surface and what the normal there is without the intersection and
// gradient code the reference re-trace shares with the renderer.
#include <gtest/gtest.h>

#include <cmath>

#include "core/render/render.h"
#include "importers/native/native_importer.h"
#include "validate/retrace.h"

namespace zs {
namespace {

constexpr int kW = 64, kH = 48;

RenderScene Scene(const char *objects) {
    const std::string text = std::string(R"(zeroset: 1
camera: { location: [0.3, 0.8, -5], look_at: [0, 0, 0], angle: 40 }
lights: [ { position: [-5, 8, -6] } ]
objects:
)") + objects;
    return RenderScene(ParseNativeScene(text, "inside_check_test.yaml"), "auto", kW, kH);
}

TEST(InsideCheck, AHitOnTheSurfaceIsOneAndAHitBesideItIsNot) {
    RenderScene s = Scene("  - sphere: { center: [0, 0, 0], radius: 1 }\n");
    int checked = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Verdict v = Retrace(s, x, y);
            if (!v.hit || v.onSilhouette) continue;
            ++checked;
            EXPECT_TRUE(CrossingNear(s, x, y, v.depth, 1e-9 * v.depth)) << x << " " << y;
            // 1e-4 of the distance in front of or behind the surface: no crossing within 1e-5.
            EXPECT_FALSE(CrossingNear(s, x, y, v.depth * (1 + 1e-4), 1e-5 * v.depth));
            EXPECT_FALSE(CrossingNear(s, x, y, v.depth * (1 - 1e-4), 1e-5 * v.depth));
        }
    EXPECT_GT(checked, 200);
}

TEST(InsideCheck, SeesEachObjectOfASplitUnion) {
    // The camera inside a big sphere; the small one inside it is a crossing although the union's
    // inside does not change there.
    RenderScene s = Scene(R"(  - union:
      - sphere: { center: [0, 0, 0], radius: 20 }
      - sphere: { center: [0, 0, 0], radius: 1 }
)");
    const Verdict v = Retrace(s, kW / 2, kH / 2);
    ASSERT_TRUE(v.hit);
    EXPECT_LT(v.depth, 6);
    EXPECT_TRUE(CrossingNear(s, kW / 2, kH / 2, v.depth, 1e-9 * v.depth));
}

TEST(InsideCheck, NormalFromCrossingsOfNeighbouringRays) {
    RenderScene s = Scene(R"(  - sphere: { center: [0, 0, 0], radius: 1 }
  - box: { corner1: [1.2, -1, -1], corner2: [2.2, 1, 1] }
    transform: [ { rotate: [20, 30, 0] } ]
)");
    int checked = 0;
    for (int y = 0; y < kH; y += 3)
        for (int x = 0; x < kW; x += 3) {
            const Verdict v = Retrace(s, x, y);
            if (!v.hit || v.onSilhouette) continue;
            const auto n = NormalFromInside(s, x, y, v, 0.01);
            if (!n) continue;
            ++checked;
            // The renderer's exact normal, to far better than compare's 0.1 degree.
            const double angle = Degrees(std::acos(std::clamp(Dot(*n, v.normal), -1.0, 1.0)));
            EXPECT_LT(angle, 1e-3) << x << " " << y;
        }
    EXPECT_GT(checked, 50);
}

TEST(InsideCheck, NoNormalWhereTheHitIsFarFromTheSurface) {
    RenderScene s = Scene("  - sphere: { center: [0, 0, 0], radius: 1 }\n");
    Verdict v = Retrace(s, kW / 2, kH / 2);
    ASSERT_TRUE(v.hit);
    v.depth *= 1.01;  // inside the sphere, far from its surface at this scale
    EXPECT_FALSE(NormalFromInside(s, kW / 2, kH / 2, v, 0.01));
}

}  // namespace
}  // namespace zs
