// Triangle mesh files written through Assimp's exporters (`zeroset mesh -o`).
#pragma once

#include <string>

#include "core/model/mesh_desc.h"

namespace zs {

// Writes the mesh by extension, through Assimp's exporters: .ply binary little-endian PLY
// (`element vertex` with float x, y, z; `element face` with `property list uchar int
// vertex_index`), .obj (no material file), .stl (binary). Written to a temporary name beside
// `path` and renamed when complete, so a failure leaves no file. Throws SceneError(FileLoc{path})
// for an unknown extension or a failed write.
void WriteMeshFile(const MeshData &mesh, const std::string &path);

}  // namespace zs
