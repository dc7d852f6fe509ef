// LoadMeshFile: small ASCII PLY, OBJ and STL files read through Assimp, and the errors.
#include "importers/mesh_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/model/scene.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

class MeshFile : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("zeroset_mesh_file_" + std::to_string(getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string Write(const std::string &name, const std::string &text) {
        fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p.string();
    }
    fs::path dir_;
};

TEST_F(MeshFile, PlyCubeOfQuads) {
    std::string path = Write("cube.ply", R"(ply
format ascii 1.0
element vertex 8
property float x
property float y
property float z
element face 6
property list uchar int vertex_indices
end_header
-1 -1 -1
1 -1 -1
-1 1 -1
1 1 -1
-1 -1 1
1 -1 1
-1 1 1
1 1 3
4 0 2 3 1
4 4 5 7 6
4 0 1 5 4
4 2 6 7 3
4 0 4 6 2
4 1 3 7 5
)");
    MeshDesc d = LoadMeshFile(path);
    ASSERT_TRUE(d.data);
    EXPECT_EQ(d.file, path);
    EXPECT_EQ(d.data->vertices.size(), 8u);
    EXPECT_EQ(d.data->triangles.size(), 12u);
    EXPECT_TRUE(d.data->normals.empty());
    // Coordinates as written (no handedness conversion).
    bool found = false;
    for (const Point3 &v : d.data->vertices) found = found || v == Point3(1, 1, 3);
    EXPECT_TRUE(found);
}

TEST_F(MeshFile, ObjWithAndWithoutNormals) {
    std::string tet = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
    MeshDesc plain = LoadMeshFile(Write("tet.obj", tet + "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"));
    EXPECT_EQ(plain.data->vertices.size(), 4u);
    EXPECT_EQ(plain.data->triangles.size(), 4u);
    EXPECT_TRUE(plain.data->normals.empty());
    MeshDesc smooth = LoadMeshFile(Write(
        "tets.obj", tet + "vn -1 -1 -1\nvn 1 0 0\nvn 0 1 0\nvn 0 0 1\n"
                          "f 1//1 3//3 2//2\nf 1//1 2//2 4//4\nf 1//1 4//4 3//3\nf 2//2 3//3 4//4\n"
                          "f 1//1 2//2 3//3 4//4\n"));  // a quad, triangulated
    EXPECT_EQ(smooth.data->vertices.size(), 4u);
    EXPECT_EQ(smooth.data->triangles.size(), 6u);
    EXPECT_EQ(smooth.data->normals.size(), 4u);
    for (const auto &t : smooth.data->triangles)
        for (int i : t) EXPECT_TRUE(i >= 0 && i < 4);
}

TEST_F(MeshFile, StlVerticesAreJoined) {
    std::string path = Write("square.stl", R"(solid square
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 0 1 0
 endloop
endfacet
endsolid square
)");
    MeshDesc d = LoadMeshFile(path);
    EXPECT_EQ(d.data->vertices.size(), 4u);
    EXPECT_EQ(d.data->triangles.size(), 2u);
    EXPECT_TRUE(d.data->normals.empty());
}

TEST_F(MeshFile, Errors) {
    auto expectError = [](const std::string &path) {
        try {
            LoadMeshFile(path);
            ADD_FAILURE() << "no error for " << path;
        } catch (const SceneError &e) {
            EXPECT_EQ(e.Loc().file, path);
            EXPECT_FALSE(e.Message().empty());
        }
    };
    expectError((dir_ / "missing.ply").string());
    expectError(Write("broken.ply",
                      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                      "end_header\nnot a number\n"));
    expectError(Write("points.obj", "v 0 0 0\nv 1 0 0\n"));  // no faces
    expectError(Write("noise.stl", "\x01\x02 this is not a mesh"));
}

}  // namespace
}  // namespace zs
