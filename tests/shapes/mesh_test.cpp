// Triangle meshes: hits against analytic shapes, watertightness through shared edges and vertices
// (the property of Woop, Benthin & Wald, JCGT 2013), restarts, smooth normals, crossings' parity.
#include "core/shapes/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/shapes/sphere.h"
#include "core/solvers/root_solver.h"
#include "tests/shapes/mesh_test_util.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

const Material kMat{};

double CubeF(const Point3 &p) { return MaxComponent(Abs(p)) - 1; }
double SphereF(const Point3 &p) { return LengthSquared(p) - 1; }

TEST(Mesh, CubeHitsMatchTheBox) {
    Mesh mesh(Transform(), &kMat, test::UnitCube());
    EXPECT_EQ(mesh.TriangleCount(), 12);
    Bounds3 b = mesh.Bounds();
    EXPECT_EQ(b.pMin, Point3(-1, -1, -1));
    EXPECT_EQ(b.pMax, Point3(1, 1, 1));
    Bounds3 box({-1, -1, -1}, {1, 1, 1});
    const unsigned seed = 11;
    std::mt19937 rng(seed);
    test::HitCheckStats st;
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        Point3 o = test::RandomUnit(rng) * 5.0;
        Ray r{o, test::RandomIn(rng, Bounds3({-0.99, -0.99, -0.99}, {0.99, 0.99, 0.99})) - o};
        std::optional<ShapeHit> h = mesh.Intersect(r, 0, kInf);
        ASSERT_TRUE(h) << "seed " << seed << " ray " << i;
        ++hits;
        double t0 = 0, t1 = kInf;
        ASSERT_TRUE(box.IntersectP(r, &t0, &t1));
        EXPECT_NEAR(h->t, t0, 1e-12 * t0) << "seed " << seed;
        SurfaceInteraction si = mesh.Surface(r, h->t);
        EXPECT_NEAR(CubeF(si.p), 0, 1e-12);
        EXPECT_NEAR(Length(si.n), 1, 1e-12);
        // The outward face normal: along the dominant coordinate of p.
        Vec3 ap = Abs(si.p);
        int axis = ap.x >= ap.y && ap.x >= ap.z ? 0 : (ap.y >= ap.z ? 1 : 2);
        EXPECT_NEAR(si.n[axis], si.p[axis] > 0 ? 1 : -1, 1e-12);
        EXPECT_TRUE(mesh.Occluded(r, 0, kInf));
        EXPECT_FALSE(mesh.Occluded(r, 0, h->t * 0.999));
        test::CheckHit(mesh, r, *h, CubeF, 1, 2, st);  // only the restarts count here
    }
    EXPECT_EQ(hits, 2000);
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
}

TEST(Mesh, TessellatedSphereMatchesTheSphere) {
    const int nLat = 64, nLon = 128;
    Mesh mesh(Transform(), &kMat, test::UvSphere(1, nLat, nLon));
    EXPECT_EQ(mesh.TriangleCount(), 2 * nLon * (nLat - 1));
    Sphere sphere(Transform(), &kMat, &GetRootSolver("auto"), {0, 0, 0}, 1);
    // Largest gap between the inscribed triangles and the sphere.
    const double step = 2 * M_PI / nLon;
    const double sag = 1 - std::cos(step);
    const unsigned seed = 12;
    std::mt19937 rng(seed);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
        Point3 o = test::RandomUnit(rng) * 5.0;
        Point3 q = test::RandomUnit(rng) * 0.5;
        Ray r{o, Normalize(q - o)};
        std::optional<ShapeHit> hm = mesh.Intersect(r, 0, kInf);
        std::optional<ShapeHit> hs = sphere.Intersect(r, 0, kInf);
        ASSERT_TRUE(hm && hs) << "seed " << seed;
        ++hits;
        // Incidence below 35 degrees (aimed within 0.5 of the centre).
        EXPECT_GE(hm->t, hs->t - 1e-12);
        EXPECT_LE(hm->t - hs->t, sag / std::cos(0.62)) << "seed " << seed;
    }
    EXPECT_EQ(hits, 3000);
    // Surface, normals (face normals: within the tessellation's angle) and restarts.
    test::HitCheckStats st = test::ShootRandom(mesh, SphereF, Bounds3({-1, -1, -1}, {1, 1, 1}), 4,
                                               2000, seed, sag, 2 * sag);
    EXPECT_GE(st.hits, 1000);
    EXPECT_EQ(st.badSurface, 0) << "seed " << seed;
    EXPECT_EQ(st.badNormal, 0) << "seed " << seed;
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
}

