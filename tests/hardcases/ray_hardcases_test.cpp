// Hard rays through real shapes, for every registered solver: tangent rays, cameras 1e3 and 1e5
// away, rays (nearly) parallel to a cylinder's or paraboloid's axis, the spindle torus's cusps, the
// horn torus's singular point, the Kummer surface's nodes. Exact answers come from closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/math/transform.h"
#include "core/poly/poly3.h"
#include "core/shapes/poly_surface.h"
#include "core/shapes/quadric.h"
#include "core/shapes/torus.h"
#include "tests/hardcases/hardcase_util.h"

namespace zs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Material kMat{};

class RayHardCase : public testing::TestWithParam<std::string> {
  protected:
    const RootSolver *S() const { return &GetRootSolver(GetParam()); }
    Torus MakeTorus(double R, double r, Torus::Sheets sheets = Torus::Sheets::Outer) const {
        return Torus(Transform(), &kMat, S(), R, r, sheets);
    }
};

// Exact distance from p to the ring torus surface (R, r) around y.
double TorusDistance(const Point3 &p, double R, double r) {
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    return std::abs(std::hypot(rho - R, p.y) - r);
}

// A ray along x at height z = R + r - delta (y = 0) touches the outer equator when delta = 0.
// Outside (delta < 0) it must miss, inside (delta > 0) hit at x = -sqrt((R + r)^2 - z^2), to 1e-9.
TEST_P(RayHardCase, TorusTangentRays) {
    ZS_SKIP_KNOWN_FAILURE();
    const double R = 1, r = 0.25;
    Torus torus = MakeTorus(R, r);
    for (double delta : {1e-3, 1e-5, 1e-7, 1e-9}) {
        for (double sign : {-1.0, 1.0}) {
            double z = R + r - sign * delta;
            Ray ray{{-5, 0, z}, {1, 0, 0}};
            std::optional<ShapeHit> h = torus.Intersect(ray, 0, kInf);
            if (sign < 0) {
                EXPECT_FALSE(h) << "outside by " << delta << ": hit at t = " << h->t;
                continue;
            }
            ASSERT_TRUE(h) << "inside by " << delta << ": missed";
            long double zz = z, x = -std::sqrt((long double)(R + r) * (R + r) - zz * zz);
            EXPECT_NEAR(h->t, double(x + 5), 1e-9) << "inside by " << delta;
        }
    }
    // Exactly tangent: a hit, if any, is the touching point (x = 0) to sqrt(eps).
    Ray ray{{-5, 0, R + r}, {1, 0, 0}};
    if (auto h = torus.Intersect(ray, 0, kInf)) {
        EXPECT_NEAR(h->t, 5, 1e-6);
    }
}

// Cameras 1e3 and 1e5 away looking at points of a ring torus from directions at least 25 degrees
// off the tangent plane: the hit agrees with the reference solver's (hit or miss, t to 1e-12
// relative) and lies on the surface within 1e-9.
TEST_P(RayHardCase, TorusFarCameras) {
    ZS_SKIP_KNOWN_FAILURE();
    const double R = 1, r = 0.25;
    Torus torus = MakeTorus(R, r);
    Torus ref(Transform(), &kMat, &GetRootSolver("reference"), R, r);
    const uint64_t seed = 4101;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> g(0, 1);
    for (double dist : {1e3, 1e5}) {
        int trials = 0;
        while (trials < 200) {
            double a = 2 * M_PI * u(rng), b = 2 * M_PI * u(rng);
            Vec3 n(std::cos(b) * std::cos(a), std::sin(b), std::cos(b) * std::sin(a));
            Point3 p = Vec3(std::cos(a), 0, std::sin(a)) * R + n * r;
            Vec3 d = Normalize(Vec3(g(rng), g(rng), g(rng)));
            if (Dot(d, n) > -0.42) continue;  // coming in against the normal, >= 25 degrees
            ++trials;
            Ray ray{p - d * dist, d};
            SCOPED_TRACE("seed " + std::to_string(seed) + " distance " + std::to_string(dist) +
                         " trial " + std::to_string(trials));
            std::optional<ShapeHit> hr = ref.Intersect(ray, 0, kInf);
            std::optional<ShapeHit> h = torus.Intersect(ray, 0, kInf);
            ASSERT_TRUE(hr);  // the ray reaches p, on the surface
            ASSERT_TRUE(h);
            EXPECT_NEAR(h->t, hr->t, 1e-12 * hr->t);
            EXPECT_LE(TorusDistance(ray(h->t), R, r), 1e-9);
        }
    }
}

