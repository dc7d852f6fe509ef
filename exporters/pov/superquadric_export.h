// POV-Ray 3.7 SDL for the superquadric family (core/model/superquadric_desc.h), used by
// pov_exporter.cpp. The superellipsoid is exact (POV-Ray's own primitive); everything else is an
// isosurface whose max_gradient is computed, not guessed: an interval enclosure of |∇F|
// (core/expr/expr.h, forward-mode duals over intervals) taken over a grid of cells covering the
// container, which bounds the true Lipschitz constant from above, so POV-Ray's bisection cannot
// skip a crossing: it discards a step where |F| exceeds max_gradient × the step's length, so an
// underestimated max_gradient leaves holes.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/expr/expr.h"
#include "core/model/scene.h"

namespace zs {

// (indent relative to the object, text); the first line opens the object ("isosurface {"), the
// caller writes the closing brace after the object's modifiers.
using PovLines = std::vector<std::pair<int, std::string>>;

struct PovShapeContext {
    double scale = 1;      // bound on renderFromObject's stretch, for the accuracy in world units
    bool exposed = false;  // under CSG or clipping: every crossing is needed
};

PovLines PovSuperellipsoid(const SuperellipsoidDesc &d, const FileLoc &loc,
                           const PovShapeContext &ctx);
PovLines PovRatioquadric(const RatioquadricDesc &d, const FileLoc &loc, const PovShapeContext &ctx);
PovLines PovIsosurface(const IsosurfaceDesc &d, const FileLoc &loc, const PovShapeContext &ctx);

// An upper bound of |∇F| over the box: the largest interval enclosure over `cells`³ cells; cells
// whose enclosure is unbounded are split (up to `refine` more levels). Returns +inf if some cell
// stays unbounded; *unboundedVolume gets the fraction of the box in such cells and *finitePart the
// bound over the rest.
double GradientBoundOverBox(const ExprProgram &f, const Vec3 &lo, const Vec3 &hi, int cells,
                            int refine, double *unboundedVolume = nullptr,
                            double *finitePart = nullptr);

}  // namespace zs
