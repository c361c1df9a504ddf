#pragma once
// The mesh formats, read by palpate itself: assimp aborts on some malformed
// files (an OFF declaring more vertices than it holds fails an assertion in
// its triangulation), drops NaN vertices and faces that point past the vertex
// list without a word, and skips a binary PLY body's first bytes when they
// look like white space. These readers check every count against the file
// before anything is allocated, every index and every number, and name the
// file and the line or element at fault.
//
// Each returns the vertices in file order, exact duplicates welded into their
// first occurrence, and the polygons split into fans, in file order.
// Each throws InputError naming the file (and line or element) for a
// malformed file, a non-finite vertex, a face of fewer than 3 corners or an
// index out of range.

#include <filesystem>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::core::detail {

/// PLY, ascii or binary: the vertex element's x, y, z and the face element's
/// index list.
[[nodiscard]] TriangleMesh read_ply_mesh(const std::filesystem::path& path);

/// Wavefront OBJ: `v` and `f` statements (corners `i`, `i/t`, `i//n`, `i/t/n`,
/// negative indices counting back from the last vertex); texture, normal,
/// grouping and material statements are carried past.
[[nodiscard]] TriangleMesh read_obj_mesh(const std::filesystem::path& path);

/// STL, binary (its size must be 84 + 50 bytes a triangle) or ascii (`solid`).
[[nodiscard]] TriangleMesh read_stl_mesh(const std::filesystem::path& path);

/// OFF (also COFF, NOFF, CNOFF: the extra per-vertex values are carried
/// past): counts, one vertex a line, one face a line (`n i1 … in`, an
/// optional colour after).
[[nodiscard]] TriangleMesh read_off_mesh(const std::filesystem::path& path);

}  // namespace palpate::core::detail
