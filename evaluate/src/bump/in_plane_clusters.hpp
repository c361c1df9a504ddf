#pragma once
// Stage 3 of bump localization: Euclidean clusters of in-plane points.
// Internal to palpate_evaluate.

#include <Eigen/Core>
#include <vector>

namespace palpate::evaluate::bump_detail {

/// Partitions `points` (in-plane coordinates, m) into clusters: two points are
/// in one cluster when a chain of points links them with steps of at most
/// `tolerance_m` (PCL EuclideanClusterExtraction). Each cluster lists indices
/// into `points`, ascending; every point is in exactly one cluster.
///
/// The chains are formed between square cells of tolerance_m / 20, each
/// standing for the points in it (by its first point), so a step may be off
/// by up to a cell's diagonal (7 % of the tolerance). A tactile cloud senses
/// one spot over many steps: with the default 25 mm tolerance, every raised
/// sample of a 35 s run had most of the others as neighbours, and `palpate
/// bump` took 4 minutes.
[[nodiscard]] std::vector<std::vector<int>> cluster_in_plane(const std::vector<Eigen::Vector2d>& points,
                                                             double tolerance_m);

}  // namespace palpate::evaluate::bump_detail
