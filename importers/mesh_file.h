// Triangle meshes from files: PLY, OBJ, STL and every other format Assimp reads.
#pragma once

#include <string>

#include "core/model/mesh_desc.h"

namespace zs {

// Reads every mesh of the file into one MeshData (triangulated, identical vertices joined; node
// transforms of the file's scene graph are not applied). Per-vertex normals are kept only if every
// mesh of the file has them (STL's facet normals are dropped: the face normal is the same).
// Coordinates are kept exactly as written: Assimp's formats are right-handed and zeroset's world
// is POV-Ray's left-handed one, but nothing is converted here (the scene's transform decides, e.g.
// scale <1,1,-1>). Winding is kept too: triangles counter-clockwise in the file have the face
// normal (b - a) x (c - a). Returns the desc with `file` = path. Throws SceneError(FileLoc{path})
// with Assimp's message if the file is missing or unreadable, or has no triangles.
MeshDesc LoadMeshFile(const std::string &path);

}  // namespace zs
