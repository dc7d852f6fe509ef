// zeroset mesh: vertices on the surface, closed oriented manifolds with the right Euler
// characteristic (sphere 2, torus 0, a hollow sphere 4), object selection, --box, the errors, and
// files that read back through LoadMeshFile.
#include "exporters/mesh/implicit_mesher.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/build/build.h"
#include "core/shapes/blob.h"
#include "exporters/mesh/mesh_writer.h"
#include "importers/mesh_file.h"
#include "importers/native/native_importer.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

SceneDesc Scene(const std::string &objects) {
    return ParseNativeScene("zeroset: 1\nobjects:\n" + objects, "mesh_test.yaml");
}

MesherOptions Options(int resolution, int object = -1) {
    MesherOptions o;
    o.resolution = resolution;
    o.object = object;
    return o;
}

// Every directed edge once and its reverse once: closed, manifold along edges, and consistently
// oriented. Returns V - E + F.
int CheckClosedOriented(const MeshData &m) {
    std::map<std::pair<int, int>, int> directed;
    for (const auto &t : m.triangles)
        for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}]++;
    int bad = 0;
    for (const auto &[e, n] : directed) {
        auto rev = directed.find({e.second, e.first});
        if (n != 1 || rev == directed.end() || rev->second != 1) ++bad;
    }
    EXPECT_EQ(bad, 0) << "edges not shared by exactly two consistently oriented faces";
    const int edges = int(directed.size() / 2);
    return int(m.vertices.size()) - edges + int(m.triangles.size());
}

TEST(ImplicitMesher, SphereVerticesLieOnTheSurface) {
    const Point3 c{1, 2, 3};
    const double r = 1.5;
    MeshResult res = MeshObjects(
        Scene("  - sphere: {radius: 1.5}\n    transform: [{translate: [1, 2, 3]}]\n"), Options(32));
    const MeshData &m = res.mesh;
    ASSERT_GT(m.triangles.size(), 500u);
    double worst = 0;
    for (const Point3 &p : m.vertices) worst = std::max(worst, std::abs(Distance(p, c) - r));
    EXPECT_LT(worst, 1e-8);
    EXPECT_LE(worst, res.stats.vertexTolerance * 1.01 + 1e-15);
    EXPECT_EQ(CheckClosedOriented(m), 2);
    // Outward: (b - a) x (c - a) points away from the centre.
    for (const auto &t : m.triangles) {
        const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
        ASSERT_GT(Dot(Cross(b - a, d - a), a - c), 0);
    }
    // The chordal error is about what facet distance asks (size / 10, size = diagonal / 32).
    const double size = 2 * r * 1.04 * std::sqrt(3.0) / 32;
    EXPECT_GT(res.stats.maxCentroidDistance, 0);
    EXPECT_LT(res.stats.maxCentroidDistance, size / 5);
    EXPECT_EQ(res.stats.vertices, m.vertices.size());
    EXPECT_EQ(res.stats.triangles, m.triangles.size());
    EXPECT_EQ(res.stats.objects, 1);
}

TEST(ImplicitMesher, ResolutionRefines) {
    SceneDesc s = Scene("  - sphere: {radius: 1}\n");
    // Past the point where facet distance (size / 10) rules, facets follow the size: 4x finer,
    // about 16x the triangles.
    size_t coarse = MeshObjects(s, Options(16)).mesh.triangles.size();
    size_t fine = MeshObjects(s, Options(64)).mesh.triangles.size();
    EXPECT_GT(fine, 4 * coarse) << coarse << " -> " << fine;
}

TEST(ImplicitMesher, TorusHasGenusOne) {
    MeshResult res = MeshObjects(Scene("  - torus: {major: 1, minor: 0.3}\n"), Options(48));
    EXPECT_EQ(CheckClosedOriented(res.mesh), 0);
    // POV-Ray's torus lies in the xz-plane: (sqrt(x² + z²) - R)² + y² = r².
    double worst = 0;
    for (const Point3 &p : res.mesh.vertices)
        worst = std::max(worst, std::abs(std::hypot(std::hypot(p.x, p.z) - 1, p.y) - 0.3));
    EXPECT_LT(worst, 1e-8);
}

TEST(ImplicitMesher, HollowSphereHasTwoComponents) {
    // CSG through the same oracle; the inner surface faces inwards (out of the solid).
    MeshResult res = MeshObjects(
        Scene("  - difference:\n      - sphere: {radius: 1}\n      - sphere: {radius: 0.6}\n"),
        Options(32));
    EXPECT_EQ(CheckClosedOriented(res.mesh), 4);
    int inner = 0;
    for (const auto &t : res.mesh.triangles) {
        const Point3 &a = res.mesh.vertices[t[0]], &b = res.mesh.vertices[t[1]],
                     &c = res.mesh.vertices[t[2]];
        if (Length(a) < 0.8) {
            ++inner;
            EXPECT_LT(Dot(Cross(b - a, c - a), a), 0);
        }
    }
    EXPECT_GT(inner, 50);
}

TEST(ImplicitMesher, BlobVerticesSitOnTheThreshold) {
    SceneDesc s = Scene(
        "  - blob:\n      kernel: blender\n      threshold: 0.6\n      components:\n"
        "        - { point: [-0.85, 0, 0], radius: 1.739283, strength: 2 }\n"
        "        - { point: [0.85, 0, 0], radius: 1.739283, strength: 2 }\n");
    MeshResult res = MeshObjects(s, Options(40));
    EXPECT_EQ(CheckClosedOriented(res.mesh), 2);
    BuiltObjects built = BuildObjects(s, "");
    const auto *blob = dynamic_cast<const Blob *>(built.shapes[0].get());
    ASSERT_NE(blob, nullptr);
    double worst = 0;
    for (const Point3 &p : res.mesh.vertices)
        worst = std::max(worst, std::abs(blob->Field(p) - blob->Threshold()));
    EXPECT_LT(worst, 1e-7);
}

