#pragma once
// Triangulating flat faces of the generated objects (the table top, prism
// caps) with points the caller chooses, so that neighbouring faces can share
// their border vertices exactly (one conforming mesh, no T-junctions).

#include <Eigen/Core>
#include <vector>

namespace palpate::geometry {

/// Constrained Delaunay triangulation of the simple polygon `boundary`
/// (counter-clockwise, no repeated point) with the `interior` points, which
/// must lie strictly inside it. No point is added: every boundary segment is
/// an edge of the result. Returns F×3 counter-clockwise triangles indexing the
/// concatenation [boundary, interior]. Throws std::invalid_argument for fewer
/// than 3 boundary points or an interior point on or outside the boundary.
[[nodiscard]] Eigen::MatrixX3i triangulate_polygon(const std::vector<Eigen::Vector2d>& boundary,
                                                   const std::vector<Eigen::Vector2d>& interior);

/// Points of a triangular lattice of spacing `spacing_m` inside the simple
/// polygon `boundary` at least `clearance_m` from its
/// edges, in lattice order (deterministic).
[[nodiscard]] std::vector<Eigen::Vector2d> lattice_points_inside(const std::vector<Eigen::Vector2d>& boundary,
                                                                 double spacing_m, double clearance_m);

/// Distance from `point` to the closed polygon `boundary`'s edges, m.
[[nodiscard]] double distance_to_polygon(const std::vector<Eigen::Vector2d>& boundary, const Eigen::Vector2d& point);

}  // namespace palpate::geometry
