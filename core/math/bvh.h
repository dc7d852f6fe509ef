// The one bounding volume hierarchy builder, shared by the scene's aggregate, triangle meshes
// and blobs. Binned surface-area heuristic (Wald, "On fast construction of SAH-based bounding
// volume hierarchies", IEEE RT 2007) or median splits, as each user's options ask:
//   aggregate  16 bins on the widest centroid axis, leaves of 2 (a shape test costs a ray
//              polynomial and a root search, far more than a box test)
//   mesh       12 bins on each axis, leaves of 4 (converted to 32-byte float nodes)
//   blob       median splits, leaves of 4 (the components' supports are alike in size)
// Nodes are in depth-first order: an interior node's first child follows it and its second is
// at `secondChild`. The depth is at most sahDepth + 32 (past sahDepth every split halves the
// count), so a traversal stack of kBvhStackSize entries always suffices.
#pragma once

#include <vector>

#include "core/math/vecmath.h"

namespace zs {

struct BvhOptions {
    int maxLeaf = 4;       // leaves hold at most this many items
    int bins = 0;          // SAH bins (at most 32); 0: median splits only
    bool allAxes = false;  // SAH over the three axes (else the widest centroid axis only)
    int sahDepth = 64;     // deeper than this: median splits
};

struct BvhNode {
    Bounds3 bounds;
    int first = 0, count = 0;  // leaf (count > 0): Bvh::order[first, first + count)
    int secondChild = -1;      // interior: the first child follows this node
    int axis = 0;              // interior: the split axis (near child first along it)
};

struct Bvh {
    std::vector<BvhNode> nodes;  // the root is nodes[0]; empty when there are no items
    std::vector<int> order;      // the items' indices in leaf order
    int depth = 0;               // of the deepest leaf (the root is depth 0)
};

constexpr int kBvhStackSize = 128;

// A hierarchy over `boxes` (non-empty and finite); item i is boxes[i].
Bvh BuildBvh(const std::vector<Bounds3> &boxes, const BvhOptions &options);

// Depth first over `nodes` (BuildBvh's layout) from the root: enter(node) says whether to go into
// a node (its box meets the ray, holds the point, ...); leaf(node) handles a leaf and returns true
// to stop; secondFirst(node) says whether an interior node's second child is visited first (the
// nearer one along the ray, say).
template <typename Enter, typename Leaf, typename SecondFirst>
void TraverseBvh(const std::vector<BvhNode> &nodes, Enter &&enter, Leaf &&leaf,
                 SecondFirst &&secondFirst) {
    if (nodes.empty()) return;
    int stack[kBvhStackSize], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int index = stack[--top];
        const BvhNode &node = nodes[size_t(index)];
        if (!enter(node)) continue;
        if (node.count > 0) {
            if (leaf(node)) return;
        } else if (secondFirst(node)) {  // the depth bound above keeps top < kBvhStackSize
            stack[top++] = index + 1;
            stack[top++] = node.secondChild;
        } else {
            stack[top++] = node.secondChild;
            stack[top++] = index + 1;
        }
    }
}

}  // namespace zs
