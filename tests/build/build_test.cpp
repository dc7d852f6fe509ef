#include "core/build/build.h"

#include <gtest/gtest.h>

#include "core/shapes/csg.h"
#include "core/solvers/root_solver.h"

namespace zs {
namespace {

TransformOp Translate(Vec3 v) {
    TransformOp op;
    op.kind = TransformOp::Kind::Translate;
    op.v = v;
    return op;
}

TransformOp Scale(Vec3 v) {
    TransformOp op;
    op.kind = TransformOp::Kind::Scale;
    op.v = v;
    return op;
}

ObjectDesc SphereObj(Point3 c, double r) {
    ObjectDesc o;
    o.shape = SphereDesc{c, r};
    return o;
}

const ObjectShape *AsLeaf(const Shape *s) { return dynamic_cast<const ObjectShape *>(s); }

TEST(BuildObjects, TransformsMaterialsSolvers) {
    SceneDesc scene;
    Material gold;
    gold.color = {0.9, 0.6, 0.1};
    gold.phong = 0.8;

    // A sphere scaled then translated: the order written is the order applied.
    ObjectDesc s = SphereObj({0, 0, 0}, 1);
    s.transform.ops = {Scale({2, 2, 2}), Translate({0, 0, 10})};
    s.solver = "sturm";
    scene.objects.push_back(s);

    // A union with a material; one child has its own, one inherits; the child's transform applies
    // before the parent's.
    CsgDesc u;
    u.op = CsgDesc::Op::Union;
    ObjectDesc c1 = SphereObj({0, 0, 0}, 0.5);
    c1.transform.ops = {Translate({1, 0, 0})};
    ObjectDesc c2 = SphereObj({0, 0, 0}, 0.5);
    Material red;
    red.color = {1, 0, 0};
    c2.material = red;
    ObjectDesc torusChild;
    torusChild.shape = TorusDesc{1, 0.2, TorusDesc::Sheets::Outer};
    torusChild.solver = "laguerre";
    u.children = {c1, c2, torusChild};
    ObjectDesc uo;
    uo.shape = u;
    uo.material = gold;
    uo.transform.ops = {Translate({0, 5, 0})};
    scene.objects.push_back(uo);

    // No material anywhere.
    scene.objects.push_back(SphereObj({0, -5, 0}, 1));

    BuiltObjects b = BuildObjects(scene, "closed-form");
    ASSERT_EQ(b.shapes.size(), 3u);

    // 1: radius 2 at z = 10.
    auto h = b.shapes[0]->Intersect({{0, 0, 0}, {0, 0, 1}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 8, 1e-12);
    const ObjectShape *leaf0 = AsLeaf(b.shapes[0].get());
    ASSERT_TRUE(leaf0);
    EXPECT_EQ(leaf0->Solver()->Name(), "sturm");
    EXPECT_EQ(*leaf0->GetMaterial(), Material{});

    // 2: children at (1, 5, 0) and (0, 5, 0).
    const auto *csg = dynamic_cast<const Csg *>(b.shapes[1].get());
    ASSERT_TRUE(csg);
    ASSERT_EQ(csg->Children().size(), 3u);
    EXPECT_TRUE(csg->Inside({1.4, 5, 0}));
    EXPECT_TRUE(csg->Children()[0]->Inside({1.4, 5, 0}));
    EXPECT_FALSE(csg->Children()[1]->Inside({1.4, 5, 0}));
    const ObjectShape *k0 = AsLeaf(csg->Children()[0].get());
    const ObjectShape *k1 = AsLeaf(csg->Children()[1].get());
    const ObjectShape *k2 = AsLeaf(csg->Children()[2].get());
    ASSERT_TRUE(k0 && k1 && k2);
    EXPECT_EQ(*k0->GetMaterial(), gold);
    EXPECT_EQ(*k1->GetMaterial(), red);
    EXPECT_EQ(*k2->GetMaterial(), gold);
    EXPECT_EQ(k0->Solver()->Name(), "closed-form");
    EXPECT_EQ(k2->Solver()->Name(), "laguerre");
    auto ht = csg->Intersect({{-5, 5, 0}, {1, 0, 0}}, 0, kInf);
    ASSERT_TRUE(ht);
    EXPECT_NEAR(ht->t, 5 - 1.2, 1e-9);  // the torus's outer rim at x = -1.2

    // 3: the default material.
    EXPECT_EQ(*AsLeaf(b.shapes[2].get())->GetMaterial(), Material{});

    // "" means auto.
    BuiltObjects b2 = BuildObjects(scene, "");
    const auto *csg2 = dynamic_cast<const Csg *>(b2.shapes[1].get());
    EXPECT_EQ(AsLeaf(csg2->Children()[0].get())->Solver()->Name(), "auto");
}

TEST(BuildObjects, ClippedBoundedInverse) {
    SceneDesc scene;
    // A poly plane z = 0 (unbounded) bounded by a unit box, moved to z = 3.
    ObjectDesc p;
    PolyDesc pd;
    pd.degree = 1;
    pd.terms = {{0, 0, 1, 1}};
    p.shape = pd;
    ObjectDesc box;
    box.shape = BoxDesc{{-1, -1, -1}, {1, 1, 1}};
    p.boundedBy = std::make_shared<ObjectDesc>(box);
    p.transform.ops = {Translate({0, 0, 3})};
    scene.objects.push_back(p);
    // A sphere clipped by a half-space, then inverted.
    ObjectDesc s = SphereObj({0, 0, 0}, 1);
    ObjectDesc half;
    half.shape = PlaneDesc{{0, 1, 0}, 0};
    s.clippedBy = std::make_shared<ObjectDesc>(half);
    s.inverse = true;
    scene.objects.push_back(s);

    BuiltObjects b = BuildObjects(scene, "auto");
    ASSERT_EQ(b.shapes.size(), 2u);
    auto h = b.shapes[0]->Intersect({{0.5, 0.5, -5}, {0, 0, 1}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 8, 1e-12);
    // Outside the bound (which moved with the object): no hit.
    EXPECT_FALSE(b.shapes[0]->Intersect({{1.5, 0, -5}, {0, 0, 1}}, 0, kInf).has_value());
    EXPECT_TRUE(dynamic_cast<const Inverted *>(b.shapes[1].get()));
    EXPECT_TRUE(b.shapes[1]->Inside({0, 0.5, 0}));    // outside the clipped half-ball
    EXPECT_FALSE(b.shapes[1]->Inside({0, -0.5, 0}));  // inside it
    auto hs = b.shapes[1]->Intersect({{0, 5, 0}, {0, -1, 0}}, 0, kInf);
    ASSERT_TRUE(hs);
    EXPECT_NEAR(hs->t, 6, 1e-12);  // the upper cap is clipped away
}

}  // namespace
}  // namespace zs
