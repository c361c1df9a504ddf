#pragma once
// `palpate evaluate` as a library call: load and check the inputs, then
// compute coverage, accuracy and (with a reconstruction) the mesh comparison.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/core/triangle_mesh.hpp"
#include "palpate/core/ground_truth.hpp"
#include "palpate/evaluate/metrics_report.hpp"
#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::evaluate {

struct EvaluationOptions {
  /// Region of the object for coverage and mesh comparison ("all": the whole mesh).
  std::string region = "all";
  /// δ of the coverage-over-time curve, also reported beside 2, 5 and 10 mm; m, > 0.
  double delta_m = 0.005;
  /// An extra τ for the F-score beside 1, 2, 5, 10 and 20 mm; m, > 0.
  double tau_m = 0.005;
  /// Uniform area samples on the region and on the reconstruction; in [1, 10⁷]
  /// (the bound keeps the samples and their trees under about 2 GB). The
  /// default gives coverage fractions with a standard error ≤ 0.5/√N ≈ 0.0011,
  /// about 6 samples per mm² on a cup's 0.03 m² inside.
  Eigen::Index samples = 200000;
  /// Seed of the surface samples (std::mt19937_64).
  std::uint64_t seed = 0;

  /// Throws core::OptionError naming the bad field ("EvaluationOptions::delta_m").
  void validate() const;
};

/// Metrics of `cloud` (and of `reconstruction`, when not null) against region
/// `options.region` of `object`; accuracy against the whole object mesh.
/// Everything in the object's frame, metres. The report's file fields are left
/// for the caller. Throws core::InputError for bad options, an unknown region,
/// a region without area, or an empty or non-finite cloud.
[[nodiscard]] MetricsReport evaluate_metrics(const core::GroundTruthObject& object, const core::TactileCloud& cloud,
                                             const core::TriangleMesh* reconstruction,
                                             const EvaluationOptions& options);

struct EvaluationFiles {
  /// Object metadata YAML or a bare mesh.
  std::filesystem::path ground_truth;
  /// Tactile cloud (.pcd or .ply).
  std::filesystem::path cloud;
  /// Reconstructed mesh to compare, if any.
  std::optional<std::filesystem::path> reconstruction;
  /// Where the run put the object, when the cloud is a run's: the ground
  /// truth is placed there first (the run's cloud is in world coordinates).
  std::optional<RunObjectPose> object_pose;
};

/// Loads and checks every input, then evaluate_metrics, with the ground truth
/// placed at files.object_pose when given; the reconstruction is taken to be
/// in the cloud's frame. Throws core::InputError
/// naming the file or option and the problem; nothing is written.
[[nodiscard]] MetricsReport evaluate_files(const EvaluationFiles& files, const EvaluationOptions& options);

}  // namespace palpate::evaluate
