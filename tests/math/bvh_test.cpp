// The shared BVH builder: every item in exactly one leaf, boxes that hold what is below them,
// the depth bound the traversals' fixed stacks rely on, and the three users' options.
#include "core/math/bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace zs {
namespace {

bool Contains(const Bounds3 &outer, const Bounds3 &inner) {
    return outer.pMin.x <= inner.pMin.x && outer.pMin.y <= inner.pMin.y &&
           outer.pMin.z <= inner.pMin.z && outer.pMax.x >= inner.pMax.x &&
           outer.pMax.y >= inner.pMax.y && outer.pMax.z >= inner.pMax.z;
}

// Walks the tree from `index`; checks the layout and returns the deepest leaf's depth.
int Check(const Bvh &bvh, const std::vector<Bounds3> &boxes, const BvhOptions &opt, int index,
          int depth, std::vector<int> &seen) {
    const BvhNode &n = bvh.nodes[size_t(index)];
    if (n.count > 0) {
        EXPECT_LE(n.count, opt.maxLeaf);
        for (int i = n.first; i < n.first + n.count; ++i) {
            const int item = bvh.order[size_t(i)];
            ++seen[size_t(item)];
            EXPECT_TRUE(Contains(n.bounds, boxes[size_t(item)])) << "leaf " << index;
        }
        return depth;
    }
    EXPECT_GT(n.secondChild, index + 1);
    EXPECT_TRUE(Contains(n.bounds, bvh.nodes[size_t(index + 1)].bounds));
    EXPECT_TRUE(Contains(n.bounds, bvh.nodes[size_t(n.secondChild)].bounds));
    return std::max(Check(bvh, boxes, opt, index + 1, depth + 1, seen),
                    Check(bvh, boxes, opt, n.secondChild, depth + 1, seen));
}

void CheckAll(const std::vector<Bounds3> &boxes, const BvhOptions &opt) {
    const Bvh bvh = BuildBvh(boxes, opt);
    ASSERT_FALSE(bvh.nodes.empty());
    ASSERT_EQ(bvh.order.size(), boxes.size());
    std::vector<int> seen(boxes.size(), 0);
    const int depth = Check(bvh, boxes, opt, 0, 0, seen);
    EXPECT_EQ(depth, bvh.depth);
    EXPECT_LE(bvh.depth, opt.sahDepth + 32);
    EXPECT_LT(bvh.depth + 2, kBvhStackSize);
    for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "item " << i;
}

std::vector<Bounds3> RandomBoxes(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-100, 100), size(0, 3);
    std::vector<Bounds3> boxes;
    for (int i = 0; i < n; ++i) {
        Point3 p{pos(rng), pos(rng), pos(rng)};
        boxes.emplace_back(p, p + Vec3{size(rng), size(rng), size(rng)});
    }
    return boxes;
}

const BvhOptions kAggregate{2, 16, false, 40}, kMesh{4, 12, true, 64}, kBlob{4, 0, false, 0};

TEST(Bvh, EveryItemInOneLeafUnderBoxesThatHoldIt) {
    for (const BvhOptions &opt : {kAggregate, kMesh, kBlob})
        for (int n : {1, 2, 3, 5, 17, 1000}) CheckAll(RandomBoxes(n, unsigned(n)), opt);
}

TEST(Bvh, CoincidentItemsSplitAtTheMedian) {
    // No SAH split separates equal centroids: the builder halves the count, so the depth is
    // that of a balanced tree and stays within the stack.
    std::vector<Bounds3> same(5000, Bounds3(Point3{1, 2, 3}, Point3{2, 3, 4}));
    for (const BvhOptions &opt : {kAggregate, kMesh, kBlob}) {
        CheckAll(same, opt);
        const Bvh bvh = BuildBvh(same, opt);
        EXPECT_LE(bvh.depth, int(std::ceil(std::log2(5000.0 / opt.maxLeaf))) + 1);
    }
}

TEST(Bvh, ASkewedSceneStaysWithinTheDepthBound) {
    // Boxes at 2^-k: each SAH split peels off a few, so depth grows until the median takes over.
    std::vector<Bounds3> boxes;
    for (int k = 0; k < 3000; ++k) {
        const double x = std::ldexp(1.0, -(k % 1000)) + k * 1e-300;
        boxes.emplace_back(Point3{x, 0, 0}, Point3{x * 1.5, 1, 1});
    }
    for (const BvhOptions &opt : {kAggregate, kMesh}) CheckAll(boxes, opt);
}

TEST(Bvh, TheSahSplitSeparatesTwoClusters) {
    // Two tight clusters far apart along y: the root's split must put each in its own child.
    std::vector<Bounds3> boxes;
    for (int i = 0; i < 20; ++i) {
        const double y = i < 10 ? 0 : 1000;
        boxes.emplace_back(Point3{double(i % 10), y, 0}, Point3{i % 10 + 0.5, y + 0.5, 0.5});
    }
    const Bvh bvh = BuildBvh(boxes, kMesh);
    ASSERT_GT(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].axis, 1);
    EXPECT_LT(bvh.nodes[1].bounds.pMax.y, 1);
    EXPECT_GT(bvh.nodes[size_t(bvh.nodes[0].secondChild)].bounds.pMin.y, 999);
}

TEST(Bvh, NoItemsNoNodes) {
    const Bvh bvh = BuildBvh({}, kMesh);
    EXPECT_TRUE(bvh.nodes.empty());
    EXPECT_TRUE(bvh.order.empty());
}

}  // namespace
}  // namespace zs
