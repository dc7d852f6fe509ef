#include "importers/native/blob_import.h"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/model/limits.h"

namespace zs {

namespace {

using Type = BlobComponentDesc::Type;

// The scene's YamlReader (a copy, so that its notes of empty values carry on) and the kind's own
// checks.
class BlobReader : private YamlReader {
  public:
    BlobReader(const YamlReader &reader, int64_t maxComponents)
        : YamlReader(reader), maxComponents_(maxComponents) {}

    BlobDesc Blob(const YAML::Node &n) {
        ExpectMap(n, "'blob'");
        CheckKeys(n, "'blob'",
                  {"kernel", "blend", "threshold", "components", "generate", "animate"});
        BlobDesc b;
        if (const YAML::Node v = n["kernel"]; v.IsDefined()) b.kernel = KernelOf(v);
        b.threshold = DefaultThreshold(b.kernel);
        if (const YAML::Node v = n["blend"]; v.IsDefined()) {
            std::string s = String(v);
            if (s == "sum")
                b.blend = BlobBlend::Sum;
            else if (s == "max")
                b.blend = BlobBlend::Max;
            else if (s == "min")
                b.blend = BlobBlend::Min;
            else
                Fail(v, "unknown blend '" + s + "' (expected: sum, max, min)");
        }
        if (const YAML::Node v = n["threshold"]; v.IsDefined())
            b.threshold = Positive(v, "threshold");
        if (const YAML::Node v = n["components"]; v.IsDefined()) {
            if (!v.IsSequence()) Fail(v, "expected a list for 'components'");
            for (const YAML::Node &c : v) b.components.push_back(Component(c, b.kernel));
        }
        if (const YAML::Node v = n["generate"]; v.IsDefined()) Generate(v, &b);
        if (b.components.empty())
            Fail(n, "blob has an empty skeleton (give 'components' or 'generate')");
        if (const YAML::Node v = n["animate"]; v.IsDefined()) {
            if (!v.IsSequence()) Fail(v, "expected a list for 'animate'");
            for (const YAML::Node &t : v) b.tracks.push_back(Track(t, b));
        }
        return b;
    }

    BlobTreeDesc Tree(const YAML::Node &n) {
        ExpectMap(n, "'blob_tree'");
        CheckKeys(n, "'blob_tree'", {"kernel", "threshold", "root"});
        BlobTreeDesc t;
        if (const YAML::Node v = n["kernel"]; v.IsDefined()) t.kernel = KernelOf(v);
        t.threshold = DefaultThreshold(t.kernel);
        if (const YAML::Node v = n["threshold"]; v.IsDefined())
            t.threshold = Positive(v, "threshold");
        const YAML::Node root = n["root"];
        if (!root.IsDefined()) Fail(n, "'blob_tree' needs a 'root' node");
        t.root = Node(root, t.kernel);
        return t;
    }

  private:
    // POV-Ray's blob default is 1; Blender's metaball default 0.6 suits the other kernels.
    static double DefaultThreshold(BlobKernel k) { return k == BlobKernel::Pov ? 1 : 0.6; }

    BlobKernel KernelOf(const YAML::Node &v) const {
        std::string s = String(v);
        for (BlobKernel k :
             {BlobKernel::Pov, BlobKernel::Blender, BlobKernel::Wyvill, BlobKernel::Nishimura,
              BlobKernel::Gaussian, BlobKernel::InverseSquare})
            if (s == BlobKernelName(k)) return k;
        Fail(v, "unknown kernel '" + s +
                    "' (expected: pov, blender, wyvill, nishimura, gaussian, inverse_square)");
    }

    static bool IsElementKey(const std::string &k) {
        return k == "point" || k == "segment" || k == "triangle" || k == "ellipsoid" ||
               k == "plane" || k == "cube";
    }

