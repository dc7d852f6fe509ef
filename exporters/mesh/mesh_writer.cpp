#include "exporters/mesh/mesh_writer.h"

#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <cctype>
#include <filesystem>
#include <memory>

#include "core/model/scene.h"

namespace zs {

namespace fs = std::filesystem;

void WriteMeshFile(const MeshData &mesh, const std::string &path) {
    const FileLoc loc{path};
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    // Binary where the format has it (smaller, faster to read, no rounding to decimal); OBJ
    // without its .mtl so that one file is written, and renamed, as a whole.
    const char *format = ext == ".ply"   ? "plyb"
                         : ext == ".obj" ? "objnomtl"
                         : ext == ".stl" ? "stlb"
                                         : nullptr;
    if (!format)
        throw SceneError(loc, "cannot write a mesh as '" + ext + "': use .ply, .obj or .stl");

    // One mesh, one node, one default material: the least Assimp's exporters accept. The scene
    // owns and frees everything it points to.
    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode();
    scene->mRootNode->mNumMeshes = 1;
    scene->mRootNode->mMeshes = new unsigned[1]{0};
    scene->mNumMaterials = 1;
    scene->mMaterials = new aiMaterial *[1] { new aiMaterial() };
    scene->mNumMeshes = 1;
    scene->mMeshes = new aiMesh *[1] { new aiMesh() };
    aiMesh *m = scene->mMeshes[0];
    m->mMaterialIndex = 0;
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
    m->mVertices = new aiVector3D[m->mNumVertices];
    for (unsigned i = 0; i < m->mNumVertices; ++i) {
        const Point3 &p = mesh.vertices[i];
        m->mVertices[i] = aiVector3D(float(p.x), float(p.y), float(p.z));
    }
    m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
    m->mFaces = new aiFace[m->mNumFaces];
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const auto &t = mesh.triangles[f];
        m->mFaces[f].mNumIndices = 3;
        m->mFaces[f].mIndices = new unsigned[3]{unsigned(t[0]), unsigned(t[1]), unsigned(t[2])};
    }

    // Same folder, so the rename is atomic; Assimp is told the format, so the name may differ.
    fs::path target(path);
    fs::path tmp = target.parent_path() / (".zeroset-tmp-" + target.filename().string());
    Assimp::Exporter exporter;
    std::error_code ec;
    if (exporter.Export(scene.get(), format, tmp.string()) != aiReturn_SUCCESS) {
        std::string err = exporter.GetErrorString();
        fs::remove(tmp, ec);
        throw SceneError(loc, "cannot write the mesh: " + err);
    }
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        throw SceneError(loc, "cannot rename the finished mesh into place: " + ec.message());
    }
}

}  // namespace zs
