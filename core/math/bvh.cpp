#include "core/math/bvh.h"

#include <algorithm>

namespace zs {

namespace {

constexpr int kMaxBins = 32;

double HalfArea(const Bounds3 &b) {
    if (b.IsEmpty()) return 0;
    Vec3 d = b.Diagonal();
    return d.x * d.y + d.y * d.z + d.z * d.x;
}

int WidestAxis(const Vec3 &e) { return e.x > e.y ? (e.x > e.z ? 0 : 2) : (e.y > e.z ? 1 : 2); }

struct Item {
    Bounds3 bounds;
    Point3 centroid;
    int index;
};

class Builder {
  public:
    Builder(std::vector<Item> &items, const BvhOptions &opt, Bvh &out)
        : items_(items), opt_(opt), out_(out) {}

    int Build(int first, int count, int depth) {
        const int index = int(out_.nodes.size());
        out_.nodes.emplace_back();
        out_.depth = std::max(out_.depth, depth);
        Bounds3 bounds, centroids;
        for (int i = first; i < first + count; ++i) {
            bounds = Union(bounds, items_[i].bounds);
            centroids = Union(centroids, items_[i].centroid);
        }
        out_.nodes[index].bounds = bounds;
        if (count <= opt_.maxLeaf) {
            out_.nodes[index].first = first;
            out_.nodes[index].count = count;
            return index;
        }
        const int widest = WidestAxis(centroids.Diagonal());
        int axis = widest, mid = -1;
        if (opt_.bins > 0 && depth < opt_.sahDepth)
            mid = SahSplit(first, count, centroids, widest, &axis);
        if (mid <= first || mid >= first + count) {
            // All centroids in one bin, too deep, or median splits asked: halve the count
            // along the widest centroid axis.
            axis = widest;
            mid = first + count / 2;
            std::nth_element(items_.begin() + first, items_.begin() + mid,
                             items_.begin() + first + count, [axis](const Item &a, const Item &b) {
                                 return a.centroid[axis] < b.centroid[axis];
                             });
        }
        out_.nodes[index].axis = axis;
        Build(first, mid - first, depth + 1);
        const int second = Build(mid, first + count - mid, depth + 1);
        out_.nodes[index].secondChild = second;
        return index;
    }

  private:
    // Partitions [first, first + count) at the binned split of least cost (count × half area on
    // each side), over the axes the options allow; returns the middle, or -1 if there is none.
    int SahSplit(int first, int count, const Bounds3 &centroids, int widest, int *axisOut) {
        const int bins = std::min(opt_.bins, kMaxBins);
        int binCount[kMaxBins], rightCount[kMaxBins];
        Bounds3 binBounds[kMaxBins];
        double rightCost[kMaxBins];
        double bestCost = kInf;
        int bestAxis = -1, bestSplit = -1;  // split after bin bestSplit
        for (int a = 0; a < 3; ++a) {
            if (!opt_.allAxes && a != widest) continue;
            const double lo = centroids.pMin[a], extent = centroids.pMax[a] - lo;
            if (!(extent > 0)) continue;
            const double scale = bins / extent;
            std::fill(binCount, binCount + bins, 0);
            std::fill(binBounds, binBounds + bins, Bounds3());
            for (int i = first; i < first + count; ++i) {
                const int k = std::min(bins - 1, int((items_[i].centroid[a] - lo) * scale));
                ++binCount[k];
                binBounds[k] = Union(binBounds[k], items_[i].bounds);
            }
            Bounds3 acc;
            int n = 0;
            for (int s = bins - 1; s > 0; --s) {
                acc = Union(acc, binBounds[s]);
                n += binCount[s];
                rightCost[s - 1] = n * HalfArea(acc);
                rightCount[s - 1] = n;
            }
            acc = Bounds3();
            n = 0;
            for (int s = 0; s < bins - 1; ++s) {
                acc = Union(acc, binBounds[s]);
                n += binCount[s];
                if (n == 0 || rightCount[s] == 0) continue;
                const double cost = n * HalfArea(acc) + rightCost[s];
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = a;
                    bestSplit = s;
                }
            }
        }
        if (bestAxis < 0) return -1;
        const double lo = centroids.pMin[bestAxis];
        const double scale = bins / (centroids.pMax[bestAxis] - lo);  // as when binned above
        auto mid = std::partition(
            items_.begin() + first, items_.begin() + first + count, [&](const Item &it) {
                return std::min(bins - 1, int((it.centroid[bestAxis] - lo) * scale)) <= bestSplit;
            });
        *axisOut = bestAxis;
        return int(mid - items_.begin());
    }

    std::vector<Item> &items_;
    const BvhOptions &opt_;
    Bvh &out_;
};

}  // namespace

Bvh BuildBvh(const std::vector<Bounds3> &boxes, const BvhOptions &options) {
    Bvh bvh;
    if (boxes.empty()) return bvh;
    std::vector<Item> items;
    items.reserve(boxes.size());
    for (size_t i = 0; i < boxes.size(); ++i)
        items.push_back({boxes[i], boxes[i].Centroid(), int(i)});
    bvh.nodes.reserve(2 * boxes.size());
    Builder(items, options, bvh).Build(0, int(items.size()), 0);
    bvh.order.reserve(items.size());
    for (const Item &it : items) bvh.order.push_back(it.index);
    return bvh;
}

}  // namespace zs
