// Metaballs: kernels' isolated radii, field and gradient against finite differences, piece and
// event bookkeeping along rays, the Bernstein rejection, exact against certified intersection,
// scene input errors, animation, export bounds, and POV-Ray compare on the metaball scenes.
#include "core/shapes/blob.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "core/model/animate.h"
#include "core/solvers/root_solver.h"
#include "exporters/pov/blob_export.h"
#include "exporters/pov/pov_exporter.h"
#include "importers/native/native_importer.h"
#include "validate/compare.h"

namespace zs {
namespace {

using Type = BlobComponentDesc::Type;

const BlobKernel kAllKernels[] = {BlobKernel::Pov,      BlobKernel::Blender,
                                  BlobKernel::Wyvill,   BlobKernel::Nishimura,
                                  BlobKernel::Gaussian, BlobKernel::InverseSquare};

Material gMaterial;

Blob MakeBlob(BlobKernel k, double threshold, std::vector<BlobComponentDesc> comps,
              BlobBlend blend = BlobBlend::Sum) {
    BlobDesc d;
    d.kernel = k;
    d.threshold = threshold;
    d.blend = blend;
    d.components = std::move(comps);
    return Blob(Transform(), &gMaterial, &GetRootSolver("auto"), d);
}

BlobComponentDesc Point(Point3 c, double R, double s) {
    BlobComponentDesc p;
    p.a = c;
    p.radius = R;
    p.strength = s;
    return p;
}

// ---- kernels

// BlobTextures (POV-Ray's Determine_Textures): each component whose field is not zero at the
// point weighs |its field|, normalised; without a texture of its own it has the blob's.
TEST(BlobTextures, WeightsAreTheNormalisedAbsoluteFields) {
    BlobDesc d;
    d.threshold = 0.5;
    BlobComponentDesc a, b;
    a.a = {0, 0, 0};
    a.radius = 1;
    a.strength = 1;
    b.a = {0.5, 0, 0};
    b.radius = 1;
    b.strength = -0.5;
    d.components = {a, b};
    const Material own, blobs;
    const Transform shift = Transform::Translate({10, 0, 0});
    BlobTextures t(shift, d, {&own, &blobs});
    std::vector<WeightedTexture> w;
    t.At({10.25, 0, 0}, w);  // both at r² = 1/16: fields 0.8789... and −0.4394...
    ASSERT_EQ(w.size(), 2u);
    std::sort(w.begin(), w.end(), [](const WeightedTexture &x, const WeightedTexture &y) {
        return x.weight > y.weight;
    });
    EXPECT_EQ(w[0].texture, &own);
    EXPECT_NEAR(w[0].weight, 2.0 / 3, 1e-15);
    EXPECT_EQ(w[1].texture, &blobs);
    EXPECT_NEAR(w[1].weight, 1.0 / 3, 1e-15);
    w.clear();
    t.At({10.9, 0.9, 0}, w);  // beyond a's radius, inside b's: b alone
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].texture, &blobs);
    EXPECT_EQ(w[0].weight, 1);
    w.clear();
    t.At({0, 0, 0}, w);  // in render space, far from both
    EXPECT_TRUE(w.empty());
}

TEST(BlobKernel, DocumentedIsolatedRadii) {
    // Alone, s(1 − r²/R²)^k = T at r = R √(1 − (T/s)^(1/k)): POV-Ray (k = 2), threshold 0.6, R 2,
    // s 2 -> 1.345; Blender's defaults (k = 3, the same numbers) -> 1.1499.
    EXPECT_NEAR(MakeKernel(BlobKernel::Pov, 2, 2, 0.6, 1e-9).IsolatedRadius(0.6), 1.345, 5e-4);
    EXPECT_NEAR(MakeKernel(BlobKernel::Blender, 2, 2, 0.6, 1e-9).IsolatedRadius(0.6), 1.1499, 5e-4);
}

