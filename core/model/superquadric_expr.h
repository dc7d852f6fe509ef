// The superquadric family's functions, written as expressions (core/expr/expr.h) so that the
// native renderer (interval isosurface; the superellipsoid's direct intersector,
// core/shapes/superellipsoid.h, falls back to it) and the POV-Ray exporter use the same text:
//  - superellipsoid: POV-Ray's F = ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2) − 1 on
//    x/a, y/b, z/c, kinks on the 9 symmetry planes;
//  - supertorus: shapes.inc's Supertorus function, ring in the x–z plane:
//    F = ‖(‖(x, z)‖_(2/e) − R, y)‖_(2/n) − r;
//  - Batman: J. M. Register's Batman-curve region (its pieces: BatmanIsosurface in
//    superquadric_expr.cpp) extruded to |z| <= h;
//  - ratioquadrics (Blanc & Schlick 1996): g_p(u) = u / (p + (1 − p)u), p = 1 / (2^ε − 1).
#pragma once

#include <string>
#include <vector>

#include "core/model/superquadric_desc.h"

namespace zs {

std::string SuperellipsoidExpression(const SuperellipsoidDesc &d);
// Normals (object space) of the planes through the origin where the superellipsoid's F has kinks.
std::vector<Vec3> SuperellipsoidKinkPlanes(const SuperellipsoidDesc &d);
Bounds3 SuperellipsoidBox(const SuperellipsoidDesc &d);

// shapes.inc's Supertorus(RMj, RMn, MajorControl, MinorControl): ring radius `major`, tube
// `minor`, ring exponent e (x–z), tube exponent n.
IsosurfaceDesc SupertorusIsosurface(double major, double minor, double e, double n);
std::vector<Vec3> SupertorusKinkPlanes();

// The Batman region function, extruded to |z| <= halfDepth; x in [-7, 7], y in [-3, 3].
IsosurfaceDesc BatmanIsosurface(double halfDepth);
// The same region with every square-root piece replaced by a sign-equivalent polynomial piece, so
// that |∇F| is bounded (for POV-Ray's max_gradient); same zero set.
std::string BatmanBoundedGradientExpression(double halfDepth);

// The pseudo-power parameter matched to a superquadric exponent.
double RatioP(double exponent);
// The ratioquadric's region function as an expression (with its domain guards), and its box.
std::string RatioquadricExpression(const RatioquadricDesc &d);
Bounds3 RatioquadricBox(const RatioquadricDesc &d);

}  // namespace zs
