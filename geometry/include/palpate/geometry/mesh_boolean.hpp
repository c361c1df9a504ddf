#pragma once
// Boolean operations on solids bounded by triangle meshes: CGAL corefinement
// on an exact kernel, so the result is exact before its coordinates are rounded
// to double once at the end.

#include <vector>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::geometry {

/// The union of `solids` (at least one), each a closed, outward-oriented,
/// self-intersection-free triangle mesh (see check_mesh_validity), metres.
/// The result is checked after rounding: it is watertight (check_mesh_validity)
/// or the call throws. Throws std::invalid_argument naming the index of an
/// input that is not a solid, and std::runtime_error if CGAL cannot represent
/// the result as a manifold mesh or if rounding it to double breaks it (inputs
/// with features closer than rounding, e.g. an edge 1e-17 off another solid's
/// face: move one a little).
[[nodiscard]] core::TriangleMesh mesh_union(const std::vector<core::TriangleMesh>& solids);

/// `solid` minus `removed`, both with the preconditions of mesh_union.
/// Both operations return their vertices sorted by coordinates and their faces
/// by vertex indices, so the same inputs give the same mesh in every run.
[[nodiscard]] core::TriangleMesh mesh_difference(const core::TriangleMesh& solid, const core::TriangleMesh& removed);

}  // namespace palpate::geometry
