// mesh_import_precheck.h — what the importer checks in a mesh file's bytes before Assimp sees them:
// the sizes and counts its header declares against the bytes really there, so that no reader
// allocates, loops or recurses on a number the file cannot back. Cheap: one pass over the bytes
// at most, nothing decoded. What Assimp checks well itself (index ranges, after validation) is
// left to it.
//   .ply  — header syntax, every element's instances present (binary: walked exactly; ASCII:
//           token by token), list lengths within the bytes left
//   .stl  — a binary file's triangle count against its size
//   .obj  — text (no NUL byte)
//   .glb  — header length and chunk lengths within the file, then the JSON as for .gltf
//   .gltf — JSON nesting, array sizes, buffers/views/accessors within each other, the node
//           hierarchy a tree, no sparse accessors (Assimp 5.2 patches them unchecked)
#pragma once

#include <string_view>

namespace pv::interchange::detail {

// Throws MeshImportError (without the file name) for bytes that cannot be a sound file of the
// format `extension` (lower case, with the dot).
void precheck_mesh_bytes(std::string_view bytes, std::string_view extension);

}  // namespace pv::interchange::detail
