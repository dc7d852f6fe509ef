// The accuracy knob: the scene's and each object's target error reach the leaves in their object
// space (through CSG, divided by the transform's stretch), and the interval tracer's hits are
// within it; 0 stays full precision.
#include <gtest/gtest.h>

#include <cmath>

#include "core/build/build.h"
#include "core/shapes/csg.h"
#include "importers/native/native_importer.h"

namespace zs {
namespace {

const ObjectShape *AsLeaf(const Shape *s) { return dynamic_cast<const ObjectShape *>(s); }

TEST(Accuracy, ReachesLeavesInObjectSpace) {
    SceneDesc scene = ParseNativeScene(R"(zeroset: 1
settings: { accuracy: 1e-3 }
objects:
  - sphere: { radius: 1 }
  - sphere: { radius: 1 }
    accuracy: 0
  - sphere: { radius: 1 }
    accuracy: 0.02
    transform: [ { scale: 4 } ]
  - union:
      - sphere: { radius: 1 }
      - sphere: { radius: 1 }
        accuracy: 1e-5
    accuracy: 1e-4
)",
                                       "accuracy_test.yaml");
    EXPECT_EQ(scene.settings.accuracy, 1e-3);
    BuiltObjects built = BuildObjects(scene, "auto");
    ASSERT_EQ(built.shapes.size(), 4u);
    EXPECT_EQ(AsLeaf(built.shapes[0].get())->Accuracy(), 1e-3);
    EXPECT_EQ(AsLeaf(built.shapes[1].get())->Accuracy(), 0);
    // Uniform scale 4 stretches by 4.
    EXPECT_DOUBLE_EQ(AsLeaf(built.shapes[2].get())->Accuracy(), 0.02 / 4);
    const auto *u = dynamic_cast<const Csg *>(built.shapes[3].get());
    ASSERT_TRUE(u);
    ASSERT_EQ(u->Children().size(), 2u);
    EXPECT_EQ(AsLeaf(u->Children()[0].get())->Accuracy(), 1e-4);
    EXPECT_EQ(AsLeaf(u->Children()[1].get())->Accuracy(), 1e-5);
}

TEST(Accuracy, RejectsNegativeWithLocation) {
    try {
        ParseNativeScene("zeroset: 1\nobjects:\n  - sphere: { radius: 1 }\n    accuracy: -1\n",
                         "bad.yaml");
        FAIL() << "accepted a negative accuracy";
    } catch (const SceneError &e) {
        EXPECT_NE(std::string(e.what()).find("bad.yaml:4:15"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("accuracy"), std::string::npos) << e.what();
    }
}

// An isosurface sphere |p| = 1 hit from z = -5 at offsets x: t = 5 − √(1 − x²) exactly.
TEST(Accuracy, IsosurfaceHitsWithinTheTolerance) {
    for (double acc : {0.0, 1e-9, 1e-6, 1e-3, 1e-2}) {
        SceneDesc scene = ParseNativeScene(R"(zeroset: 1
objects:
  - isosurface: { function: "x^2 + y^2 + z^2 - 1", contained_by: [[-2,-2,-2],[2,2,2]] }
)",
                                           "iso.yaml");
        scene.settings.accuracy = acc;
        BuiltObjects built = BuildObjects(scene, "auto");
        double worst = 0;
        for (int i = 0; i < 200; ++i) {
            double x = -0.99 + 1.98 * i / 199;
            Ray r{{x, 0, -5}, {0, 0, 1}};
            auto h = built.shapes[0]->Intersect(r, 0, kInf);
            ASSERT_TRUE(h) << acc << " " << x;
            worst = std::max(worst, std::abs(h->t - (5 - std::sqrt(1 - x * x))));
        }
        if (acc == 0)
            EXPECT_LE(worst, 1e-13);
        else
            EXPECT_LE(worst, acc) << acc;
    }
}

}  // namespace
}  // namespace zs
