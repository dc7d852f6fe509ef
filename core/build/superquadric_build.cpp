#include "core/build/superquadric_build.h"

#include <vector>

#include "core/expr/expr.h"
#include "core/model/superquadric_expr.h"
#include "core/shapes/box.h"
#include "core/shapes/csg.h"
#include "core/shapes/isosurface.h"
#include "core/shapes/poly_surface.h"
#include "core/shapes/ratioquadric.h"
#include "core/shapes/superellipsoid.h"

namespace zs {

namespace {

std::shared_ptr<const ExprProgram> Parse(const std::string &text,
                                         const std::map<std::string, double> &constants) {
    auto parsed = ParseExpression(text, constants);
    if (auto *p = std::get_if<ExprProgram>(&parsed))
        return std::make_shared<const ExprProgram>(std::move(*p));
    // Validated scenes never get here; an empty program would be worse than the sphere.
    return std::make_shared<const ExprProgram>(
        std::get<ExprProgram>(ParseExpression("x*x + y*y + z*z - 1")));
}

}  // namespace

std::unique_ptr<Shape> BuildSuperellipsoid(const SuperellipsoidDesc &d, const Transform &t,
                                           const Material *m, const RootSolver *solver) {
    return std::make_unique<Superellipsoid>(t, m, solver, d);
}

std::unique_ptr<Shape> BuildRatioquadric(const RatioquadricDesc &d, const Transform &t,
                                         const Material *m, const RootSolver *solver) {
    return std::make_unique<Ratioquadric>(t, m, solver, d);
}

std::unique_ptr<Shape> BuildIsosurface(const IsosurfaceDesc &d, const Transform &t,
                                       const Material *m, const RootSolver *solver) {
    std::shared_ptr<const ExprProgram> f = d.program ? d.program : Parse(d.expression, d.constants);
    Bounds3 box(d.boxMin, d.boxMax);
    IsoContainer container{box, d.sphereContainer, Point3(d.sphereCenter), d.sphereRadius, d.open};
    std::optional<Poly3> poly = d.sphereContainer ? std::nullopt : f->ToPoly();
    if (poly && poly->Degree() >= 1) {
        std::vector<Monomial> terms = poly->Terms();
        bool hasConstant = false;
        for (Monomial &mo : terms)
            if (mo.i == 0 && mo.j == 0 && mo.k == 0) {
                mo.c -= d.threshold;
                hasConstant = true;
            }
        if (!hasConstant && d.threshold != 0) terms.push_back({0, 0, 0, -d.threshold});
        // Open: the polynomial clipped to the box; closed: its solid intersected with the box.
        if (d.open) return std::make_unique<PolySurface>(t, m, solver, Poly3(terms), box);
        std::vector<std::unique_ptr<Shape>> parts;
        parts.push_back(std::make_unique<PolySurface>(t, m, solver, Poly3(terms), box));
        parts.push_back(std::make_unique<Box>(t, m, solver, d.boxMin, d.boxMax));
        return std::make_unique<Csg>(Csg::Op::Intersection, std::move(parts));
    }
    std::vector<Vec3> planes;
    if (d.form == "supertorus") planes = SupertorusKinkPlanes();
    if (d.form == "batman") planes = {{1, 0, 0}, {0, 0, 1}};
    return std::make_unique<IsoSurface>(t, m, solver, f, container, d.threshold, planes);
}

}  // namespace zs
