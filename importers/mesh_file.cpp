#include "importers/mesh_file.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>

#include "core/model/scene.h"

namespace zs {

MeshDesc LoadMeshFile(const std::string &path) {
    FileLoc loc{path};
    if (!std::filesystem::is_regular_file(path))
        throw SceneError(loc, "cannot read mesh: no such file");
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });

    Assimp::Importer importer;
    unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices;
    if (ext == ".stl") {
        // Facet normals would keep the corners of adjacent facets apart.
        importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
        flags |= aiProcess_RemoveComponent;
    }
    const aiScene *scene = importer.ReadFile(path, flags);
    if (!scene)
        throw SceneError(loc, std::string("cannot read mesh: ") + importer.GetErrorString());

    auto data = std::make_shared<MeshData>();
    bool allNormals = scene->mNumMeshes > 0, allUvs = scene->mNumMeshes > 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        allNormals = allNormals && scene->mMeshes[m]->mNormals != nullptr;
        allUvs = allUvs && scene->mMeshes[m]->mTextureCoords[0] != nullptr;
    }
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh *mesh = scene->mMeshes[m];
        const int base = static_cast<int>(data->vertices.size());
        for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
            const aiVector3D &v = mesh->mVertices[i];
            data->vertices.push_back({v.x, v.y, v.z});
            if (allNormals) {
                const aiVector3D &n = mesh->mNormals[i];
                data->normals.push_back({n.x, n.y, n.z});
            }
        }
        // Points and lines survive triangulation as 1- and 2-index faces: skipped.
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace &face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            data->triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                       base + static_cast<int>(face.mIndices[1]),
                                       base + static_cast<int>(face.mIndices[2])});
            if (allUvs) {
                // The first set of texture coordinates (a PLY's s, t or u, v), per corner.
                std::array<float, 6> uv;
                for (int k = 0; k < 3; ++k) {
                    const aiVector3D &c = mesh->mTextureCoords[0][face.mIndices[k]];
                    uv[2 * k] = c.x, uv[2 * k + 1] = c.y;
                }
                data->uvs.push_back(uv);
            }
        }
    }
    if (data->triangles.empty())
        throw SceneError(loc, "cannot read mesh: the file has no triangles");
    return MeshDesc{std::move(data), path};
}

}  // namespace zs
