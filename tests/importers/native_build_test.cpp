// Loaded scenes build into shapes that mean what docs/scene-format.md says.
#include <gtest/gtest.h>

#include "core/build/build.h"
#include "importers/native/native_importer.h"

namespace zs {

TEST(NativeImporterBuild, TransformOrderReachesTheShapes) {
    SceneDesc s = ParseNativeScene(R"(zeroset: 1
objects:
  - sphere: {radius: 0.5}
    transform: [{translate: [1, 0, 0]}, {rotate: [0, 0, 90]}]
  - sphere: {radius: 0.5}
    transform: [{rotate: [0, 0, 90]}, {translate: [1, 0, 0]}]
)",
                                   "t.yaml");
    BuiltObjects built = BuildObjects(s, "");
    ASSERT_EQ(built.shapes.size(), 2u);
    // Translate then rotate: the centre goes to <1,0,0>, then turns to <0,1,0> (POV-Ray's order).
    EXPECT_TRUE(built.shapes[0]->Inside({0, 1, 0}));
    EXPECT_FALSE(built.shapes[0]->Inside({1, 0, 0}));
    EXPECT_TRUE(built.shapes[1]->Inside({1, 0, 0}));
    EXPECT_FALSE(built.shapes[1]->Inside({0, 1, 0}));
}

TEST(NativeImporterBuild, NamedQuadricsAndCsgBuild) {
    SceneDesc s = ParseNativeScene(R"(zeroset: 1
objects:
  - intersection:
      - cylinder: {radius: 0.5}
      - box: [[-1, -1, -1], [1, 1, 1]]
  - difference:
      - sphere: {radius: 1}
      - sphere: {radius: 0.5}
    inverse: true
)",
                                   "t.yaml");
    BuiltObjects built = BuildObjects(s, "");
    ASSERT_EQ(built.shapes.size(), 2u);
    EXPECT_TRUE(built.shapes[0]->Inside({0.2, 0.9, 0}));
    EXPECT_FALSE(built.shapes[0]->Inside({0.6, 0, 0}));   // outside the cylinder
    EXPECT_FALSE(built.shapes[0]->Inside({0, 1.5, 0}));   // outside the box
    EXPECT_TRUE(built.shapes[1]->Inside({0, 0, 0}));      // inverted hollow ball: the hole
    EXPECT_FALSE(built.shapes[1]->Inside({0.75, 0, 0}));  // the shell
    EXPECT_TRUE(built.shapes[1]->Inside({2, 0, 0}));
}

}  // namespace zs