    // { point: [x,y,z] | segment: [a, b] | triangle: [a, b, c] | ellipsoid: c | plane: c | cube: c,
    //   radius, strength, size, rotate }
    BlobComponentDesc Component(const YAML::Node &n, BlobKernel kernel) const {
        ExpectMap(n, "a blob component");
        CheckKeys(n, "a blob component",
                  {"point", "segment", "triangle", "ellipsoid", "plane", "cube", "radius",
                   "strength", "size", "rotate", "material"});
        BlobComponentDesc c;
        c.line = n.Mark().line + 1;
        c.column = n.Mark().column + 1;
        int kinds = 0;
        for (const auto &kv : n) {
            std::string k = kv.first.Scalar();
            if (!IsElementKey(k)) continue;
            if (++kinds > 1) Fail(kv.first, "a blob component has exactly one element kind");
            const YAML::Node v = kv.second;
            if (k == "point")
                c.type = Type::Point, c.a = Vector(v);
            else if (k == "ellipsoid")
                c.type = Type::Ellipsoid, c.a = Vector(v);
            else if (k == "plane")
                c.type = Type::Plane, c.a = Vector(v);
            else if (k == "cube")
                c.type = Type::Cube, c.a = Vector(v);
            else if (k == "segment") {
                if (!v.IsSequence() || v.size() != 2) Fail(v, "a segment needs 2 points [a, b]");
                c.type = Type::Segment, c.a = Vector(v[0]), c.b = Vector(v[1]);
                if (c.a == c.b) Fail(v, "blob segment has equal ends (use a point)");
            } else {
                if (!v.IsSequence() || v.size() != 3)
                    Fail(v, "a triangle needs 3 points [a, b, c]");
                c.type = Type::Triangle, c.a = Vector(v[0]), c.b = Vector(v[1]), c.c = Vector(v[2]);
                Vec3 nn = Cross(c.b - c.a, c.c - c.a);
                if (!(Length(nn) > 1e-12 * (LengthSquared(c.b - c.a) + LengthSquared(c.c - c.a))))
                    Fail(v, "blob triangle is degenerate (its corners are collinear)");
            }
        }
        if (kinds == 0)
            Fail(n,
                 "a blob component needs one of: point, segment, triangle, ellipsoid, plane, cube");
        if (const YAML::Node v = n["radius"]; v.IsDefined()) c.radius = Positive(v, "radius");
        (void)kernel;
        if (const YAML::Node v = n["strength"]; v.IsDefined()) {
            c.strength = Number(v);
            if (c.strength == 0) Fail(v, "blob component strength must be non-zero");
        }
        if (const YAML::Node v = n["size"]; v.IsDefined()) {
            if (c.type == Type::Plane && v.IsSequence() && v.size() == 2) {
                c.size = {Number(v[0]), Number(v[1]), 0};
            } else {
                c.size = Vector(v);
            }
            if (c.type == Type::Ellipsoid && !(c.size.x > 0 && c.size.y > 0 && c.size.z > 0))
                Fail(v, "ellipsoid size must be > 0 on every axis");
            if (!(c.size.x >= 0 && c.size.y >= 0 && c.size.z >= 0)) Fail(v, "size must be >= 0");
            if (c.type == Type::Point || c.type == Type::Segment || c.type == Type::Triangle)
                Fail(v, "'size' applies to ellipsoid, plane and cube components");
        }
        if (const YAML::Node v = n["rotate"]; v.IsDefined()) {
            c.rotate = Vector(v);
            if (c.type == Type::Point || c.type == Type::Segment || c.type == Type::Triangle)
                Fail(v, "'rotate' applies to ellipsoid, plane and cube components");
        }
        return c;
    }

    // Deterministic points in a box (a 64-bit LCG, Knuth's MMIX constants), so a scene of 100,000
    // components is a few lines.
    void Generate(const YAML::Node &n, BlobDesc *b) const {
        ExpectMap(n, "'generate'");
        CheckKeys(n, "'generate'", {"count", "seed", "box", "radius", "strength"});
        const YAML::Node cnt = n["count"];
        if (!cnt.IsDefined()) Fail(n, "'generate' needs a 'count'");
        const int count = Integer(cnt);
        if (count < 1) Fail(cnt, "generate count must be at least 1");
        // Checked before the work: Validate() would refuse the blob too, but only after this
        // loop had made every component (time and memory in proportion to the count).
        if (int64_t(count) + int64_t(b->components.size()) > maxComponents_)
            Fail(cnt, "generate count " + std::to_string(count) +
                          " makes more components than the " +
                          LimitNote("blob_components", maxComponents_));
        uint64_t state = 1;
        if (const YAML::Node v = n["seed"]; v.IsDefined()) state = uint64_t(Integer(v));
        Vec3 lo{-1, -1, -1}, hi{1, 1, 1};
        if (const YAML::Node v = n["box"]; v.IsDefined()) {
            if (!v.IsSequence() || v.size() != 2) Fail(v, "'box' needs 2 corners");
            lo = Min(Vector(v[0]), Vector(v[1]));
            hi = Max(Vector(v[0]), Vector(v[1]));
        }
        double r0 = 1, r1 = 1;
        if (const YAML::Node v = n["radius"]; v.IsDefined()) {
            if (v.IsSequence()) {
                if (v.size() != 2) Fail(v, "'radius' is a number or [min, max]");
                r0 = Positive(v[0], "radius"), r1 = Positive(v[1], "radius");
            } else {
                r0 = r1 = Positive(v, "radius");
            }
        }
        double s = 1;
        if (const YAML::Node v = n["strength"]; v.IsDefined()) {
            s = Number(v);
            if (s == 0) Fail(v, "strength must be non-zero");
        }
        auto next = [&]() {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            return double(state >> 11) * (1.0 / 9007199254740992.0);
        };
        for (int i = 0; i < count; ++i) {
            BlobComponentDesc c;
            c.a = {lo.x + (hi.x - lo.x) * next(), lo.y + (hi.y - lo.y) * next(),
                   lo.z + (hi.z - lo.z) * next()};
            c.radius = r0 + (r1 - r0) * next();
            c.strength = s;
            c.line = n.Mark().line + 1;
            c.column = n.Mark().column + 1;
            b->components.push_back(c);
        }
        std::ostringstream os;
        os << count << " generated components (seed "
           << (n["seed"].IsDefined() ? n["seed"].Scalar() : "1") << ")";
        b->generated = os.str();
    }

