// The BVH: its nearest hit and its any-hit answer are the brute-force ones over every shape, and
// its depth stays bounded on degenerate input (every centroid equal, all on one line).
#include "core/render/aggregate.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "core/shapes/plane.h"
#include "core/shapes/sphere.h"
#include "core/solvers/root_solver.h"

namespace zs {
namespace {

struct Spheres {
    std::vector<std::unique_ptr<Shape>> owned;
    std::vector<const Shape *> shapes;
    void Add(const Point3 &c, double r) {
        owned.push_back(
            std::make_unique<Sphere>(Transform(), nullptr, &GetRootSolver("auto"), c, r));
        shapes.push_back(owned.back().get());
    }
};

std::optional<ShapeHit> BruteForce(const std::vector<const Shape *> &shapes, const Ray &r) {
    std::optional<ShapeHit> best;
    double tMax = kInf;
    for (const Shape *s : shapes)
        if (auto h = s->Intersect(r, 0, tMax)) {
            best = h;
            tMax = h->t;
        }
    return best;
}

TEST(Aggregate, NearestAndAnyHitAgreeWithBruteForce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-10, 10), rad(0.05, 1.5);
    Spheres s;
    for (int i = 0; i < 3000; ++i) s.Add({u(rng), u(rng), u(rng)}, rad(rng));
    Aggregate bvh(s.shapes);
    EXPECT_EQ(bvh.ShapeCount(), 3000u);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
        Ray r{{u(rng) * 2, u(rng) * 2, u(rng) * 2}, {u(rng), u(rng), u(rng)}};
        auto a = bvh.Intersect(r, 0, kInf);
        auto b = BruteForce(s.shapes, r);
        ASSERT_EQ(a.has_value(), b.has_value()) << i;
        if (!a) continue;
        ++hits;
        EXPECT_EQ(a->t, b->t) << i;
        EXPECT_EQ(a->leaf, b->leaf) << i;
        // Occluded before the hit: no; just past it: yes.
        EXPECT_FALSE(bvh.Occluded(r, 0, a->t * (1 - 1e-9))) << i;
        EXPECT_TRUE(bvh.Occluded(r, 0, a->t * (1 + 1e-9))) << i;
    }
    EXPECT_GT(hits, 500);
}

TEST(Aggregate, AxisParallelRaysAndUnboundedShapes) {
    Spheres s;
    for (int i = 0; i < 50; ++i) s.Add({double(i), 0, 0}, 0.4);
    auto plane =
        std::make_unique<Plane>(Transform(), nullptr, &GetRootSolver("auto"), Vec3(0, 1, 0), -1.0);
    std::vector<const Shape *> shapes = s.shapes;
    shapes.push_back(plane.get());
    Aggregate bvh(shapes);
    // Along +x through every centre: the first sphere's near side.
    auto h = bvh.Intersect({{-5, 0, 0}, {1, 0, 0}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_DOUBLE_EQ(h->t, 4.6);
    // Down the y axis onto sphere 10 from above; upwards, nothing.
    h = bvh.Intersect({{10, 5, 0}, {0, -1, 0}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_DOUBLE_EQ(h->t, 4.6);
    EXPECT_FALSE(bvh.Intersect({{10, 5, 0}, {0, 1, 0}}, 0, kInf));
    // Between the spheres, down onto the plane.
    h = bvh.Intersect({{10.5, 5, 0}, {0, -1, 0}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->leaf, plane.get());
    EXPECT_DOUBLE_EQ(h->t, 6);
}

TEST(Aggregate, DepthStaysBoundedOnDegenerateInput) {
    Spheres same, line;
    for (int i = 0; i < 20000; ++i) {
        same.Add({1, 2, 3}, 1 + 1e-4 * i);               // one centroid for all
        line.Add({std::ldexp(1.0, i % 60), 0, 0}, 0.5);  // centroids spread over 18 decades
    }
    Aggregate a(same.shapes), b(line.shapes);
    EXPECT_LE(a.Depth(), 40 + 16);
    EXPECT_LE(b.Depth(), 40 + 16);
    // Every shape is still found.
    auto h = a.Intersect({{1, 2, -100}, {0, 0, 1}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 100 + 3 - (1 + 1e-4 * 19999), 1e-9);  // the largest one
}

}  // namespace
}  // namespace zs