TEST(ImplicitMesher, ObjectSelection) {
    SceneDesc s = Scene(
        "  - sphere: {radius: 1}\n"
        "  - sphere: {radius: 0.5}\n    transform: [{translate: [10, 0, 0]}]\n");
    MeshResult second = MeshObjects(s, Options(16, 1));
    for (const Point3 &p : second.mesh.vertices) ASSERT_NEAR(Distance(p, {10, 0, 0}), 0.5, 1e-8);
    MeshResult first = MeshObjects(s, Options(16, 0));
    for (const Point3 &p : first.mesh.vertices) ASSERT_NEAR(Length(p), 1, 1e-8);
    // All: each meshed on its own, concatenated in order.
    MeshResult all = MeshObjects(s, Options(16));
    EXPECT_EQ(all.stats.objects, 2);
    EXPECT_EQ(all.mesh.vertices.size(), first.mesh.vertices.size() + second.mesh.vertices.size());
    EXPECT_EQ(all.mesh.triangles.size(),
              first.mesh.triangles.size() + second.mesh.triangles.size());
    EXPECT_EQ(CheckClosedOriented(all.mesh), 4);
    EXPECT_THROW(MeshObjects(s, Options(16, 2)), std::invalid_argument);
    EXPECT_THROW(MeshObjects(s, Options(16, -2)), std::invalid_argument);
}

TEST(ImplicitMesher, UnboundedObjectNeedsABox) {
    SceneDesc s = Scene("  - sphere: {radius: 1}\n  - plane: {normal: [0, 1, 0], distance: 0}\n");
    try {
        MeshObjects(s, Options(16));
        FAIL() << "an unbounded plane was meshed without --box";
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().line, 4) << e.what();
        EXPECT_NE(std::string(e.what()).find("unbounded"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--box"), std::string::npos) << e.what();
    }
    // Clipped by the box: the half-space y < 0 becomes a closed slab.
    MesherOptions o = Options(12, 1);
    o.box = Bounds3({-1, -1, -1}, {1, 1, 1});
    MeshResult res = MeshObjects(s, o);
    EXPECT_EQ(CheckClosedOriented(res.mesh), 2);
    for (const Point3 &p : res.mesh.vertices) {
        ASSERT_TRUE(
            Bounds3({-1 - 1e-8, -1 - 1e-8, -1 - 1e-8}, {1 + 1e-8, 1e-8, 1 + 1e-8}).Inside(p))
            << p.x << " " << p.y << " " << p.z;
    }
    // A box the object does not meet.
    o.object = 0;
    o.box = Bounds3({5, 5, 5}, {6, 6, 6});
    EXPECT_THROW(MeshObjects(s, o), SceneError);
}

TEST(ImplicitMesher, BadResolutionIsRefused) {
    SceneDesc s = Scene("  - sphere: {radius: 1}\n");
    for (int r : {0, 3, 1025, -5}) {
        try {
            MeshObjects(s, Options(r));
            FAIL() << "resolution " << r << " accepted";
        } catch (const std::invalid_argument &e) {
            EXPECT_NE(std::string(e.what()).find("4..1024"), std::string::npos) << e.what();
        }
    }
}

TEST(ImplicitMesher, VertexCapStopsWithAnError) {
    MesherOptions o = Options(256);
    o.maxVertices = 500;
    try {
        MeshObjects(Scene("  - sphere: {radius: 1}\n"), o);
        FAIL() << "the vertex cap did not stop the meshing";
    } catch (const SceneError &e) {
        EXPECT_EQ(e.Loc().line, 3) << e.what();
        EXPECT_NE(std::string(e.what()).find("--max-vertices"), std::string::npos) << e.what();
    }
}

class MeshFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("zeroset_mesher_" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(MeshFiles, WrittenFilesReadBack) {
    MeshResult res = MeshObjects(Scene("  - torus: {major: 1, minor: 0.4}\n"), Options(16));
    for (const char *name : {"t.ply", "t.obj", "t.stl", "T.PLY"}) {
        const std::string path = (dir_ / name).string();
        WriteMeshFile(res.mesh, path);
        MeshDesc back = LoadMeshFile(path);
        EXPECT_EQ(back.data->vertices.size(), res.mesh.vertices.size()) << name;
        ASSERT_EQ(back.data->triangles.size(), res.mesh.triangles.size()) << name;
        // Same winding; coordinates rounded to float.
        for (size_t i = 0; i < res.mesh.triangles.size(); i += 97) {
            const auto &t = back.data->triangles[i];
            const auto &u = res.mesh.triangles[i];
            for (int k = 0; k < 3; ++k)
                EXPECT_LT(Distance(back.data->vertices[t[k]], res.mesh.vertices[u[k]]), 1e-6)
                    << name << " triangle " << i;
        }
    }
    // Nothing but the files themselves: no temporary left, no .mtl beside the .obj.
    int files = 0;
    for (const auto &e : fs::directory_iterator(dir_)) {
        ++files;
        EXPECT_EQ(e.path().filename().string().rfind(".zeroset-tmp", 0), std::string::npos);
    }
    EXPECT_EQ(files, 4);
}

TEST_F(MeshFiles, UnknownExtensionOrFolderWritesNothing) {
    MeshResult res = MeshObjects(Scene("  - sphere: {radius: 1}\n"), Options(8));
    EXPECT_THROW(WriteMeshFile(res.mesh, (dir_ / "m.xyz").string()), SceneError);
    EXPECT_THROW(WriteMeshFile(res.mesh, (dir_ / "no-such-dir" / "m.ply").string()), SceneError);
    EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace zs