// Rays exactly through the vertices and edges of a flat grid: inside the square every ray crosses
// it exactly once (no leak, no double count), outside never.
TEST(Mesh, WatertightThroughEdgesAndVertices) {
    const int n = 16;
    Mesh mesh(Transform(), &kMat, test::FlatGrid(n));
    EXPECT_EQ(mesh.TriangleCount(), 2 * n * n);
    int inside = 0, outside = 0, leaks = 0, doubles = 0, strays = 0;
    auto shoot = [&](const Ray &r, double x, double y) {
        if (std::abs(x) == 1 || std::abs(y) == 1) return;  // the border: either way
        bool in = std::abs(x) < 1 && std::abs(y) < 1;
        std::optional<ShapeHit> h = mesh.Intersect(r, 0, kInf);
        HitList all;
        mesh.AllIntersections(r, 0, kInf, all);
        if (in) {
            ++inside;
            if (!h) ++leaks;
            if (all.Size() != 1) ++doubles;
        } else {
            ++outside;
            if (h || all.Size() != 0) ++strays;
        }
    };
    // Targets on a 1/64 lattice: every vertex, many points of every edge and diagonal.
    for (int i = -80; i <= 80; ++i)
        for (int j = -80; j <= 80; ++j) {
            double x = j / 64.0, y = i / 64.0;
            shoot({{x, y, 3}, {0, 0, -1}}, x, y);  // straight down
            shoot({{x, y, -3}, {0, 0, 1}}, x, y);  // from below
            // Oblique, with an exact direction: the ray passes exactly through (x, y, 0).
            shoot({{0.25, -0.5, 2}, {x - 0.25, y + 0.5, -2}}, x, y);
            shoot({{-0.75, 0.375, 4}, {x + 0.75, y - 0.375, -4}}, x, y);
        }
    EXPECT_GT(inside, 50000);
    EXPECT_GT(outside, 10000);
    EXPECT_EQ(leaks, 0);
    EXPECT_EQ(doubles, 0);
    EXPECT_EQ(strays, 0);
    // Random oblique rays, as a sanity check of the general case.
    const unsigned seed = 13;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.999, 0.999);
    int misses = 0;
    for (int i = 0; i < 20000; ++i) {
        Point3 q(u(rng), u(rng), 0);
        Point3 o = q + test::RandomUnit(rng) * 3.0;
        if (std::abs(o.z - q.z) < 0.1) continue;
        HitList all;
        mesh.AllIntersections({o, q - o}, 0, kInf, all);
        if (all.Size() != 1) ++misses;
    }
    EXPECT_EQ(misses, 0) << "seed " << seed;
}

// Texture coordinates are the corners' blended by the hit's barycentrics, whatever the transform
// (a mirror swaps the winding, not the coordinates); a mesh without them reports none.
TEST(Mesh, TextureCoordinatesInterpolate) {
    auto tri = std::make_shared<MeshData>();
    tri->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri->triangles = {{0, 1, 2}};
    tri->uvs = {{0.25f, 0.5f, 2.0f, 0.0f, -1.0f, 3.0f}};
    const unsigned seed = 21;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1);
    using T = Transform;
    for (const Transform &t :
         {T(), T::Scale({-1, 1, 1}), T::Translate({1, 2, 3}) * T::Scale({2, 1, -3}),
          T::RotateY(30) * T::Scale({1, -1, 1})}) {
        Mesh mesh(t, &kMat, tri);
        for (int i = 0; i < 50; ++i) {
            double b1 = unit(rng), b2 = unit(rng);
            if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
            const Point3 local(b1, b2, 0);
            const Point3 at = t.ApplyPoint(local);
            const Vec3 n = Normalize(t.ApplyNormal(Normal3(0, 0, 1)));
            const Ray r{at + n * 3.0, -n};
            std::optional<ShapeHit> h = mesh.Intersect(r, 0, kInf);
            ASSERT_TRUE(h) << "seed " << seed;
            const SurfaceInteraction si = mesh.Surface(r, h->t);
            ASSERT_TRUE(si.hasUv);
            const double b0 = 1 - b1 - b2;
            EXPECT_NEAR(si.u, 0.25 * b0 + 2.0 * b1 - 1.0 * b2, 1e-9) << "seed " << seed;
            EXPECT_NEAR(si.v, 0.5 * b0 + 0.0 * b1 + 3.0 * b2, 1e-9) << "seed " << seed;
        }
    }
    tri->uvs.clear();
    Mesh bare(Transform(), &kMat, tri);
    const Ray r{{0.2, 0.2, -1}, {0, 0, 1}};
    EXPECT_FALSE(bare.Surface(r, bare.Intersect(r, 0, kInf)->t).hasUv);
}

