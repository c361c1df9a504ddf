#pragma once
// Cuts a surface back to where points support it; private to reconstruct/,
// included only by the CGAL method files.

#include <Eigen/Core>

#include "cgal_conversions.hpp"

namespace palpate::reconstruct {

/// Keeps the faces of `mesh` whose three corners and centroid each lie within
/// `max_distance_m` (> 0) of some row of `points` (N×3, N ≥ 1, the mesh's
/// frame) and removes the others; orientation is kept. The centroid is checked
/// too so that a large face whose corners reach the points but whose middle
/// spans a gap goes. Before the cut, the edges it crosses (one end near the
/// points, the other not) are split to pieces no longer than `edge_m` (> 0), so
/// that the cut follows the points to about edge_m rather than to a whole
/// face. A vertex where kept faces meet only at that corner is duplicated, so
/// a manifold mesh stays manifold.
void trim_to_points(SurfaceMesh& mesh, const Eigen::MatrixX3d& points, double max_distance_m, double edge_m);

}  // namespace palpate::reconstruct
