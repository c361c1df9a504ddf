#pragma once
// PLY meshes, read by palpate itself (assimp's PLY reader skips a binary
// body's first bytes when they look like white space, and trusts face
// indices): the vertex element's x, y, z and the face element's index lists,
// every index checked, polygons split into fans.

#include <filesystem>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::core::detail {

/// Vertices in file order, exact duplicates welded into their first
/// occurrence (as read_mesh does for every format). Throws InputError naming
/// the file and the element for a malformed file, a non-finite vertex, a face
/// of fewer than 3 indices or an index out of range.
[[nodiscard]] TriangleMesh read_ply_mesh(const std::filesystem::path& path);

}  // namespace palpate::core::detail