TEST(BlobKernel, IsolatedComponentHasAnalyticRadiusForEveryKernel) {
    for (BlobKernel k : kAllKernels) {
        for (double T : {0.3, 0.6, 0.9}) {
            Blob b = MakeBlob(k, T, {Point({0.5, -0.25, 1}, 1.7, 1.3)});
            double radius = MakeKernel(k, 1.7, 1.3, T, 1e-9).IsolatedRadius(T);
            ASSERT_GT(radius, 0) << BlobKernelName(k);
            // Along several directions from far away towards the centre.
            std::mt19937 rng(7);
            std::normal_distribution<double> n(0, 1);
            for (int i = 0; i < 20; ++i) {
                Vec3 d = Normalize(Vec3(n(rng), n(rng), n(rng)));
                Ray r{Point3(0.5, -0.25, 1) - d * 10, d * 0.5};
                auto h = b.Intersect(r, 0, kInf);
                ASSERT_TRUE(h) << BlobKernelName(k) << " T " << T << " trial " << i << " seed 7";
                // The cut-off of the infinite kernels moves the surface by at most 1e-4·T/|f'|.
                double tol = KernelHasFiniteSupport(k) ? 1e-7 : 1e-3;
                EXPECT_NEAR(h->t * 0.5, 10 - radius, tol) << BlobKernelName(k) << " T " << T;
            }
        }
    }
}

// ---- field and gradient

TEST(BlobField, GradientMatchesFiniteDifferencesForEveryKernelAndElement) {
    const unsigned seed = 11;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2.5, 2.5);
    std::vector<BlobComponentDesc> comps;
    comps.push_back(Point({0, 0, 0}, 1.8, 1));
    BlobComponentDesc seg = Point({-1, 0.2, 0}, 1.2, 0.8);
    seg.type = Type::Segment, seg.b = {1, -0.3, 0.4};
    comps.push_back(seg);
    BlobComponentDesc tri = Point({-1, -1, 0.5}, 1.0, 0.7);
    tri.type = Type::Triangle, tri.b = {1, -1, 0}, tri.c = {0, 1, -0.5};
    comps.push_back(tri);
    BlobComponentDesc ell = Point({0.5, 0.5, -0.5}, 1.5, -0.6);
    ell.type = Type::Ellipsoid, ell.size = {1.5, 0.6, 0.9}, ell.rotate = {10, 40, -20};
    comps.push_back(ell);
    BlobComponentDesc pl = Point({0, -0.5, 0.3}, 0.9, 0.9);
    pl.type = Type::Plane, pl.size = {0.8, 0.4, 0}, pl.rotate = {30, 0, 15};
    comps.push_back(pl);
    BlobComponentDesc cu = Point({-0.3, 0.4, -0.2}, 0.8, 0.5);
    cu.type = Type::Cube, cu.size = {0.5, 0.3, 0.6}, cu.rotate = {0, 25, 5};
    comps.push_back(cu);
    for (BlobKernel k : kAllKernels) {
        Blob b = MakeBlob(k, 0.5, comps);
        int checked = 0;
        for (int i = 0; i < 400; ++i) {
            Point3 p(u(rng), u(rng), u(rng));
            Vec3 g = b.FieldGradient(p);
            const double h = 1e-6;
            Vec3 fd;
            for (int a = 0; a < 3; ++a) {
                Point3 hi = p, lo = p;
                hi[a] += h, lo[a] -= h;
                fd[a] = (b.Field(hi) - b.Field(lo)) / (2 * h);
            }
            // Kinks (Nishimura's r = R/3, the inverse-square cap, support edges) are skipped by
            // comparing only where a slightly larger step agrees too.
            Vec3 fd2;
            for (int a = 0; a < 3; ++a) {
                Point3 hi = p, lo = p;
                hi[a] += 4 * h, lo[a] -= 4 * h;
                fd2[a] = (b.Field(hi) - b.Field(lo)) / (8 * h);
            }
            double scale = std::max(1.0, Length(fd));
            if (Length(fd - fd2) > 1e-5 * scale) continue;
            ++checked;
            EXPECT_LT(Length(g - fd), 1e-5 * scale) << BlobKernelName(k) << " at " << p.x << ","
                                                    << p.y << "," << p.z << " seed " << seed;
        }
        EXPECT_GT(checked, 300) << BlobKernelName(k);
    }
}