TEST(Mesh, SmoothNormalsInterpolate) {
    auto tri = std::make_shared<MeshData>();
    tri->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    tri->triangles = {{0, 1, 2}};
    tri->normals = {{0, 0, 1}, Normalize(Vec3(1, 0, 1)), Normalize(Vec3(0, 1, 1))};
    Vec3 expect = Normalize(tri->normals[0] + tri->normals[1] + tri->normals[2]);
    for (int flip = 0; flip < 2; ++flip) {
        Mesh mesh(Transform(), &kMat, tri);
        for (double dz : {-1.0, 1.0}) {  // not face-forwarded: the same from both sides
            Ray r{{1.0 / 3, 1.0 / 3, -5 * dz}, {0, 0, dz}};
            std::optional<ShapeHit> h = mesh.Intersect(r, 0, kInf);
            ASSERT_TRUE(h);
            SurfaceInteraction si = mesh.Surface(r, h->t);
            EXPECT_NEAR(si.n.x, expect.x, 1e-12);
            EXPECT_NEAR(si.n.y, expect.y, 1e-12);
            EXPECT_NEAR(si.n.z, expect.z, 1e-12);
        }
        // Inward normals in the data are put on the side of the face normal.
        for (Normal3 &nn : tri->normals) nn = -nn;
    }
    // On a coarse sphere the interpolated normals are much nearer the sphere's than the faces'.
    Mesh flat(Transform(), &kMat, test::UvSphere(1, 8, 16));
    Mesh smooth(Transform(), &kMat, test::UvSphere(1, 8, 16, true));
    const unsigned seed = 14;
    std::mt19937 rng(seed);
    double errFlat = 0, errSmooth = 0;
    for (int i = 0; i < 500; ++i) {
        Point3 o = test::RandomUnit(rng) * 5.0;
        Ray r{o, test::RandomUnit(rng) * 0.6 - o};
        std::optional<ShapeHit> hf = flat.Intersect(r, 0, kInf), hs = smooth.Intersect(r, 0, kInf);
        ASSERT_TRUE(hf && hs);
        SurfaceInteraction sf = flat.Surface(r, hf->t), ss = smooth.Surface(r, hs->t);
        errFlat += 1 - Dot(sf.n, Normalize(sf.p));
        errSmooth += 1 - Dot(ss.n, Normalize(ss.p));
        EXPECT_NEAR(Length(ss.n), 1, 1e-12);
    }
    EXPECT_LT(errSmooth, 0.2 * errFlat) << "seed " << seed;
}

TEST(Mesh, ClosedMeshesCrossAnEvenNumberOfTimes) {
    Mesh cube(Transform(), &kMat, test::UnitCube());
    Mesh sphere(Transform(), &kMat, test::UvSphere(1, 24, 48));
    const unsigned seed = 15;
    std::mt19937 rng(seed);
    int odd = 0, crossed = 0;
    for (int i = 0; i < 4000; ++i) {
        Point3 o = test::RandomUnit(rng) * 5.0;
        Ray r{o, test::RandomIn(rng, Bounds3({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5})) - o};
        for (const Mesh *m : {&cube, &sphere}) {
            HitList all;
            m->AllIntersections(r, 0, kInf, all);
            if (all.Size() % 2) ++odd;
            if (all.Size() > 0) ++crossed;
            for (int k = 1; k < all.Size(); ++k) EXPECT_LE(all[k - 1].t, all[k].t);  // ascending
        }
    }
    EXPECT_EQ(odd, 0) << "seed " << seed;
    EXPECT_GT(crossed, 2000);
    // Through the corners, along the edges, through the diagonals of the faces.
    struct Case {
        Ray r;
        int count;
    };
    const Case cases[] = {
        {{{-5, -5, -5}, {1, 1, 1}}, 2},    {{{5, -5, 5}, {-1, 1, -1}}, 2},
        {{{-5, 1, 0.25}, {1, 0, 0}}, 0},   {{{-5, -1, 0.25}, {1, 0, 0}}, 2},
        {{{0, 0, -5}, {0, 0, 1}}, 2},      {{{0.5, 0.5, -5}, {0, 0, 1}}, 2},
        {{{-0.5, 0.5, 5}, {0, 0, -1}}, 2}, {{{1, 1, -5}, {0, 0, 1}}, 0},
    };
    for (const Case &c : cases) {
        HitList all;
        cube.AllIntersections(c.r, 0, kInf, all);
        EXPECT_EQ(all.Size() % 2, 0);
        EXPECT_EQ(all.Size(), c.count) << c.r.o.x << " " << c.r.o.y << " " << c.r.o.z;
    }
}

