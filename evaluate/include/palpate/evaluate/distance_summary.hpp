#pragma once
// Order statistics of a set of distances, as reported for accuracy and for
// each direction of a mesh comparison.

#include <Eigen/Core>

namespace palpate::evaluate {

struct DistanceSummary {
  double mean_m = 0.0;
  double median_m = 0.0;
  /// 95th percentile, linear interpolation between order statistics (numpy's default).
  double p95_m = 0.0;
  double max_m = 0.0;
  Eigen::Index count = 0;
};

/// Summarizes N ≥ 1 distances (metres). Throws std::invalid_argument when empty.
[[nodiscard]] DistanceSummary summarize_distances(const Eigen::VectorXd& distances_m);

}  // namespace palpate::evaluate
