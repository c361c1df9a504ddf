#pragma once
// What `palpate evaluate` reports: the metrics of one tactile cloud (and
// optionally one reconstructed mesh) against a ground-truth object, with the
// inputs that produced them, as JSON (metrics.json) and as a short text.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "palpate/evaluate/coverage.hpp"
#include "palpate/evaluate/distance_summary.hpp"
#include "palpate/evaluate/mesh_comparison.hpp"
#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::evaluate {

/// Enough to reproduce a report.
struct EvaluationInputs {
  std::filesystem::path ground_truth_file;
  std::string object_name;
  /// Coverage, Chamfer, Hausdorff, normal consistency and F-score use this region;
  /// accuracy uses the whole object mesh.
  std::string region;
  double region_area_m2 = 0.0;
  Eigen::Index region_faces = 0;
  double object_area_m2 = 0.0;
  std::filesystem::path cloud_file;
  Eigen::Index cloud_samples = 0;
  /// Empty when no reconstruction was compared.
  std::filesystem::path reconstruction_file;
  /// Uniform area samples drawn on the region (and on the reconstruction).
  Eigen::Index surface_samples = 0;
  /// Region samples use `seed`, reconstruction samples `seed + 1`.
  std::uint64_t seed = 0;
  /// δ of coverage_over_time and τ of the headline F-score, m.
  double delta_m = 0.0;
  double tau_m = 0.0;
  /// The run's object pose the ground truth was placed at (the cloud is in
  /// world coordinates); absent when the ground truth was used as it is.
  std::optional<RunObjectPose> object_pose;
};

struct MetricsReport {
  EvaluationInputs inputs;
  CoverageResult coverage;
  /// Tactile samples against the whole object mesh.
  DistanceSummary accuracy;
  /// Present when a reconstruction was given; measured against the region.
  std::optional<MeshComparison> mesh_comparison;

  /// metrics.json, every distance in metres: "inputs"; "region" (which metrics
  /// use the region, which the whole object); "coverage" {"0.002", "0.005",
  /// "0.010" and --delta: fraction of region area}; "coverage_over_time"
  /// [{"t": whole second, "coverage": at --delta by samples with t ≤ that second}]
  /// with its δ in "coverage_over_time_delta"; "accuracy" {mean, median, p95,
  /// max, count}; with a reconstruction also "chamfer", "hausdorff",
  /// "normal_consistency", "fscore" {"0.001" … "0.020" and --tau: {precision,
  /// recall, f}} and the two directions' distance summaries.
  [[nodiscard]] std::string to_json() const;
  /// A few lines for a terminal, distances in mm.
  [[nodiscard]] std::string brief() const;
};

}  // namespace palpate::evaluate
