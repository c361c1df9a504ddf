#pragma once
// Stage 3 of bump localization: Euclidean clusters of in-plane points.
// Internal to palpate_evaluate.

#include <Eigen/Core>
#include <vector>

namespace palpate::evaluate::bump_detail {

/// Partitions `points` (in-plane coordinates, m) into clusters: two points are
/// in one cluster when a chain of points links them with steps of at most
/// `tolerance_m` (PCL EuclideanClusterExtraction). Each cluster lists indices
/// into `points`; every point is in exactly one cluster.
[[nodiscard]] std::vector<std::vector<int>> cluster_in_plane(const std::vector<Eigen::Vector2d>& points,
                                                             double tolerance_m);

}  // namespace palpate::evaluate::bump_detail