TEST(Mesh, InsideIsParityAlongZ) {
    Mesh cube(Transform(), &kMat, test::UnitCube());
    // A lattice that puts many points under the cube's edges, corners and face diagonals.
    int bad = 0, tested = 0;
    for (int i = -6; i <= 6; ++i)
        for (int j = -6; j <= 6; ++j)
            for (int k = -6; k <= 6; ++k) {
                Point3 p(i / 4.0, j / 4.0, k / 4.0);
                if (MaxComponent(Abs(p)) == 1) continue;  // on the surface: either way
                ++tested;
                if (cube.Inside(p) != (MaxComponent(Abs(p)) < 1)) ++bad;
            }
    EXPECT_EQ(bad, 0) << "of " << tested;
    Mesh sphere(Transform(), &kMat, test::UvSphere(1, 24, 48));
    int sampled = 0;
    EXPECT_EQ(test::InsideParityMismatches(sphere, Bounds3({-1.2, -1.2, -1.2}, {1.2, 1.2, 1.2}),
                                           2000, 16, &sampled),
              0)
        << "seed 16";
    EXPECT_GT(sampled, 1500);
}

TEST(Mesh, TransformedMesh) {
    const Point3 center(3, -1, 2);
    for (bool mirror : {false, true}) {
        Transform t = Transform::Translate(center) * Transform::RotateXYZ({20, 30, 40}) *
                      Transform::Scale({mirror ? -2.0 : 2.0, 1, 0.5});
        Mesh mesh(t, &kMat, test::UnitCube());
        Bounds3 b = mesh.Bounds();
        for (int c = 0; c < 8; ++c) {
            Point3 q = t.ApplyPoint(Bounds3({-1, -1, -1}, {1, 1, 1}).Corner(c));
            EXPECT_TRUE(b.Inside(q));
        }
        EXPECT_TRUE(mesh.Inside(center));
        EXPECT_FALSE(mesh.Inside(center + Vec3(5, 0, 0)));
        const unsigned seed = 17;
        std::mt19937 rng(seed);
        test::HitCheckStats st;
        for (int i = 0; i < 500; ++i) {
            Point3 o = center + test::RandomUnit(rng) * 6.0;
            Ray r{o, center + test::RandomUnit(rng) * 0.3 - o};
            std::optional<ShapeHit> h = mesh.Intersect(r, 0, kInf);
            ASSERT_TRUE(h);
            SurfaceInteraction si = mesh.Surface(r, h->t);
            // Outward (convex solid) and on the transformed cube.
            EXPECT_GT(Dot(si.n, si.p - center), 0) << "mirror " << mirror;
            EXPECT_NEAR(CubeF(t.ApplyInversePoint(si.p)), 0, 1e-12);
            test::CheckHit(mesh, r, *h, CubeF, 1, 2, st);
        }
        EXPECT_EQ(st.rehits, 0) << "seed " << seed;
    }
    // Far from the origin: restarts still clear the surface.
    Mesh far(Transform::Translate({1e4, 0, 0}), &kMat, test::UvSphere(1, 16, 32));
    test::HitCheckStats st = test::ShootRandom(
        far, [](const Point3 &p) { return LengthSquared(p - Point3(1e4, 0, 0)) - 1; },
        Bounds3({1e4 - 1, -1, -1}, {1e4 + 1, 1, 1}), 5, 1000, 18, 1, 2);
    EXPECT_GT(st.hits, 500);
    EXPECT_EQ(st.rehits, 0) << "seed 18";
}

TEST(Mesh, EmptyMesh) {
    for (std::shared_ptr<const MeshData> data :
         {std::shared_ptr<const MeshData>(), std::make_shared<const MeshData>()}) {
        Mesh mesh(Transform(), &kMat, data);
        Ray r{{0, 0, -5}, {0, 0, 1}};
        EXPECT_FALSE(mesh.Intersect(r, 0, kInf));
        EXPECT_FALSE(mesh.Occluded(r, 0, kInf));
        HitList all;
        mesh.AllIntersections(r, 0, kInf, all);
        EXPECT_EQ(all.Size(), 0);
        EXPECT_FALSE(mesh.Inside({0, 0, 0}));
        EXPECT_TRUE(mesh.Bounds().IsEmpty());
        EXPECT_EQ(mesh.TriangleCount(), 0);
    }
    // Out-of-range indices and non-finite vertices are dropped.
    auto bad = std::make_shared<MeshData>();
    bad->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {NAN, 0, 0}};
    bad->triangles = {{0, 1, 5}, {0, 1, 3}, {-1, 0, 1}};
    Mesh mesh(Transform(), &kMat, bad);
    EXPECT_EQ(mesh.TriangleCount(), 0);
}

TEST(Mesh, NanRayIsAMiss) {
    Mesh mesh(Transform(), &kMat, test::UnitCube());
    EXPECT_FALSE(mesh.Intersect({{NAN, 0, -5}, {0, 0, 1}}, 0, kInf));
    EXPECT_FALSE(mesh.Intersect({{0, 0, -5}, {0, NAN, 1}}, 0, kInf));
    EXPECT_FALSE(mesh.Intersect({{0, 0, -5}, {0, 0, 0}}, 0, kInf));
}

}  // namespace
}  // namespace zs