TEST(BlobField, ClosestFeatureDistancesAreExact) {
    // Triangle: above the face, beyond an edge, beyond a vertex.
    BlobComponentDesc tri = Point({0, 0, 0}, 10, 1);
    tri.type = Type::Triangle, tri.b = {2, 0, 0}, tri.c = {0, 2, 0};
    BlobPrimitive p(tri, MakeKernel(BlobKernel::Pov, 10, 1, 1, 1));
    auto r2 = [&](Point3 x) { return p.FeatureAt(x).R2(x); };
    EXPECT_NEAR(r2({0.5, 0.5, 3}), 9, 1e-12);
    EXPECT_NEAR(r2({1, -2, 0}), 4, 1e-12);
    EXPECT_NEAR(r2({-1, -1, 1}), 3, 1e-12);
    EXPECT_NEAR(r2({2, 2, 0}), 2, 1e-12);  // beyond the hypotenuse: distance √2
    // Cube element: clamped coordinates.
    BlobComponentDesc cu = Point({0, 0, 0}, 10, 1);
    cu.type = Type::Cube, cu.size = {1, 2, 3};
    BlobPrimitive c(cu, MakeKernel(BlobKernel::Blender, 10, 1, 1, 1));
    EXPECT_NEAR(c.FeatureAt({2, 0, 0}).R2({2, 0, 0}), 1, 1e-12);
    EXPECT_NEAR(c.FeatureAt({2, 3, 4}).R2({2, 3, 4}), 3, 1e-12);
    EXPECT_NEAR(c.FeatureAt({0.5, 1, -1}).R2({0.5, 1, -1}), 0, 1e-12);
}

// ---- ray bookkeeping

TEST(BlobRay, RayStartingInsideFindsTheExit) {
    Blob b = MakeBlob(BlobKernel::Pov, 0.6, {Point({0, 0, 0}, 2, 2)});
    double radius = MakeKernel(BlobKernel::Pov, 2, 2, 0.6, 1e-9).IsolatedRadius(0.6);
    ASSERT_TRUE(b.Inside({0.1, 0, 0}));
    auto h = b.Intersect({{0.1, 0, 0}, {1, 0, 0}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, radius - 0.1, 1e-9);
}

TEST(BlobRay, GrazingRaysHitJustInsideAndMissJustOutside) {
    Blob b = MakeBlob(BlobKernel::Blender, 0.6, {Point({0, 0, 0}, 2, 2)});
    double radius = MakeKernel(BlobKernel::Blender, 2, 2, 0.6, 1e-9).IsolatedRadius(0.6);
    for (double off : {1e-3, 1e-5}) {
        EXPECT_TRUE(b.Intersect({{-5, radius - off, 0}, {1, 0, 0}}, 0, kInf)) << off;
        EXPECT_FALSE(b.Intersect({{-5, radius + off, 0}, {1, 0, 0}}, 0, kInf)) << off;
    }
}

TEST(BlobRay, RayThroughManySupportsFindsEveryCrossing) {
    // 30 separated balls on a line, and a negative one between two that does not reach them.
    std::vector<BlobComponentDesc> comps;
    for (int i = 0; i < 30; ++i) comps.push_back(Point({3.0 * i, 0, 0}, 1.2, 1));
    comps.push_back(Point({1.5, 0, 0}, 0.2, -1));
    Blob b = MakeBlob(BlobKernel::Pov, 0.5, comps);
    double radius = MakeKernel(BlobKernel::Pov, 1.2, 1, 0.5, 1e-9).IsolatedRadius(0.5);
    HitList hits;
    b.AllIntersections({{-10, 0, 0}, {1, 0, 0}}, 0, kInf, hits);
    ASSERT_EQ(hits.Size(), 60);
    hits.Sort();
    for (int i = 0; i < 30; ++i) {
        EXPECT_NEAR(hits[2 * i].t, 10 + 3.0 * i - radius, 1e-8);
        EXPECT_NEAR(hits[2 * i + 1].t, 10 + 3.0 * i + radius, 1e-8);
    }
}

// A ray whose direction is so long that a component's support is a t-step below an ulp of t
// (a fuzz campaign's shadow ray from a hit 1e94 away: `a + window == a`, and the window loop never
// advanced; regressions/fuzz_scene_native/window-below-an-ulp-*). Two balls 1000 apart make the
// blob's t-span several ulps of 1 while one support is a thousandth of an ulp: Roots ends, and
// whatever it finds lies within the span.
TEST(BlobRay, WindowsShorterThanAnUlpStillAdvance) {
    Blob b = MakeBlob(BlobKernel::Pov, 0.5, {Point({0, 0, 0}, 1, 1), Point({1000, 0, 0}, 1, 1)});
    for (double X : {1e18, 1e30, 1e94}) {
        const Ray r{{-X, 0, 0}, {X, 0, 0}};
        HitList hits;
        b.AllIntersections(r, 0, kInf, hits);
        for (int i = 0; i < hits.Size(); ++i) EXPECT_NEAR(hits[i].t, 1.0, 1e-14) << X;
        EXPECT_NO_FATAL_FAILURE(b.Intersect(r, 0, kInf)) << X;
    }
}

TEST(BlobRay, PiecesPartitionEachSupportAndMatchTheField) {
    // Every element kind: pieces of one component are disjoint, and on each piece the quadratic
    // r² equals the exact closest-feature distance.
    const unsigned seed = 5;
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0, 1);
    BlobComponentDesc tri = Point({-1, -1, 0.5}, 1.0, 1);
    tri.type = Type::Triangle, tri.b = {1, -1, 0}, tri.c = {0, 1, -0.5};
    BlobComponentDesc cu = Point({0.3, 0.4, -0.2}, 0.8, 1);
    cu.type = Type::Cube, cu.size = {0.5, 0.3, 0.6}, cu.rotate = {0, 25, 5};
    BlobComponentDesc seg = Point({-1, 0.2, 0}, 1.2, 1);
    seg.type = Type::Segment, seg.b = {1, -0.3, 0.4};
    for (const BlobComponentDesc &c : {tri, cu, seg}) {
        BlobPrimitive p(c, MakeKernel(BlobKernel::Pov, c.radius, 1, 1, 1));
        for (int i = 0; i < 200; ++i) {
            Vec3 d = Normalize(Vec3(n(rng), n(rng), n(rng)));
            Point3 o = Point3(n(rng), n(rng), n(rng)) * 0.5 - d * 6;
            Ray r{o, d};
            std::vector<BlobPiece> pieces;
            AppendPieces(p, 0, r, RayReciprocal(r), 0, 20, pieces);
            for (size_t j = 0; j < pieces.size(); ++j) {
                EXPECT_LT(pieces[j].t0, pieces[j].t1);
                if (j > 0) {
                    EXPECT_LE(pieces[j - 1].t1, pieces[j].t0 + 1e-12);
                }
                for (double f : {0.1, 0.5, 0.9}) {
                    double t = pieces[j].t0 + f * (pieces[j].t1 - pieces[j].t0);
                    Point3 x = r(t);
                    EXPECT_NEAR(pieces[j].f.R2(x), p.FeatureAt(x).R2(x), 1e-9) << "seed " << seed;
                    EXPECT_LT(pieces[j].f.R2(x), c.radius * c.radius * (1 + 1e-9));
                }
            }
        }
    }
}

