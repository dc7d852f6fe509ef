// Builds render shapes from the scene model: one Shape per top-level ObjectDesc, with transforms
// composed, solvers resolved by name, materials resolved and inherited, and bounded_by /
// clipped_by / inverse applied.
#pragma once

#include <deque>
#include <memory>
#include <string_view>
#include <vector>

#include "core/model/material.h"
#include "core/model/scene.h"
#include "core/shapes/shape.h"

namespace zs {

struct BuiltObjects {
    std::vector<std::unique_ptr<Shape>> shapes;  // one per SceneDesc::objects entry, same order
    std::deque<Material> materials;              // stable addresses: shapes point into it
    Limits limits;                               // isosurface subdivision bounds
};

// renderFromChild = renderFromParent * parentFromChild for CSG children; bounded_by and clipped_by
// objects are in the space of the object they restrict (they move with it, as in POV-Ray).
// Solver: the object's own `solver`, else its CSG parent's, else runSolver ("" means "auto").
// Material: the object's own, else its CSG parent's, else Material{}.
// Accuracy: the object's own, else its CSG parent's, else scene.settings.accuracy; given to each
// leaf in its object space (divided by the transform's stretch). bounded_by and clipped_by
// objects are solved at full precision: they decide which part is kept.
// The scene must have passed Validate(); unknown solver names fall back to "auto".
BuiltObjects BuildObjects(const SceneDesc &scene, std::string_view runSolver);

// One object (and its children) in the space renderFromParent; exposed for tests.
std::unique_ptr<Shape> BuildObject(const ObjectDesc &obj, const Transform &renderFromParent,
                                   const Material *parentMaterial, std::string_view parentSolver,
                                   BuiltObjects &storage, double parentAccuracy = 0);

}  // namespace zs