    // { component: i, param: position|b|c|radius|strength|threshold, interpolation: linear|smooth,
    //   keys: [[time, value], ...] }
    BlobTrackDesc Track(const YAML::Node &n, const BlobDesc &b) const {
        ExpectMap(n, "an animation track");
        CheckKeys(n, "an animation track", {"component", "param", "interpolation", "keys"});
        BlobTrackDesc t;
        t.line = n.Mark().line + 1;
        t.column = n.Mark().column + 1;
        const YAML::Node pv = n["param"];
        if (!pv.IsDefined()) Fail(n, "an animation track needs 'param'");
        std::string p = String(pv);
        using P = BlobTrackDesc::Param;
        if (p == "position")
            t.param = P::Position;
        else if (p == "b")
            t.param = P::PositionB;
        else if (p == "c")
            t.param = P::PositionC;
        else if (p == "radius")
            t.param = P::Radius;
        else if (p == "strength")
            t.param = P::Strength;
        else if (p == "threshold")
            t.param = P::Threshold;
        else
            Fail(pv, "unknown param '" + p +
                         "' (expected: position, b, c, radius, strength, threshold)");
        bool vector = t.param == P::Position || t.param == P::PositionB || t.param == P::PositionC;
        if (t.param != P::Threshold) {
            const YAML::Node cv = n["component"];
            if (!cv.IsDefined()) Fail(n, "an animation track of '" + p + "' needs 'component'");
            t.component = Integer(cv);
            if (t.component < 0 || size_t(t.component) >= b.components.size())
                Fail(cv, "component " + std::to_string(t.component) +
                             " does not exist (the blob has " +
                             std::to_string(b.components.size()) + ")");
        } else if (n["component"].IsDefined()) {
            Fail(n["component"], "the threshold belongs to the blob, not to a component");
        }
        if (const YAML::Node v = n["interpolation"]; v.IsDefined()) {
            std::string s = String(v);
            if (s == "linear")
                t.interp = BlobTrackDesc::Interp::Linear;
            else if (s == "smooth")
                t.interp = BlobTrackDesc::Interp::Smooth;
            else
                Fail(v, "unknown interpolation '" + s + "' (expected: linear, smooth)");
        }
        const YAML::Node keys = n["keys"];
        if (!keys.IsDefined() || !keys.IsSequence() || keys.size() == 0)
            Fail(keys.IsDefined() ? keys : n,
                 "an animation track needs 'keys': [[time, value], ...]");
        for (const YAML::Node &k : keys) {
            if (!k.IsSequence() || k.size() != 2) Fail(k, "a key is [time, value]");
            double time = Number(k[0]);
            if (!t.times.empty() && !(time > t.times.back())) Fail(k[0], "key times must increase");
            t.times.push_back(time);
            if (vector) {
                t.values.push_back(Vector(k[1]));
            } else {
                double v = Number(k[1]);
                if ((t.param == P::Radius || t.param == P::Threshold) && !(v > 0))
                    Fail(k[1], p + " must be > 0");
                if (t.param == P::Strength && v == 0) Fail(k[1], "strength must be non-zero");
                t.values.push_back({v, 0, 0});
            }
        }
        return t;
    }

    BlobTreeNodeDesc Node(const YAML::Node &n, BlobKernel kernel) const {
        ExpectMap(n, "a blob tree node");
        BlobTreeNodeDesc d;
        d.line = n.Mark().line + 1;
        d.column = n.Mark().column + 1;
        using Op = BlobTreeNodeDesc::Op;
        if (n.size() == 1) {
            const auto kv = *n.begin();
            std::string k = kv.first.IsScalar() ? kv.first.Scalar() : "";
            Op op = k == "blend"       ? Op::Blend
                    : k == "union"     ? Op::Union
                    : k == "intersect" ? Op::Intersect
                    : k == "subtract"  ? Op::Subtract
                                       : Op::Leaf;
            if (op != Op::Leaf) {
                d.op = op;
                if (!kv.second.IsSequence() || kv.second.size() == 0)
                    Fail(kv.second, "'" + k + "' needs a list of child nodes");
                for (const YAML::Node &c : kv.second) d.children.push_back(Node(c, kernel));
                return d;
            }
        }
        bool element = false;
        for (const auto &kv : n)
            element = element || (kv.first.IsScalar() && IsElementKey(kv.first.Scalar()));
        if (!element)
            Fail(n,
                 "a blob tree node is {blend|union|intersect|subtract: [nodes]} or a component "
                 "(point, segment, triangle, ellipsoid, plane, cube)");
        d.op = Op::Leaf;
        d.leaf = Component(n, kernel);
        return d;
    }

    int64_t maxComponents_;
};

}  // namespace

BlobDesc ReadBlobShape(const YAML::Node &n, const YamlReader &reader, const Limits &limits) {
    return BlobReader(reader, limits.blobComponents).Blob(n);
}

BlobTreeDesc ReadBlobTreeShape(const YAML::Node &n, const YamlReader &reader) {
    return BlobReader(reader, Limits{}.blobComponents).Tree(n);
}

}  // namespace zs