TEST(BlobRay, ExactAndCertifiedIntersectionsAgree) {
    // The same field traced exactly (sum of one polynomial kernel component per support) and by
    // the Lipschitz tracer (a max blend of disjoint components is the same field).
    const unsigned seed = 3;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<BlobComponentDesc> comps;
    for (int i = 0; i < 6; ++i)
        comps.push_back(Point({4.0 * i - 10, u(rng), u(rng)}, 1.5, 1 + 0.5 * u(rng)));
    for (BlobKernel k : {BlobKernel::Pov, BlobKernel::Blender, BlobKernel::Wyvill}) {
        Blob exact = MakeBlob(k, 0.4, comps, BlobBlend::Sum);
        Blob cert = MakeBlob(k, 0.4, comps, BlobBlend::Max);
        ASSERT_TRUE(exact.Exact());
        ASSERT_FALSE(cert.Exact());
        for (int i = 0; i < 300; ++i) {
            Ray r{{u(rng) * 12, u(rng) * 2, -8}, Normalize(Vec3(u(rng) * 0.3, u(rng) * 0.1, 1))};
            auto a = exact.Intersect(r, 0, kInf), b = cert.Intersect(r, 0, kInf);
            ASSERT_EQ(bool(a), bool(b)) << BlobKernelName(k) << " ray " << i << " seed " << seed;
            if (a) {
                EXPECT_NEAR(a->t, b->t, 1e-6) << BlobKernelName(k) << " ray " << i;
            }
        }
    }
}

