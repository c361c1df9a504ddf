#include "palpate/evaluate/distance_summary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace palpate::evaluate {
namespace {

/// The q-quantile (0 ≤ q ≤ 1) of ascending `sorted`, interpolated linearly.
double quantile_of_sorted(const std::vector<double>& sorted, double q) {
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

}  // namespace

DistanceSummary summarize_distances(const Eigen::VectorXd& distances_m) {
  if (distances_m.size() == 0) throw std::invalid_argument("summarize_distances: no distances");
  std::vector<double> sorted(distances_m.data(), distances_m.data() + distances_m.size());
  std::sort(sorted.begin(), sorted.end());
  DistanceSummary summary;
  summary.count = distances_m.size();
  summary.mean_m = distances_m.mean();
  summary.median_m = quantile_of_sorted(sorted, 0.5);
  summary.p95_m = quantile_of_sorted(sorted, 0.95);
  summary.max_m = sorted.back();
  return summary;
}

}  // namespace palpate::evaluate
