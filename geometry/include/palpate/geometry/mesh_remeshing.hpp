#pragma once
// Isotropic remeshing (CGAL Polygon Mesh Processing): evens out the slivers a
// boolean operation leaves along its intersection curves, keeping sharp edges.

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::geometry {

struct RemeshOptions {
  /// Edge length the remeshing aims at, m (edges end up within about 4/5 to 4/3 of it).
  double target_edge_m = 0.004;
  /// Edges whose two faces turn by more than this angle, degrees, are creases:
  /// never flipped, their vertices never smoothed off them, so sharp edges and
  /// corners stay where they are.
  double feature_angle_deg = 30.0;
  /// Rounds of split, collapse, flip and smoothing.
  int iterations = 3;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Remeshes the closed manifold `mesh` (see check_mesh_validity) with
/// triangles of about options.target_edge_m, vertices projected back onto the
/// input surface. Deterministic.
[[nodiscard]] core::TriangleMesh remesh_isotropic(const core::TriangleMesh& mesh, const RemeshOptions& options);

}  // namespace palpate::geometry