// The same for an ellipsoid, as a degree-2 poly (solved by the solver) and as a quadric (closed
// form): x^2/4 + y^2 + z^2/0.25 = 1, hit against the exact quadratic root in long double.
TEST_P(RayHardCase, EllipsoidFarCameras) {
    ZS_SKIP_KNOWN_FAILURE();
    Poly3 e({{2, 0, 0, 0.25}, {0, 2, 0, 1}, {0, 0, 2, 4}, {0, 0, 0, -1}});
    PolySurface poly(Transform(), &kMat, S(), e, Bounds3({-2.1, -1.1, -0.6}, {2.1, 1.1, 0.6}));
    Quadric quadric(Transform(), &kMat, S(), {0.25, 1, 4, 0, 0, 0, 0, 0, 0, -1});
    const uint64_t seed = 4102;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0, 1);
    for (double dist : {1e3, 1e5}) {
        for (int t = 0; t < 200; ++t) {
            Vec3 d = Normalize(Vec3(g(rng), g(rng), g(rng)));
            Point3 target(0.5 * g(rng), 0.3 * g(rng), 0.1 * g(rng));
            Ray ray{target - d * dist, d};
            // Exact roots of A t^2 + B t + C in long double.
            using LD = long double;
            LD ox = ray.o.x, oy = ray.o.y, oz = ray.o.z, dx = d.x, dy = d.y, dz = d.z;
            LD A = dx * dx / 4 + dy * dy + 4 * dz * dz,
               B = 2 * (ox * dx / 4 + oy * dy + 4 * oz * dz),
               C = ox * ox / 4 + oy * oy + 4 * oz * oz - 1, disc = B * B - 4 * A * C;
            SCOPED_TRACE("seed " + std::to_string(seed) + " distance " + std::to_string(dist) +
                         " trial " + std::to_string(t));
            for (const Shape *s :
                 {static_cast<const Shape *>(&poly), static_cast<const Shape *>(&quadric)}) {
                std::optional<ShapeHit> h = s->Intersect(ray, 0, kInf);
                if (disc < 0) {
                    // Misses by a margin unless within rounding of tangency.
                    if (disc < -1e-9L * B * B) {
                        EXPECT_FALSE(h);
                    }
                    continue;
                }
                LD t0 = (-B - std::sqrt(disc)) / (2 * A);
                if (disc < 1e-6L * B * B) continue;  // grazing: checked elsewhere
                ASSERT_TRUE(h);
                EXPECT_NEAR(h->t, double(t0), 1e-12 * double(t0));
            }
        }
    }
}

// Rays parallel (or nearly) to a cylinder's axis: x^2 + z^2 = 1 around y, from (0.5, -10, 0) with
// direction (eps, 1, 0): the leading coefficient eps^2 is zero or negligible. The exit hit is at
// t = 0.5 / eps, to 1e-12 relative; exactly parallel, nothing (as a poly and as a quadric).
TEST_P(RayHardCase, CylinderParallelRays) {
    ZS_SKIP_KNOWN_FAILURE();
    Poly3 cyl({{2, 0, 0, 1}, {0, 0, 2, 1}, {0, 0, 0, -1}});
    PolySurface poly(Transform(), &kMat, S(), cyl);
    Quadric quadric(Transform(), &kMat, S(), {1, 0, 1, 0, 0, 0, 0, 0, 0, -1});
    for (const Shape *s :
         {static_cast<const Shape *>(&poly), static_cast<const Shape *>(&quadric)}) {
        for (double eps : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
            Ray ray{{0.5, -10, 0}, {eps, 1, 0}};
            std::optional<ShapeHit> h = s->Intersect(ray, 0, kInf);
            ASSERT_TRUE(h) << "eps " << eps;
            EXPECT_NEAR(h->t, 0.5 / eps, 1e-12 * 0.5 / eps) << "eps " << eps;
        }
        Ray parallel{{0.5, -10, 0}, {0, 1, 0}};
        EXPECT_FALSE(s->Intersect(parallel, 0, kInf));
        Ray outside{{3, -10, 0}, {0, 1, 0}};
        EXPECT_FALSE(s->Intersect(outside, 0, kInf));
    }
}

