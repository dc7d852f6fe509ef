// Scene model of metaballs: a potential field summed (or max/min-blended) over skeletal components,
// its key-framed animation, and the BlobTree. Plain data; validated in blob_desc.cpp.
// Syntax: docs/scene-format.md, "Metaballs". Render: core/shapes/blob.h.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/math/vecmath.h"

namespace zs {

struct Material;

struct FileLoc;

// Kernels f(r) with radius of influence R and strength s (docs/metaballs.md, "Kernels"):
//   Pov       s(1 − r²/R²)²             (POV-Ray blob, Murakami & Ichihara 1987)
//   Blender   s(1 − r²/R²)³             (Blender metaballs, Galin's "cubic")
//   Wyvill    s(1 − 22/9ρ² + 17/9ρ⁴ − 4/9ρ⁶), ρ = r/R   (soft objects, 1986)
//   Nishimura s(1 − 3ρ²) for ρ ≤ 1/3, (3s/2)(1 − ρ)² for ρ ≤ 1   (metaballs, 1985)
//   Gaussian  s·exp(−r²/R²)            (Blinn 1982 with b = s, a = 1/R²; infinite support)
//   InverseSquare s/r²                 (the seed's c/r²; R unused; infinite support)
enum class BlobKernel { Pov, Blender, Wyvill, Nishimura, Gaussian, InverseSquare };
enum class BlobBlend { Sum, Max, Min };

// A skeleton element. Distances are exact (closest point on the element):
//   Point      a
//   Segment    a–b (capsule; POV-Ray's cylinder component, Blender's CAPSULE)
//   Triangle   a, b, c
//   Ellipsoid  a with per-axis radii `size` and `rotate` (r = |S⁻¹Rᵀ(p − a)|, R the rotation)
//   Plane      Blender PLANE at a: frame coordinates x, y clamped by size.x, size.y
//   Cube       Blender CUBE at a: x, y, z clamped by size
struct BlobComponentDesc {
    enum class Type { Point, Segment, Triangle, Ellipsoid, Plane, Cube };
    Type type = Type::Point;
    Point3 a{0, 0, 0}, b{0, 0, 0}, c{0, 0, 0};
    Vec3 size{1, 1, 1};
    Vec3 rotate{0, 0, 0};  // degrees, POV-Ray order (x, then y, then z)
    double radius = 2, strength = 2;
    int line = 0, column = 0;  // where it was written (the file is the object's)
    // A texture of its own (POV-Ray's texture in a blob component), in the blob's object space;
    // null: the blob's. Where components have them, the surface blends the textures of the
    // components around it by |their field| there (BlobTextures, core/shapes/blob.h).
    std::shared_ptr<const Material> material;
};

// One animated parameter: values at times (seconds == POV-Ray clock), interpolated linearly or
// with smoothstep between neighbouring keys, held constant outside the keyed range.
struct BlobTrackDesc {
    enum class Param { Position, PositionB, PositionC, Radius, Strength, Threshold };
    enum class Interp { Linear, Smooth };
    Param param = Param::Position;
    Interp interp = Interp::Linear;
    int component = -1;  // index into components (-1 for the threshold)
    std::vector<double> times;
    std::vector<Vec3> values;  // scalars in .x
    int line = 0, column = 0;
};

struct BlobDesc {
    BlobKernel kernel = BlobKernel::Pov;
    BlobBlend blend = BlobBlend::Sum;
    double threshold = 1;  // surface where the field equals it; inside above it
    std::vector<BlobComponentDesc> components;
    std::vector<BlobTrackDesc> tracks;
    // How the components were generated, if they were (for export comments).
    std::string generated;
};

// BlobTree (Wyvill, Guy & Galin 1999): leaves are skeletal primitives, nodes combine the fields
// of their children. Blend sums, Union takes the max, Intersect the min, Subtract is
// min(f_first, 2T − f_others) (inside the first and outside the rest). The surface is where the
// root's field equals the threshold.
struct BlobTreeNodeDesc {
    enum class Op { Leaf, Blend, Union, Intersect, Subtract };
    Op op = Op::Leaf;
    BlobComponentDesc leaf;  // Op::Leaf
    std::vector<BlobTreeNodeDesc> children;
    int line = 0, column = 0;
};

struct BlobTreeDesc {
    BlobKernel kernel = BlobKernel::Blender;
    double threshold = 0.6;
    BlobTreeNodeDesc root;
};

// The blob at a time: tracks applied. Times outside every track's keys hold the end values.
BlobDesc BlobAtTime(const BlobDesc &blob, double time);
// Value of one track at `time`.
Vec3 EvalTrack(const BlobTrackDesc &track, double time);

// Kernel names as written in scenes ("pov", "blender", ...).
const char *BlobKernelName(BlobKernel k);
// Every kernel except Nishimura's is monotone in r, and all but the inverse square are bounded.
bool KernelHasFiniteSupport(BlobKernel k);
// Is the field along a ray polynomial in t for this kernel (exact polynomial intersection)?
bool KernelIsPolynomialInR2(BlobKernel k);

// Checks radii, strengths, thresholds and sizes; throws SceneError at the component.
void ValidateBlob(const BlobDesc &blob, const FileLoc &objLoc);
void ValidateBlobTree(const BlobTreeDesc &tree, const FileLoc &objLoc);

}  // namespace zs
