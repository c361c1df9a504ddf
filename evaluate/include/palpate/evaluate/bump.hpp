#pragma once
// Bump localization on a supporting surface (the thesis' Exp 1: find the small bump
// on the flat table from the tactile cloud alone).
//
// Method, in stages:
//  1. supporting plane: RANSAC (PCL) on the sample positions, refined by least
//     squares on its inliers; the dominant plane, so samples on the table's
//     sides or elsewhere are simply outliers. Its normal points out of the
//     object (the mean sensed normal of the inliers; +z when the cloud carries
//     no normals). The sensor noise σ̂ is the robust scale of the inliers'
//     signed residuals (1.4826 × their median absolute deviation); the inlier
//     band widens to plane_band_per_noise · σ̂ when that is wider than
//     plane_distance_threshold_m, and band and σ̂ are re-estimated in turn until
//     the band settles (a band narrower than the noise clips the residuals,
//     and their scale with them).
//  2. raised samples: signed height above the plane > min_rise_m, and more
//     than the noise explains: the mean height of the samples in the sample's
//     in-plane cell (rise_cell_m square) exceeds rise_per_noise · σ̂ / √(samples
//     in the cell). A sample alone in its cell is thus raised above
//     max(min_rise_m, rise_per_noise · σ̂); where the skin sensed one spot many
//     times, their mean says so with less noise. Samples on the sides are
//     below the plane and never count.
//  3. Euclidean clustering of the raised samples by their in-plane coordinates.
//     A cluster is a candidate bump when it has at least min_cluster_size
//     samples and its footprint is at most max_footprint_m across.
//  4. the best-supported candidate (most samples) is the bump; its axis and
//     apex come from a radially symmetric raised-cosine cap fitted to it and
//     to the unraised samples around it (why: bump/cap_fit.hpp), so a bump
//     touched on one side only is still centred; the height is the fitted
//     apex, which holds when no stroke crossed the apex itself. The other
//     candidates are false bumps.
// Limits: samples on a single stroke across the bump are symmetric about that
// stroke, so the axis is put on it: across the strokes the error is then up to
// the stroke's distance from the axis (at most half the stroke spacing). The
// cell test takes the samples' noise as independent (as the simulated skin's
// is); noise that drifts slowly, so that one spot sensed many times is off by
// the same amount each time, can pass it as a bump.

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/ground_truth.hpp"
#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::evaluate {

/// Each field's `palpate bump` flag is given in brackets.
struct BumpOptions {
  /// [--plane-threshold] RANSAC inlier band: samples within this distance of
  /// the plane support it, m. The narrowest band: a noisier cloud widens it
  /// to plane_band_per_noise · σ̂.
  double plane_distance_threshold_m = 0.001;
  /// [--plane-band-per-noise] The inlier band in units of the estimated noise
  /// σ̂: at 3, 0.3 % of the table's samples fall outside it, and σ̂ from the
  /// clipped residuals is within 0.5 % of the noise's true scale.
  double plane_band_per_noise = 3.0;
  /// [--ransac-iterations] RANSAC gives up after this many hypotheses (it
  /// stops earlier once a plane is found with 99.9% confidence).
  int ransac_max_iterations = 1000;
  /// [--min-rise] A sample is raised only when its height above the plane
  /// exceeds this, m, whatever the noise. Twice the narrowest inlier band, so
  /// that a slightly uneven table stays below it.
  double min_rise_m = 0.002;
  /// [--rise-per-noise] ... and when the mean height of its cell's samples
  /// exceeds this many standard errors of that mean (σ̂ / √(samples in the
  /// cell)). At 5 a flat cell passes with probability 3·10⁻⁷, so that none of
  /// the thousands of cells a run covers does (docs/NOTES.md, "Bump
  /// localization under position noise"). 0 leaves min_rise_m alone.
  double rise_per_noise = 5.0;
  /// [--rise-cell] Side of the square in-plane cells whose samples' mean
  /// height is tested against the noise, m. Small against a bump (a 3 mm cell
  /// on the apex of a 15 mm radius bump averages it 0.2 mm low), large enough
  /// to hold the many samples of a contact held or dragged over it.
  double rise_cell_m = 0.003;
  /// [--cluster-tolerance] Raised samples closer than this in the plane belong
  /// to one cluster, m. Wider than the 0.02 m between neighbouring fingertips,
  /// so that a bump crossed by two fingers' strokes stays one cluster; raised
  /// spots closer than this count as one.
  double cluster_tolerance_m = 0.025;
  /// [--min-cluster-size] Fewer raised samples than this are noise, not a bump.
  int min_cluster_size = 10;
  /// [--max-footprint] A raised cluster wider than this (in the plane, m:
  /// twice its farthest sample from its centroid) is another object or a
  /// second surface, not a bump.
  double max_footprint_m = 0.1;
  /// [--fit-margin] Unraised samples up to this far (in the plane, m) beyond
  /// the cluster enter the cap fit: they pin down where the bump meets the plane.
  double fit_margin_m = 0.01;
  /// [--time-step] The prefixes of the cloud used for first_detected_t end
  /// every time_step_s (at multiples of it), s; >= 0.01 (each prefix is a
  /// whole estimate: a finer grid costs hours, not precision).
  double time_step_s = 0.25;
  /// [--settle-center] A prefix's estimate agrees with the final one when its
  /// center is within this distance of the final center (m; well inside the
  /// radius/2 that counts as a hit for a bump of 15 mm radius) ...
  double settle_center_tolerance_m = 0.002;
  /// [--settle-height] ... and its height within this of the final height
  /// (m; a tenth of a 10 mm bump).
  double settle_height_tolerance_m = 0.001;

