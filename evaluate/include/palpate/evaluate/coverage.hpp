#pragma once
// Coverage: the fraction of a region's area that lies within δ of some tactile
// sample, estimated from uniform area samples of the region (each sample
// stands for the same area), at several δ and over the time of the run.

#include <Eigen/Core>
#include <vector>

#include "palpate/core/tactile_cloud.hpp"

namespace palpate::evaluate {

struct CoverageOptions {
  /// The δ at which coverage is reported, metres; each > 0.
  std::vector<double> deltas_m{0.002, 0.005, 0.010};
  /// The δ of the coverage-over-time curve, metres; > 0. Also reported in
  /// `by_delta` when it is not one of `deltas_m`.
  double curve_delta_m = 0.005;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

struct CoverageAtTime {
  /// Whole second of the run, s.
  double t_s = 0.0;
  /// Coverage at curve_delta_m by the samples with t ≤ t_s, in [0, 1].
  double coverage = 0.0;
};

struct CoverageResult {
  /// (δ in metres, coverage in [0, 1]), ascending δ; the union of deltas_m and curve_delta_m.
  std::vector<std::pair<double, double>> by_delta;
  double curve_delta_m = 0.0;
  /// One entry per whole second t = 0, 1, …, ceil(latest sample t); the last
  /// entry counts every sample, so it equals the coverage at curve_delta_m.
  /// Non-decreasing. A cloud without times (all t = 0) gives the single entry t = 0.
  std::vector<CoverageAtTime> over_time;

  /// The coverage at `delta_m` (one of by_delta's δ); throws std::out_of_range otherwise.
  [[nodiscard]] double at(double delta_m) const;
};

/// `region_samples`: M×3 uniform area samples of the region, metres, in the
/// cloud's frame (M ≥ 1; see sample_surface_uniformly). Sample i counts as
/// covered at δ when some tactile sample lies at distance ≤ δ. Throws
/// core::InputError for bad options, std::invalid_argument for M = 0.
[[nodiscard]] CoverageResult compute_coverage(const Eigen::MatrixX3d& region_samples, const core::TactileCloud& cloud,
                                              const CoverageOptions& options);

}  // namespace palpate::evaluate