TEST(BlobRay, HitsLieOnTheSurfaceWithOutwardNormals) {
    const unsigned seed = 17;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<BlobComponentDesc> comps;
    for (int i = 0; i < 40; ++i)
        comps.push_back(Point({u(rng) * 3, u(rng) * 3, u(rng) * 3}, 1.2, 1));
    comps.push_back(Point({0, 0, 0}, 1.5, -1.5));
    for (BlobKernel k : kAllKernels) {
        Blob b = MakeBlob(k, 0.6, comps);
        int hits = 0;
        for (int i = 0; i < 200; ++i) {
            Vec3 d = Normalize(Vec3(u(rng), u(rng), u(rng)));
            Ray r{-d * 15 + Vec3(u(rng), u(rng), u(rng)), d};
            auto h = b.Intersect(r, 0, kInf);
            if (!h) continue;
            ++hits;
            SurfaceInteraction si = b.Surface(r, h->t);
            EXPECT_NEAR(b.Field(si.p), 0.6, 1e-6 * std::max(1.0, Length(b.FieldGradient(si.p))))
                << BlobKernelName(k) << " ray " << i << " seed " << seed;
            EXPECT_LT(Dot(si.n, d), 0) << BlobKernelName(k) << " ray " << i;
            EXPECT_FALSE(b.Inside(r(h->t * (1 - 1e-6)))) << BlobKernelName(k) << " ray " << i;
        }
        EXPECT_GT(hits, 50) << BlobKernelName(k);
    }
}

TEST(BlobRay, ExactFirstHitMatchesDenseSamplingOnEverySkeleton) {
    // Random blobs of every element kind with the polynomial kernels (the exact path), against
    // the first sign change of the field sampled every 1e-3 along the ray.
    const unsigned seed = 41;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for (BlobKernel k : {BlobKernel::Pov, BlobKernel::Blender, BlobKernel::Wyvill}) {
        std::vector<BlobComponentDesc> comps;
        for (int i = 0; i < 12; ++i) {
            BlobComponentDesc c = Point({u(rng) * 2, u(rng) * 2, u(rng) * 2}, 0.8 + 0.4 * u(rng),
                                        i == 11 ? -1.5 : 1 + 0.3 * u(rng));
            c.type = Type(i % 6);
            c.b = c.a + Vec3(u(rng), u(rng), u(rng));
            c.c = c.a + Vec3(u(rng), u(rng), u(rng));
            c.size = {0.3 + 0.2 * u(rng), 0.3 + 0.2 * u(rng), 0.3 + 0.2 * u(rng)};
            c.rotate = {40 * u(rng), 40 * u(rng), 40 * u(rng)};
            comps.push_back(c);
        }
        Blob b = MakeBlob(k, 0.5, comps);
        ASSERT_TRUE(b.Exact());
        int compared = 0;
        for (int i = 0; i < 150; ++i) {
            Vec3 d = Normalize(Vec3(u(rng), u(rng), u(rng)));
            Ray r{-d * 6 + Vec3(u(rng), u(rng), u(rng)), d};
            auto h = b.Intersect(r, 0, 12);
            // Dense reference: the first sample where the field crosses T, bracketed.
            double prev = b.Field(r(0)) - 0.5, ref = -1;
            for (int j = 1; j <= 12000 && ref < 0; ++j) {
                double g = b.Field(r(j * 1e-3)) - 0.5;
                if ((g > 0) != (prev > 0)) ref = j * 1e-3;
                prev = g;
            }
            if (ref < 0) {
                // No sampled crossing: a hit may only be a touch between samples.
                if (h) {
                    EXPECT_LT(std::abs(b.Field(r(h->t)) - 0.5), 1e-6);
                }
                continue;
            }
            ++compared;
            ASSERT_TRUE(h) << BlobKernelName(k) << " ray " << i << " seed " << seed << " ref "
                           << ref;
            // The exact hit is at or before the sampled crossing (a thin sliver between samples
            // can come first), never after it.
            EXPECT_LE(h->t, ref + 1e-9) << BlobKernelName(k) << " ray " << i << " seed " << seed;
            if (h->t < ref - 1e-3 - 1e-9) {
                EXPECT_LT(std::abs(b.Field(r(h->t)) - 0.5), 1e-6)
                    << BlobKernelName(k) << " ray " << i;
            }
        }
        EXPECT_GT(compared, 30) << BlobKernelName(k);
    }
}