  /// Throws core::OptionError naming the first bad field.
  void validate() const;
};

/// The supporting plane {x : normal·x + offset = 0}, world frame.
struct SupportingPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, out of the object
  double offset_m = 0.0;
  std::size_t inliers = 0;  ///< samples within band_m
  /// The inlier band used: max(plane_distance_threshold_m, plane_band_per_noise · noise_sigma_m), m.
  double band_m = 0.0;
  /// The sensor noise along the normal: 1.4826 × the median absolute
  /// deviation of the inliers' signed distances to the plane, m (for Gaussian
  /// noise, its standard deviation).
  double noise_sigma_m = 0.0;
};

/// The bump as seen in one cloud (no time analysis).
struct BumpEstimate {
  SupportingPlane plane;
  /// What a sample alone in its cell must rise above the plane to be raised:
  /// max(min_rise_m, rise_per_noise · plane.noise_sigma_m), m.
  double lone_sample_rise_m = 0.0;
  bool detected = false;
  /// Foot of the bump axis on the fitted plane, world frame, m (zero when not detected).
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// Apex height above the plane, m, from the cap fit.
  double height_m = 0.0;
  /// Footprint radius of the fitted cap, m.
  double radius_m = 0.0;
  /// Highest observed rise in the bump cluster (95th percentile), m: what was
  /// touched, as opposed to the fitted apex.
  double observed_rise_m = 0.0;
  /// Samples in the bump cluster.
  std::size_t bump_samples = 0;
  /// Other raised clusters that pass the candidate criteria.
  int false_bumps = 0;
};

/// The estimate against the object's ground truth.
struct BumpTruthComparison {
  core::BumpTruth truth;
  /// |estimated center − true center|, m; absent when not detected.
  std::optional<double> center_error_m;
  /// Signed: estimated height − true height, m (negative = underestimate);
  /// absent when not detected.
  std::optional<double> height_error_m;
  /// Detected and center_error_m < truth.radius_m / 2.
  bool hit = false;
};

struct BumpReport {
  BumpOptions options;
  std::size_t num_samples = 0;
  BumpEstimate estimate;  ///< from the whole cloud
  /// Earliest grid time t (multiple of options.time_step_s, or the last sample
  /// time) from which on the estimate of the samples with t_s <= t is detected
  /// and agrees with the final one within the settle tolerances. Absent when
  /// the bump is not detected or the cloud carries no times.
  std::optional<double> first_detected_t_s;
  std::optional<BumpTruthComparison> truth;  ///< from compare_with_truth, when the truth is known
  /// The run's object pose the truth was placed at (the cloud is in world
  /// coordinates); absent when the truth was used as it is.
  std::optional<RunObjectPose> object_pose;

  /// The report as a JSON document (keys: detected, center, height, radius,
  /// observed_rise, bump_samples, first_detected_t, false_bumps, noise_sigma,
  /// thresholds {plane_band, lone_sample_rise, min_rise, rise_per_noise,
  /// rise_cell} (the ones used on the whole cloud), plane {normal, offset,
  /// inliers}, num_samples, options, and with truth: truth,
  /// center_error, height_error, hit, object_pose). Absent values are null. SI units.
  [[nodiscard]] std::string to_json() const;
  /// A few lines for people.
  [[nodiscard]] std::string brief() const;
};

/// Stages 1–4 above on the whole cloud. Needs at least 3 samples with finite
/// positions. Throws core::InputError naming `source` (the cloud's file) for an
/// empty cloud, a non-finite sample, or a cloud with no plane; naming the
/// option for bad options.
[[nodiscard]] BumpEstimate estimate_bump(const core::TactileCloud& cloud, const BumpOptions& options,
                                         const std::string& source = "tactile cloud");

/// estimate_bump on the whole cloud plus first_detected_t_s from prefixes.
/// Same errors.
[[nodiscard]] BumpReport localize_bump(const core::TactileCloud& cloud, const BumpOptions& options,
                                       const std::string& source = "tactile cloud");

/// Compares `estimate` with `truth`.
[[nodiscard]] BumpTruthComparison compare_with_truth(const BumpEstimate& estimate, const core::BumpTruth& truth);

/// What palpate bump does with its files: localize_bump on the cloud file
/// and, given the object's metadata YAML, compare_with_truth against its bump
/// block, placed at `object_pose` (where the run put the object) when given.
/// Everything is checked before the slow
/// work: throws core::InputError naming the file (an object without a bump
/// block, a malformed run.json, the cloud's problems) or the option.
[[nodiscard]] BumpReport bump_files(const std::filesystem::path& cloud_file,
                                    const std::optional<std::filesystem::path>& truth_file,
                                    const std::optional<RunObjectPose>& object_pose, const BumpOptions& options);

}  // namespace palpate::evaluate
