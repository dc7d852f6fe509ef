// Builds the superquadric family's shapes (core/model/superquadric_desc.h) for build.cpp.
#pragma once

#include <memory>

#include "core/model/superquadric_desc.h"
#include "core/shapes/shape.h"

namespace zs {

std::unique_ptr<Shape> BuildSuperellipsoid(const SuperellipsoidDesc &d, const Transform &t,
                                           const Material *m, const RootSolver *solver);
std::unique_ptr<Shape> BuildRatioquadric(const RatioquadricDesc &d, const Transform &t,
                                         const Material *m, const RootSolver *solver);
// A polynomial expression becomes a PolySurface intersected with its container box (the
// polynomial path); anything else an interval IsoSurface.
std::unique_ptr<Shape> BuildIsosurface(const IsosurfaceDesc &d, const Transform &t,
                                       const Material *m, const RootSolver *solver);

}  // namespace zs
