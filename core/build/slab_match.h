// Recognises a quadric cut to a slab in a scene description, so the build can make one leaf
// (core/shapes/slab_quadric.h) of what the POV-Ray importer writes for cylinder and cone, and of
// the same solid written by hand: intersection { quadric, plane, plane } (closed) or a quadric
// clipped_by intersection { plane, plane } (open), with the planes' normals along one coordinate
// axis and the quadric's cross-sections ellipses centred on it. The children may carry
// transforms that keep that true (scales, translations, axis swaps: anything that maps the
// coefficients exactly); they may not carry materials, solvers, clips, bounds or inverse.
#pragma once

#include <array>
#include <optional>

#include "core/math/transform.h"
#include "core/model/scene.h"

namespace zs {

struct SlabMatch {
    std::array<double, 10> coef;  // the quadric, in the leaf's space (slab along y)
    double ylo, yhi;              // the slab ylo < y < yhi
    bool open;                    // no caps
    Transform objectFromLeaf;     // the object's space from the leaf's (the axis swap, if any)
    Bounds3 leafBounds;
};

std::optional<SlabMatch> MatchSlabQuadric(const ObjectDesc &obj);

// The quadric F written in the space of `parentFromObject`'s parent: F(objectFromParent p).
// Exposed for tests.
std::array<double, 10> QuadricInParent(const std::array<double, 10> &coef,
                                       const Transform &parentFromObject);

}  // namespace zs