// A paraboloid y = x^2 + z^2 hit along (nearly) its axis: eps^2 t^2 + (0.6 eps - 1) t + 5.13 = 0
// from (0.3, -5, 0.2) with direction (eps, 1, 0); the near root by the stable formula, to 1e-12.
TEST_P(RayHardCase, ParaboloidAxisRays) {
    ZS_SKIP_KNOWN_FAILURE();
    Poly3 par({{2, 0, 0, 1}, {0, 0, 2, 1}, {0, 1, 0, -1}});
    PolySurface poly(Transform(), &kMat, S(), par);
    Quadric quadric(Transform(), &kMat, S(), {1, 0, 1, 0, 0, 0, 0, -1, 0, 0});
    for (const Shape *s :
         {static_cast<const Shape *>(&poly), static_cast<const Shape *>(&quadric)}) {
        for (double eps : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
            Ray ray{{0.3, -5, 0.2}, {eps, 1, 0}};
            long double a = (long double)eps * eps, b = 0.6L * eps - 1, c = 5.13L;
            long double t = 2 * c / (-b + std::sqrt(b * b - 4 * a * c));
            std::optional<ShapeHit> h = s->Intersect(ray, 0, kInf);
            ASSERT_TRUE(h) << "eps " << eps;
            EXPECT_NEAR(h->t, double(t), 1e-12 * double(t)) << "eps " << eps;
        }
    }
}

// Spindle torus R = 0.5, r = 0.9: the sheets meet at the cusps (0, ±h, 0), h = sqrt(r^2 - R^2),
// where the quartic has a double root. Rays parallel to the axis at rho = 0 and 1e-6 .. 1e-2 hit
// the outer sheet at y = -sqrt(r^2 - (R - rho)^2) and the lemon at y = -sqrt(r^2 - (R + rho)^2):
// no holes at the cusps (but the lemon's tip itself), t to 1e-6 on the axis (a double root) and to
// 1e-7 beside it.
TEST_P(RayHardCase, SpindleTorusCusps) {
    ZS_SKIP_KNOWN_FAILURE();
    const double R = 0.5, r = 0.9;
    for (Torus::Sheets sheets : {Torus::Sheets::Outer, Torus::Sheets::Inner, Torus::Sheets::Both}) {
        Torus torus = MakeTorus(R, r, sheets);
        for (double rho : {0.0, 1e-6, 1e-4, 1e-2}) {
            Ray ray{{rho, -5, 0}, {0, 1, 0}};
            double yOut = -std::sqrt(r * r - (R - rho) * (R - rho));
            double yIn = -std::sqrt(r * r - (R + rho) * (R + rho));
            double want = 5 + (sheets == Torus::Sheets::Inner ? yIn : yOut);
            std::optional<ShapeHit> h = torus.Intersect(ray, 0, kInf);
            // Exactly on the axis the lemon is entered at its tip, a single point where the
            // quartic has a double root: rounding decides whether it is seen.
            if (!h && sheets == Torus::Sheets::Inner && rho == 0) continue;
            ASSERT_TRUE(h) << "sheets " << int(sheets) << " rho " << rho;
            EXPECT_NEAR(h->t, want, rho == 0 ? 1e-6 : 1e-7)
                << "sheets " << int(sheets) << " rho " << rho;
            SurfaceInteraction si = torus.Surface(ray, h->t);
            EXPECT_TRUE(IsFinite(si.n)) << "sheets " << int(sheets) << " rho " << rho;
        }
    }
}

// Horn torus R = r = 0.8: every line through the origin (the singular point) in direction u meets
// the surface at s = ±2R sqrt(1 - u_y^2) and touches it (double root) at s = 0. From 5 away, the
// first hit is at 5 - 2R sqrt(1 - u_y^2), to 1e-12 relative; the normal there is finite; and past
// it, a reported touch at the singular point is within 1e-6 of s = 0.
TEST_P(RayHardCase, HornTorusSingularPoint) {
    ZS_SKIP_KNOWN_FAILURE();
    const double R = 0.8;
    Torus torus = MakeTorus(R, R);
    const uint64_t seed = 4103;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0, 1);
    for (int t = 0; t < 200; ++t) {
        Vec3 u = Normalize(Vec3(g(rng), g(rng), g(rng)));
        if (std::abs(u.y) > 0.95) continue;  // near the axis the outer crossing nears the point
        SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(t));
        Ray ray{u * -5.0, u};
        double s1 = 2 * R * std::sqrt(1 - u.y * u.y);
        std::optional<ShapeHit> h = torus.Intersect(ray, 0, kInf);
        ASSERT_TRUE(h);
        EXPECT_NEAR(h->t, 5 - s1, 1e-12 * 5);
        EXPECT_TRUE(IsFinite(torus.Surface(ray, h->t).n));
        // Past the first crossing: the touch at the origin (optional), then the exit at 5 + s1.
        std::optional<ShapeHit> h2 = torus.Intersect(ray, 5 - s1 + 0.01, kInf);
        ASSERT_TRUE(h2);
        if (std::abs(h2->t - 5) > 1e-6) {
            EXPECT_NEAR(h2->t, 5 + s1, 1e-12 * 5);
        } else {
            EXPECT_TRUE(IsFinite(torus.Surface(ray, h2->t).n));
        }
    }
}

