#pragma once
// Accuracy of a tactile cloud: how far each sensed contact lies from the true
// surface. Measured against the whole object mesh, not a region: a contact on
// a cup's rim is still an accurate one even when the region is the inside.

#include <Eigen/Core>

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/evaluate/distance_summary.hpp"
#include "palpate/geometry/surface_distance.hpp"

namespace palpate::evaluate {

/// Summary of the exact point-to-triangle distances from each row of
/// `positions` (N×3, metres, the object's frame, N ≥ 1) to `object`'s surface.
[[nodiscard]] DistanceSummary compute_accuracy(const Eigen::MatrixX3d& positions, const geometry::SurfaceDistanceTree& object);

/// Same, building the tree over `object` first.
[[nodiscard]] DistanceSummary compute_accuracy(const Eigen::MatrixX3d& positions, const core::TriangleMesh& object);

}  // namespace palpate::evaluate
