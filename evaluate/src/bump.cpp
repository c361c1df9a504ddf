#include "palpate/evaluate/bump.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "bump/cap_fit.hpp"
#include "bump/in_plane_clusters.hpp"
#include "bump/raised_samples.hpp"
#include "bump/supporting_plane.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::evaluate {
namespace {

using bump_detail::PlaneFrame;
using bump_detail::RaisedCosineCap;

// The touched top of a bump: robust to a few samples pushed up by noise.
constexpr double kObservedRisePercentile = 0.95;
// The raised part of a raised-cosine bump 2–5 times taller than the rise threshold
// ends at 1/2–0.7 of its radius: the initial radius is 1.5× the raised extent,
// and no smaller than a fingertip can resolve.
constexpr double kInitialRadiusPerRaisedExtent = 1.5;
constexpr double kMinInitialRadius_m = 0.001;

// How one raised cluster looks in the plane.
struct ClusterShape {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< height-weighted, in-plane, m
  double max_radius_m = 0.0;                           ///< farthest sample from the centroid
  double max_rise_m = 0.0;
};

ClusterShape describe_cluster(const std::vector<int>& members, const std::vector<Eigen::Vector2d>& uv,
                              const std::vector<double>& height_m) {
  ClusterShape shape;
  double weight = 0.0;
  for (int i : members) {
    shape.centroid += height_m[i] * uv[i];
    weight += height_m[i];
    shape.max_rise_m = std::max(shape.max_rise_m, height_m[i]);
  }
  shape.centroid /= weight;
  for (int i : members) shape.max_radius_m = std::max(shape.max_radius_m, (uv[i] - shape.centroid).norm());
  return shape;
}

double percentile(std::vector<double> values, double fraction) {
  const auto k = static_cast<std::ptrdiff_t>(fraction * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// Stages 2–4 (see bump.hpp) once the plane is known.
BumpEstimate estimate_on_plane(const core::TactileCloud& cloud, const PlaneFrame& frame, const BumpOptions& options) {
  BumpEstimate estimate;
  estimate.plane = frame.plane;

  const double sigma_m = frame.plane.noise_sigma_m;
  estimate.lone_sample_rise_m = std::max(options.min_rise_m, options.rise_per_noise * sigma_m);

  const std::size_t n = cloud.size();
  std::vector<Eigen::Vector2d> uv(n);
  std::vector<double> height_m(n);
  for (std::size_t i = 0; i < n; ++i) {
    uv[i] = frame.in_plane(cloud.samples[i].position);
    height_m[i] = frame.height(cloud.samples[i].position);
  }
  const std::vector<char> is_raised =
      bump_detail::find_raised(uv, height_m,
                               {.min_rise_m = options.min_rise_m,
                                .per_noise = options.rise_per_noise,
                                .noise_sigma_m = sigma_m,
                                .cell_m = options.rise_cell_m,
                                .below_plane_m = frame.plane.band_m});
  std::vector<int> raised;  // indices into the cloud
  for (std::size_t i = 0; i < n; ++i) {
    if (is_raised[i]) raised.push_back(static_cast<int>(i));
  }

  std::vector<Eigen::Vector2d> raised_uv;
  raised_uv.reserve(raised.size());
  for (int i : raised) raised_uv.push_back(uv[i]);
  std::vector<std::vector<int>> candidates;  // clusters as cloud indices
  for (const auto& cluster : bump_detail::cluster_in_plane(raised_uv, options.cluster_tolerance_m)) {
    if (static_cast<int>(cluster.size()) < options.min_cluster_size) continue;
    std::vector<int> members;
    members.reserve(cluster.size());
    for (int k : cluster) members.push_back(raised[k]);
    // Twice the farthest member from the centroid bounds the footprint's width.
    if (2.0 * describe_cluster(members, uv, height_m).max_radius_m > options.max_footprint_m) continue;
    candidates.push_back(std::move(members));
  }
  if (candidates.empty()) return estimate;

  // The best-supported candidate is the bump; ties go to the first found.
  const auto bump = std::max_element(candidates.begin(), candidates.end(),
                                     [](const auto& a, const auto& b) { return a.size() < b.size(); });
  estimate.detected = true;
  estimate.false_bumps = static_cast<int>(candidates.size()) - 1;
  estimate.bump_samples = bump->size();
  const ClusterShape shape = describe_cluster(*bump, uv, height_m);
  std::vector<double> rises;
  rises.reserve(bump->size());
  for (int i : *bump) rises.push_back(height_m[i]);
  estimate.observed_rise_m = percentile(rises, kObservedRisePercentile);

  // The cap is fitted to the cluster and to the unraised samples around it
  // (not those below the inlier band: the object's sides, or other surfaces),
  // which show where the bump ends.
  const double fit_reach_m = shape.max_radius_m + options.fit_margin_m;
  std::vector<char> in_bump(n, 0);
  for (int i : *bump) in_bump[i] = 1;
  std::vector<Eigen::Vector2d> fit_uv;
  std::vector<double> fit_height_m;
  for (std::size_t i = 0; i < n; ++i) {
    const bool around = !is_raised[i] && height_m[i] >= -frame.plane.band_m &&
                        (uv[i] - shape.centroid).norm() <= fit_reach_m;
    if (in_bump[i] || around) {
      fit_uv.push_back(uv[i]);
      fit_height_m.push_back(height_m[i]);
    }
  }
  const RaisedCosineCap initial{shape.centroid, shape.max_rise_m,
                                std::max(kInitialRadiusPerRaisedExtent * shape.max_radius_m, kMinInitialRadius_m)};
  RaisedCosineCap cap = bump_detail::fit_raised_cosine_cap(fit_uv, fit_height_m, initial);
  // A cap that ran off the data (possible when the samples barely constrain it,
  // e.g. a single stroke over the flank) says nothing: keep the initial one.
  // The cap's foot may reach beyond the raised cluster, hence the radius bound
  // is the whole maximum footprint rather than half of it.
  const bool cap_plausible =
      (cap.center - shape.centroid).norm() <= fit_reach_m && cap.radius_m <= options.max_footprint_m;
  if (!cap_plausible) cap = initial;

  estimate.center = frame.on_plane(cap.center);
  estimate.height_m = cap.height_m;
  estimate.radius_m = cap.radius_m;
  return estimate;
}

void check_cloud(const core::TactileCloud& cloud, const std::string& source) {
  if (cloud.empty()) throw core::InputError(source, "the cloud is empty");
  if (const std::string defect = core::find_cloud_defect(cloud); !defect.empty()) {
    throw core::InputError(source, defect);
  }
  if (cloud.size() < 3) {
    throw core::InputError(
        source, "a supporting plane needs at least 3 samples, the cloud has " + std::to_string(cloud.size()));
  }
}

std::optional<BumpEstimate> try_estimate(const core::TactileCloud& cloud, const BumpOptions& options) {
  if (cloud.size() < 3) return std::nullopt;
  const auto frame = bump_detail::fit_supporting_plane(cloud, options.plane_distance_threshold_m,
                                                       options.plane_band_per_noise, options.ransac_max_iterations);
  if (!frame) return std::nullopt;
  return estimate_on_plane(cloud, *frame, options);
}

bool agrees(const BumpEstimate& prefix, const BumpEstimate& final_estimate, const BumpOptions& options) {
  return prefix.detected && (prefix.center - final_estimate.center).norm() <= options.settle_center_tolerance_m &&
         std::abs(prefix.height_m - final_estimate.height_m) <= options.settle_height_tolerance_m;
}

}  // namespace

void BumpOptions::validate() const {
  core::require_positive(plane_distance_threshold_m, "BumpOptions::plane_distance_threshold_m");
  core::require_at_least(ransac_max_iterations, 1, "BumpOptions::ransac_max_iterations");
  core::require_positive(plane_band_per_noise, "BumpOptions::plane_band_per_noise");
  core::require_positive(min_rise_m, "BumpOptions::min_rise_m");
  core::require_non_negative(rise_per_noise, "BumpOptions::rise_per_noise");
  core::require_positive(rise_cell_m, "BumpOptions::rise_cell_m");
  core::require_positive(cluster_tolerance_m, "BumpOptions::cluster_tolerance_m");
  core::require_at_least(min_cluster_size, 1, "BumpOptions::min_cluster_size");
  core::require_positive(max_footprint_m, "BumpOptions::max_footprint_m");
  core::require_non_negative(fit_margin_m, "BumpOptions::fit_margin_m");
  core::require_in_range(time_step_s, 0.01, 1e6, "BumpOptions::time_step_s");
  core::require_positive(settle_center_tolerance_m, "BumpOptions::settle_center_tolerance_m");
  core::require_positive(settle_height_tolerance_m, "BumpOptions::settle_height_tolerance_m");
}

BumpEstimate estimate_bump(const core::TactileCloud& cloud, const BumpOptions& options, const std::string& source) {
  options.validate();
  check_cloud(cloud, source);
  auto estimate = try_estimate(cloud, options);
  if (!estimate) throw core::InputError(source, "no supporting plane found (are the samples collinear?)");
  return *estimate;
}

BumpReport localize_bump(const core::TactileCloud& cloud, const BumpOptions& options, const std::string& source) {
  BumpReport report;
  report.options = options;
  report.num_samples = cloud.size();
  report.estimate = estimate_bump(cloud, options, source);
  if (!report.estimate.detected || !cloud.has_time) return report;

  const auto [earliest, latest] = std::minmax_element(cloud.samples.begin(), cloud.samples.end(),
                                                      [](const auto& a, const auto& b) { return a.t_s < b.t_s; });
  const double t_first = earliest->t_s;
  const double t_last = latest->t_s;
  // Walk the grid back from the end: the answer is the start of the run of
  // agreeing prefixes that reaches the end, so the first disagreement stops
  // the walk (and spares the earlier, useless prefixes).
  double first_agreeing_t = t_last;
  for (auto k = static_cast<long long>(std::ceil(t_last / options.time_step_s)) - 1;
       k >= 0 && static_cast<double>(k) * options.time_step_s >= t_first; --k) {
    const double t = static_cast<double>(k) * options.time_step_s;
    const auto prefix = try_estimate(core::samples_up_to(cloud, t), options);
    if (!prefix || !agrees(*prefix, report.estimate, options)) break;
    first_agreeing_t = t;
  }
  report.first_detected_t_s = first_agreeing_t;
  return report;
}

BumpTruthComparison compare_with_truth(const BumpEstimate& estimate, const core::BumpTruth& truth) {
  BumpTruthComparison comparison;
  comparison.truth = truth;
  if (!estimate.detected) return comparison;
  comparison.center_error_m = (estimate.center - truth.center).norm();
  comparison.height_error_m = estimate.height_m - truth.height_m;
  comparison.hit = *comparison.center_error_m < 0.5 * truth.radius_m;
  return comparison;
}

}  // namespace palpate::evaluate