// Kummer quartic (mu^2 = 1.69): 8 of its 16 nodes lie where the sphere x^2+y^2+z^2 = mu^2 meets a
// plane of each pair z - 1 = ±sqrt2 x, z + 1 = ±sqrt2 y: z = ±sqrt((mu^2 - 1) / 2). Rays aimed at
// a node from random directions agree with the reference solver everywhere but at the node, where
// they may touch it (a double root of the ray polynomial) or pass it.
TEST_P(RayHardCase, KummerNodes) {
    ZS_SKIP_KNOWN_FAILURE();
    const double mu2 = 1.69, lambda = (3 * mu2 - 1) / (3 - mu2), s2 = std::sqrt(2.0);
    auto parsed = ParsePolyExpression("(x^2 + y^2 + z^2 - 1.69)^2 - " + std::to_string(lambda) +
                                      "*((z - 1)^2 - 2*x^2)*((z + 1)^2 - 2*y^2)");
    ASSERT_TRUE(std::holds_alternative<Poly3>(parsed));
    // std::to_string keeps 6 decimals: use the exact lambda through the terms instead.
    Poly3 sphere = std::get<Poly3>(ParsePolyExpression("(x^2 + y^2 + z^2 - 1.69)^2"));
    Poly3 pq = std::get<Poly3>(ParsePolyExpression("((z - 1)^2 - 2*x^2)*((z + 1)^2 - 2*y^2)"));
    Poly3 lam({{0, 0, 0, lambda}});
    Poly3 kummer = sphere - lam * pq;
    const Bounds3 box({-3, -3, -3}, {3, 3, 3});
    PolySurface surf(Transform(), &kMat, S(), kummer, box);
    PolySurface ref(Transform(), &kMat, &GetRootSolver("reference"), kummer, box);
    const uint64_t seed = 4104;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0, 1);
    double zn = std::sqrt((mu2 - 1) / 2);
    for (double z : {zn, -zn})
        for (double sx : {-1.0, 1.0})
            for (double sy : {-1.0, 1.0}) {
                Point3 node((z - 1) / (sx * s2), (z + 1) / (sy * s2), z);
                ASSERT_NEAR(kummer.Eval(node), 0, 1e-12);
                ASSERT_LE(Length(kummer.Gradient(node)), 1e-12);
                for (int t = 0; t < 25; ++t) {
                    Vec3 d = Normalize(Vec3(g(rng), g(rng), g(rng)));
                    Ray ray{node - d * 5.0, d};
                    SCOPED_TRACE("seed " + std::to_string(seed) + " node z " + std::to_string(z) +
                                 " trial " + std::to_string(t));
                    std::optional<ShapeHit> h = surf.Intersect(ray, 0, kInf);
                    // Along the ray F ~ Q(d) s^2 at the node: a double root, which rounding may
                    // keep or drop. Before the node the hit is the reference's (to 1e-9); at the
                    // node a touch (to 1e-5, sqrt(eps) x the scale) with a finite normal; else the
                    // reference's first hit past it.
                    std::optional<ShapeHit> before = ref.Intersect(ray, 0, 5 - 1e-5);
                    if (before) {
                        ASSERT_TRUE(h);
                        EXPECT_NEAR(h->t, before->t, 1e-9 * before->t);
                        continue;
                    }
                    if (h && std::abs(h->t - 5) <= 1e-5) {
                        EXPECT_TRUE(IsFinite(surf.Surface(ray, h->t).n));
                        continue;
                    }
                    std::optional<ShapeHit> past = ref.Intersect(ray, 5 + 1e-5, kInf);
                    ASSERT_EQ(bool(h), bool(past))
                        << (h ? h->t : -1) << " " << (past ? past->t : -1);
                    if (h) {
                        EXPECT_NEAR(h->t, past->t, 1e-9 * past->t);
                    }
                }
            }
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, RayHardCase, testing::ValuesIn(test::AllSolverNames()),
                         [](const auto &info) {
                             std::string n = info.param;
                             for (char &ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

}  // namespace
}  // namespace zs