// ---- Bernstein rejection

TEST(BlobBernstein, NeverRejectsASegmentWithARoot) {
    const unsigned seed = 23;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1), c(-1, 1);
    int rejectedRootless = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        int degree = trial % 2 ? 4 : 6;
        double len = 0.01 + 10 * u(rng);
        // A polynomial with a real root in (0, len): (u − root) times random factors.
        double root = len * u(rng);
        Polynomial p = Polynomial::Linear(-root, 1);
        for (int i = 1; i < degree; ++i) p = p * Polynomial::Linear(c(rng) * len * 2, c(rng));
        p = p * (c(rng) * 10);
        ASSERT_FALSE(BernsteinSameSign(&p[0], p.Degree(), len))
            << "trial " << trial << " seed " << seed << " root " << root << " len " << len;
        // A positive polynomial must often be rejected (the test is useful, not just safe).
        Polynomial q = Polynomial::Constant(1 + u(rng));
        for (int i = 0; i < degree / 2; ++i) {
            Polynomial f = Polynomial::Linear(c(rng), c(rng));
            q = q + f * f;
        }
        q.SetDegree(degree);
        rejectedRootless += BernsteinSameSign(&q[0], degree, len * 0.1);
    }
    EXPECT_GT(rejectedRootless, 5000);
}

// ---- scene input

std::string Scene(const std::string &objects) { return "zeroset: 1\nobjects:\n" + objects; }

void ExpectError(const std::string &objects, int line, int column, const std::string &what) {
    try {
        ParseNativeScene(Scene(objects), "t.yaml");
        ADD_FAILURE() << "accepted: " << objects;
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().line, line) << e.what();
        EXPECT_EQ(e.Loc().column, column) << e.what();
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}

TEST(BlobScene, BadInputIsRefusedWithItsLocation) {
    ExpectError("  - blob: { components: [ { point: [0, 0, 0], radius: 0 } ] }\n", 3, 55,
                "radius must be > 0");
    ExpectError("  - blob: { threshold: -1, components: [ { point: [0, 0, 0] } ] }\n", 3, 24,
                "threshold must be > 0");
    ExpectError("  - blob: { components: [] }\n", 3, 11, "empty skeleton");
    ExpectError("  - blob: { components: [ { point: [0, 0, 0], strength: 0 } ] }\n", 3, 57,
                "non-zero");
    ExpectError("  - blob: { kernel: cubic, components: [ { point: [0, 0, 0] } ] }\n", 3, 21,
                "unknown kernel");
    ExpectError("  - blob: { components: [ { triangle: [[0,0,0], [1,1,1], [2,2,2]] } ] }\n", 3, 39,
                "degenerate");
    ExpectError("  - blob: { components: [ { point: [0, 0, 0], colour: 1 } ] }\n", 3, 47,
                "unknown key 'colour'");
    ExpectError(
        "  - blob:\n      components: [ { point: [0, 0, 0] } ]\n"
        "      animate: [ { component: 3, param: radius, keys: [[0, 1]] } ]\n",
        5, 31, "does not exist");
    ExpectError("  - blob_tree: { root: { blend: [] } }\n", 3, 33, "needs a list");
}

