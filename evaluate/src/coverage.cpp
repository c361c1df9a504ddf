#include "palpate/evaluate/coverage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/earliest_time_index.hpp"
#include "palpate/evaluate/point_index.hpp"

namespace palpate::evaluate {
namespace {

std::vector<double> reported_deltas(const CoverageOptions& options) {
  std::vector<double> deltas = options.deltas_m;
  if (std::find(deltas.begin(), deltas.end(), options.curve_delta_m) == deltas.end()) {
    deltas.push_back(options.curve_delta_m);
  }
  std::sort(deltas.begin(), deltas.end());
  deltas.erase(std::unique(deltas.begin(), deltas.end()), deltas.end());
  return deltas;
}

double fraction(Eigen::Index count, Eigen::Index total) {
  return static_cast<double>(count) / static_cast<double>(total);
}

}  // namespace

void CoverageOptions::validate() const {
  core::require(!deltas_m.empty(), "CoverageOptions::deltas_m", "at least one δ is needed");
  for (const double delta : deltas_m) core::require_positive(delta, "CoverageOptions::deltas_m");
  core::require_positive(curve_delta_m, "CoverageOptions::curve_delta_m");
}

double CoverageResult::at(double delta_m) const {
  for (const auto& [delta, coverage] : by_delta) {
    if (delta == delta_m) return coverage;
  }
  throw std::out_of_range("CoverageResult: no coverage at delta " + std::to_string(delta_m));
}

CoverageResult compute_coverage(const Eigen::MatrixX3d& region_samples, const core::TactileCloud& cloud,
                                const CoverageOptions& options) {
  options.validate();
  const Eigen::Index sample_count = region_samples.rows();
  if (sample_count == 0) throw std::invalid_argument("compute_coverage: no region samples");

  CoverageResult result;
  result.curve_delta_m = options.curve_delta_m;
  const std::vector<double> deltas = reported_deltas(options);
  const Eigen::MatrixX3d tactile_positions = core::positions(cloud);
  const PointIndex index(tactile_positions);

  // One bounded nearest-neighbour query per region sample serves every δ.
  const Eigen::VectorXd nearest = index.nearest_distances_within(region_samples, deltas.back());
  for (const double delta : deltas) {
    result.by_delta.emplace_back(delta, fraction((nearest.array() <= delta).count(), sample_count));
  }

  // The curve: in which second was each region sample first covered? Only
  // samples covered by the end need the (costlier) earliest-time search. A
  // tactile sample sensed at t counts from second ceil(t) on (t ≤ 0 from
  // second 0); searching those whole seconds rather than t itself gives the
  // same curve, and the many ties let the search stop far sooner (a subtree
  // whose earliest second equals the best found so far is skipped).
  Eigen::VectorXd sensed_second(static_cast<Eigen::Index>(cloud.size()));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    sensed_second[static_cast<Eigen::Index>(i)] = std::max(0.0, std::ceil(cloud.samples[i].t_s));
  }
  const Eigen::Index covered_count = (nearest.array() <= options.curve_delta_m).count();
  Eigen::MatrixX3d covered_samples(covered_count, 3);
  for (Eigen::Index i = 0, k = 0; i < sample_count; ++i) {
    if (nearest[i] <= options.curve_delta_m) covered_samples.row(k++) = region_samples.row(i);
  }
  const Eigen::VectorXd first_covered_second =
      EarliestTimeIndex(tactile_positions, sensed_second).earliest_within(covered_samples, options.curve_delta_m);

  const auto last_second = static_cast<Eigen::Index>(cloud.empty() ? 0.0 : sensed_second.maxCoeff());
  std::vector<Eigen::Index> newly_covered(static_cast<std::size_t>(last_second) + 1, 0);
  for (const double second : first_covered_second) {
    // Clamped: a sample the nearest search put exactly at δ may fall just
    // outside it here through rounding; it still counts by the end.
    ++newly_covered[static_cast<std::size_t>(std::min(second, static_cast<double>(last_second)))];
  }
  Eigen::Index covered = 0;
  for (Eigen::Index second = 0; second <= last_second; ++second) {
    covered += newly_covered[static_cast<std::size_t>(second)];
    result.over_time.push_back({static_cast<double>(second), fraction(covered, sample_count)});
  }
  return result;
}

}  // namespace palpate::evaluate
