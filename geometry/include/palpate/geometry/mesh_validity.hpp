#pragma once
// Whether a triangle mesh bounds a solid, the contract of every ground-truth
// object: the simulator collides against it, and the metrics integrate over its
// surface and inside/outside tests rely on it. Checked with CGAL Polygon Mesh
// Processing inside the .cpp.

#include <cstddef>
#include <string>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::geometry {

struct MeshValidity {
  /// Every face has three distinct vertices, every edge at most two faces that
  /// traverse it in opposite directions, and the faces around every vertex form
  /// one fan (no non-manifold edges or vertices).
  bool oriented_manifold = false;
  /// No border edge: every edge has exactly two faces. False if not oriented_manifold.
  bool closed = false;
  /// No two faces intersect except along the edge or vertex they share; a
  /// zero-area face counts as an intersection. False if not oriented_manifold.
  bool self_intersection_free = false;
  /// The normals from the winding point out of the enclosed volume. False if not closed.
  bool outward_oriented = false;
  /// Enclosed volume, m³ (signed: negative when the winding points inward); 0 if not closed.
  double volume_m3 = 0.0;
  /// Number of face-connected components (0 if not oriented_manifold).
  std::size_t connected_components = 0;

  /// All the checks pass and the volume is positive.
  [[nodiscard]] bool watertight() const;
  /// "" when watertight(), else the first failed check in one line.
  [[nodiscard]] std::string first_failure() const;
};

/// Runs every check of MeshValidity on `mesh` (read only). Cost: one
/// self-intersection pass, O(F log F) for meshes of well-spread faces.
[[nodiscard]] MeshValidity check_mesh_validity(const core::TriangleMesh& mesh);

}  // namespace palpate::geometry