TEST(BlobScene, ParsesEveryElementAndGenerates) {
    SceneDesc s = ParseNativeScene(
        Scene("  - blob:\n"
              "      kernel: blender\n"
              "      blend: max\n"
              "      components:\n"
              "        - { point: [1, 2, 3], radius: 1.5, strength: -1 }\n"
              "        - { segment: [[0, 0, 0], [1, 0, 0]] }\n"
              "        - { triangle: [[0, 0, 0], [1, 0, 0], [0, 1, 0]] }\n"
              "        - { ellipsoid: [0, 0, 0], size: [1, 2, 3], rotate: [0, 90, 0] }\n"
              "        - { plane: [0, 0, 0], size: [1, 2] }\n"
              "        - { cube: [0, 0, 0], size: [1, 2, 3] }\n"
              "      generate: { count: 50, seed: 9, box: [[0, 0, 0], [1, 1, 1]], radius: [0.1, "
              "0.2] }\n"),
        "t.yaml");
    const auto &b = std::get<BlobDesc>(s.objects[0].shape);
    EXPECT_EQ(b.kernel, BlobKernel::Blender);
    EXPECT_EQ(b.blend, BlobBlend::Max);
    EXPECT_DOUBLE_EQ(b.threshold, 0.6);
    ASSERT_EQ(b.components.size(), 56u);
    EXPECT_EQ(b.components[0].strength, -1);
    EXPECT_EQ(b.components[4].size, Vec3(1, 2, 0));
    for (size_t i = 6; i < 56; ++i) {
        EXPECT_TRUE(Bounds3({0, 0, 0}, {1, 1, 1}).Inside(b.components[i].a));
        EXPECT_GE(b.components[i].radius, 0.1);
        EXPECT_LE(b.components[i].radius, 0.2);
    }
    // Deterministic: the same seed, the same points.
    SceneDesc again = ParseNativeScene(Scene("  - blob: { generate: { count: 50, seed: 9, box: "
                                             "[[0, 0, 0], [1, 1, 1]], radius: [0.1, 0.2] } }\n"),
                                       "u.yaml");
    EXPECT_EQ(std::get<BlobDesc>(again.objects[0].shape).components[7].a, b.components[13].a);
}

// ---- animation

TEST(BlobAnimation, TracksInterpolateLinearlyAndSmoothly) {
    BlobTrackDesc t;
    t.times = {1, 3};
    t.values = {{0, 0, 0}, {2, 4, 6}};
    EXPECT_EQ(EvalTrack(t, 0), Vec3(0, 0, 0));
    EXPECT_EQ(EvalTrack(t, 5), Vec3(2, 4, 6));
    EXPECT_NEAR(EvalTrack(t, 1.5).x, 0.5, 1e-12);
    t.interp = BlobTrackDesc::Interp::Smooth;
    EXPECT_NEAR(EvalTrack(t, 1.5).x, 2 * (0.0625 * 2.5), 1e-12);  // u = 1/4: u²(3 − 2u)
    EXPECT_NEAR(EvalTrack(t, 2).y, 2, 1e-12);
}

TEST(BlobAnimation, SceneAtTimeMovesComponentsAndThreshold) {
    SceneDesc s = ParseNativeScene(
        Scene(
            "  - blob:\n"
            "      components: [ { point: [0, 0, 0] } ]\n"
            "      animate:\n"
            "        - { component: 0, param: position, keys: [[0, [0, 0, 0]], [2, [4, 0, 0]]] }\n"
            "        - { param: threshold, keys: [[0, 1], [2, 0.5]] }\n"),
        "t.yaml");
    EXPECT_TRUE(SceneIsAnimated(s));
    SceneDesc at = SceneAtTime(s, 1);
    const auto &b = std::get<BlobDesc>(at.objects[0].shape);
    EXPECT_EQ(b.components[0].a, Vec3(2, 0, 0));
    EXPECT_DOUBLE_EQ(b.threshold, 0.75);
    EXPECT_FALSE(SceneIsAnimated(at));
    // The export animates with clock.
    std::string pov = ExportPov(s, {});
    EXPECT_NE(pov.find("clock"), std::string::npos);
}

// ---- export

TEST(BlobExport, PovKernelIsABlobOthersAnIsosurfaceWithASafeGradient) {
    BlobDesc d;
    d.kernel = BlobKernel::Pov;
    d.threshold = 0.6;
    d.components = {Point({0, 0, 0}, 2, 2), Point({1, 0, 0}, 1, -1)};
    BlobComponentDesc seg = Point({0, 1, 0}, 1, 1);
    seg.type = Type::Segment, seg.b = {1, 1, 0};
    d.components.push_back(seg);
    std::string text = ExportBlobPov(d, {}, 0, 1, false, 0);
    EXPECT_NE(text.find("blob {"), std::string::npos);
    EXPECT_NE(text.find("cylinder { <0, 1, 0>, <1, 1, 0>, 1, strength 1 }"), std::string::npos);
    EXPECT_NE(text.find("strength -1"), std::string::npos);
    // Every other kernel: the gradient bound holds on random pairs of points.
    const unsigned seed = 31;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-3, 3);
    BlobComponentDesc ell = Point({0.5, 0.5, -0.5}, 1.5, 0.6);
    ell.type = Type::Ellipsoid, ell.size = {1.5, 0.6, 0.9};
    d.components.push_back(ell);
    for (BlobKernel k : kAllKernels) {
        d.kernel = k;
        std::string iso = ExportBlobPov(d, {}, 0, 1, false, 0);
        if (k != BlobKernel::Pov) {
            EXPECT_NE(iso.find("isosurface {"), std::string::npos);
        }
        double G = BlobMaxGradient(d);
        double worst = 0;
        for (int i = 0; i < 20000; ++i) {
            Point3 p(u(rng), u(rng), u(rng));
            Point3 q = p + Vec3(u(rng), u(rng), u(rng)) * 0.01;
            worst = std::max(
                worst, std::abs(BlobExportField(d, p) - BlobExportField(d, q)) / Length(p - q));
        }
        EXPECT_LE(worst, G) << BlobKernelName(k) << " seed " << seed;
        EXPECT_GT(worst, 0.2 * G) << BlobKernelName(k) << ": the bound is needlessly loose";
    }
}

