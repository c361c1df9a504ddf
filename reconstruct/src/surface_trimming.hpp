#pragma once
// Cuts a surface back to where points support it; private to reconstruct/.

#include <Eigen/Core>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::reconstruct {

/// The faces of `mesh` whose three corners and centroid each lie within
/// `max_distance_m` (> 0) of some row of `points` (N×3, N ≥ 1, the mesh's
/// frame), in their order and orientation; vertices that no kept face uses are
/// dropped. Checking the centroid too keeps a large face whose corners reach
/// the points but whose middle spans a gap.
[[nodiscard]] core::TriangleMesh keep_faces_near_points(const core::TriangleMesh& mesh,
                                                        const Eigen::MatrixX3d& points, double max_distance_m);

}  // namespace palpate::reconstruct
