#include "core/model/blob_desc.h"

#include <cmath>

#include "core/format.h"
#include "core/model/scene.h"

namespace zs {

namespace {

FileLoc At(const FileLoc &obj, int line, int column) {
    if (line <= 0) return obj;
    return {obj.file, line, column};
}

bool Finite(const Vec3 &v) { return IsFinite(v); }

void CheckComponent(const BlobComponentDesc &c, BlobKernel kernel, const FileLoc &objLoc) {
    FileLoc loc = At(objLoc, c.line, c.column);
    using T = BlobComponentDesc::Type;
    if (!Finite(c.a) || !Finite(c.b) || !Finite(c.c) || !Finite(c.size) || !Finite(c.rotate))
        throw SceneError(loc, "blob component has a non-finite value");
    if (kernel != BlobKernel::InverseSquare && !(c.radius > 0 && std::isfinite(c.radius)))
        throw SceneError(loc, "blob component radius must be > 0, got " + FormatDouble(c.radius));
    if (!(c.strength != 0) || !std::isfinite(c.strength))
        throw SceneError(
            loc, "blob component strength must be non-zero, got " + FormatDouble(c.strength));
    if (c.type == T::Segment && c.a == c.b)
        throw SceneError(loc, "blob segment has equal ends (use a point)");
    if (c.type == T::Triangle) {
        Vec3 n = Cross(c.b - c.a, c.c - c.a);
        if (!(Length(n) > 1e-12 * (LengthSquared(c.b - c.a) + LengthSquared(c.c - c.a))))
            throw SceneError(loc, "blob triangle is degenerate (its corners are collinear)");
    }
    if (c.type == T::Ellipsoid && !(c.size.x > 0 && c.size.y > 0 && c.size.z > 0))
        throw SceneError(loc, "blob ellipsoid size must be > 0 on every axis");
    if ((c.type == T::Plane || c.type == T::Cube) &&
        !(c.size.x >= 0 && c.size.y >= 0 && c.size.z >= 0))
        throw SceneError(loc, "blob plane/cube size must be >= 0");
}

void CheckThreshold(double t, BlobKernel k, const FileLoc &loc) {
    (void)k;
    // Every kernel is zero far away: a threshold <= 0 would make all of space inside.
    if (!(t > 0) || !std::isfinite(t))
        throw SceneError(loc, "blob threshold must be > 0, got " + FormatDouble(t));
}

}  // namespace

const char *BlobKernelName(BlobKernel k) {
    switch (k) {
        case BlobKernel::Pov:
            return "pov";
        case BlobKernel::Blender:
            return "blender";
        case BlobKernel::Wyvill:
            return "wyvill";
        case BlobKernel::Nishimura:
            return "nishimura";
        case BlobKernel::Gaussian:
            return "gaussian";
        case BlobKernel::InverseSquare:
            return "inverse_square";
    }
    return "?";
}

bool KernelHasFiniteSupport(BlobKernel k) {
    return k != BlobKernel::Gaussian && k != BlobKernel::InverseSquare;
}

bool KernelIsPolynomialInR2(BlobKernel k) {
    return k == BlobKernel::Pov || k == BlobKernel::Blender || k == BlobKernel::Wyvill;
}

Vec3 EvalTrack(const BlobTrackDesc &tr, double time) {
    const size_t n = tr.times.size();
    if (n == 0) return {};
    if (time <= tr.times[0]) return tr.values[0];
    if (time >= tr.times[n - 1]) return tr.values[n - 1];
    size_t i = 1;
    while (i < n && tr.times[i] < time) ++i;
    double t0 = tr.times[i - 1], t1 = tr.times[i];
    double u = t1 > t0 ? (time - t0) / (t1 - t0) : 1;
    if (tr.interp == BlobTrackDesc::Interp::Smooth) u = u * u * (3 - 2 * u);
    return tr.values[i - 1] + (tr.values[i] - tr.values[i - 1]) * u;
}

BlobDesc BlobAtTime(const BlobDesc &blob, double time) {
    BlobDesc b = blob;
    using P = BlobTrackDesc::Param;
    for (const BlobTrackDesc &tr : blob.tracks) {
        Vec3 v = EvalTrack(tr, time);
        if (tr.param == P::Threshold) {
            b.threshold = v.x;
            continue;
        }
        if (tr.component < 0 || size_t(tr.component) >= b.components.size()) continue;
        BlobComponentDesc &c = b.components[size_t(tr.component)];
        switch (tr.param) {
            case P::Position:
                c.a = v;
                break;
            case P::PositionB:
                c.b = v;
                break;
            case P::PositionC:
                c.c = v;
                break;
            case P::Radius:
                c.radius = v.x;
                break;
            case P::Strength:
                c.strength = v.x;
                break;
            case P::Threshold:
                break;
        }
    }
    b.tracks.clear();
    return b;
}

void ValidateBlob(const BlobDesc &blob, const FileLoc &objLoc) {
    CheckThreshold(blob.threshold, blob.kernel, objLoc);
    if (blob.components.empty())
        throw SceneError(objLoc, "blob has an empty skeleton (no components)");
    for (const BlobComponentDesc &c : blob.components) CheckComponent(c, blob.kernel, objLoc);
    for (const BlobTrackDesc &tr : blob.tracks) {
        FileLoc loc = At(objLoc, tr.line, tr.column);
        if (tr.times.empty() || tr.times.size() != tr.values.size())
            throw SceneError(loc, "animation track needs as many values as times (at least one)");
        for (size_t i = 1; i < tr.times.size(); ++i)
            if (!(tr.times[i] > tr.times[i - 1]))
                throw SceneError(loc, "animation key times must increase");
        if (tr.param != BlobTrackDesc::Param::Threshold &&
            (tr.component < 0 || size_t(tr.component) >= blob.components.size()))
            throw SceneError(loc, "animation track names component " +
                                      std::to_string(tr.component) + ", but the blob has " +
                                      std::to_string(blob.components.size()));
        for (const Vec3 &v : tr.values) {
            if (!Finite(v)) throw SceneError(loc, "animation value is not finite");
            switch (tr.param) {
                case BlobTrackDesc::Param::Radius:
                    if (!(v.x > 0)) throw SceneError(loc, "animated radius must be > 0");
                    break;
                case BlobTrackDesc::Param::Threshold:
                    CheckThreshold(v.x, blob.kernel, loc);
                    break;
                case BlobTrackDesc::Param::Strength:
                    if (v.x == 0) throw SceneError(loc, "animated strength must be non-zero");
                    break;
                default:
                    break;
            }
        }
    }
}

namespace {
void CheckNode(const BlobTreeNodeDesc &n, BlobKernel k, const FileLoc &objLoc) {
    FileLoc loc = At(objLoc, n.line, n.column);
    if (n.op == BlobTreeNodeDesc::Op::Leaf) {
        CheckComponent(n.leaf, k, objLoc);
        return;
    }
    if (n.children.empty()) throw SceneError(loc, "blob tree node has no children");
    for (const BlobTreeNodeDesc &c : n.children) CheckNode(c, k, objLoc);
}
}  // namespace

void ValidateBlobTree(const BlobTreeDesc &tree, const FileLoc &objLoc) {
    CheckThreshold(tree.threshold, tree.kernel, objLoc);
    CheckNode(tree.root, tree.kernel, objLoc);
}

}  // namespace zs