TEST(BlobExport, ClampedTermsKeepTheSurfaceAndTheBoundHolds) {
    // All-positive blobs export min(k, 2T) terms: same inside/outside as the native field, and the
    // branch-and-bound gradient bound holds for the exported function.
    const unsigned seed = 37;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2, 2);
    BlobDesc d;
    d.threshold = 0.5;
    for (int i = 0; i < 5; ++i)
        d.components.push_back(Point({u(rng), u(rng) * 0.5, u(rng) * 0.5}, 1.4, 1.5));
    BlobComponentDesc cu = Point({0, 0.5, 0}, 0.9, 1.2);
    cu.type = Type::Cube, cu.size = {0.4, 0.3, 0.5}, cu.rotate = {10, 20, 30};
    d.components.push_back(cu);
    for (BlobKernel k : kAllKernels) {
        d.kernel = k;
        Blob b(Transform(), &gMaterial, &GetRootSolver("auto"), d);
        double G = BlobMaxGradient(d), worst = 0;
        for (int i = 0; i < 20000; ++i) {
            Point3 p(u(rng) * 1.5, u(rng), u(rng));
            double fe = BlobExportField(d, p);
            // Same side of the surface, away from it (the cut-off of infinite kernels is 1e-4·T).
            if (std::abs(b.Field(p) - d.threshold) > 1e-3) {
                EXPECT_EQ(fe < 0, b.Inside(p)) << BlobKernelName(k) << " seed " << seed;
            }
            Point3 q = p + Vec3(u(rng), u(rng), u(rng)) * 0.005;
            worst = std::max(worst, std::abs(fe - BlobExportField(d, q)) / Length(p - q));
        }
        EXPECT_LE(worst, G) << BlobKernelName(k) << " seed " << seed;
        EXPECT_GT(worst, 0.3 * G) << BlobKernelName(k) << ": the bound is needlessly loose";
    }
}

// ---- against POV-Ray

bool HavePovray() { return std::system("command -v povray > /dev/null 2>&1") == 0; }

class BlobCompare : public ::testing::TestWithParam<const char *> {};

TEST_P(BlobCompare, ScenePassesAgainstPovray) {
    if (!HavePovray()) GTEST_SKIP() << "povray not on PATH";
    std::string path = std::string(ZEROSET_SOURCE_DIR) + "/scenes/" + GetParam();
    SceneDesc scene = LoadNativeScene(path);
    CompareOptions opt;
    opt.width = 96;
    opt.height = 72;
    CompareOutcome out = CompareWithPovray(scene, opt);
    ASSERT_NE(out.exitCode, 2) << out.message;
    for (const ImageCheck &c : out.checks)
        EXPECT_TRUE(c.pass) << GetParam() << " " << c.name << ": " << c.detail;
    EXPECT_EQ(out.exitCode, 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenes, BlobCompare,
                         ::testing::Values("metaballs_blend.yaml", "metaballs_kernels.yaml",
                                           "metaballs_carve.yaml", "metaballs_skeletons.yaml",
                                           "metaballs_molecule.yaml", "metaballs_blobtree.yaml",
                                           "metaballs_animation.yaml", "metaballs_blends.yaml"),
                         [](const auto &info) {
                             std::string s = info.param;
                             s = s.substr(10, s.size() - 15);
                             return s;
                         });

}  // namespace
}  // namespace zs
