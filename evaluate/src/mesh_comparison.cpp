#include "palpate/evaluate/mesh_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/geometry/surface_distance.hpp"

namespace palpate::evaluate {
namespace {

/// How the samples of one mesh sit on the other mesh's surface.
struct OneDirection {
  Eigen::VectorXd distances_m;
  /// |n_sample · n_closest face| per sample.
  Eigen::VectorXd normal_agreement;
};

OneDirection measure(const SurfaceSamples& samples, const core::TriangleMesh& target) {
  const geometry::ClosestSurfacePoints closest = geometry::SurfaceDistanceTree(target).closest(samples.points);
  const Eigen::MatrixX3d target_normals = core::face_normals(target);
  OneDirection direction;
  direction.distances_m = closest.distances;
  direction.normal_agreement.resize(samples.size());
  for (Eigen::Index i = 0; i < samples.size(); ++i) {
    direction.normal_agreement[i] = std::abs(samples.normals.row(i).dot(target_normals.row(closest.faces[i])));
  }
  return direction;
}

double fraction_within(const Eigen::VectorXd& distances_m, double tau_m) {
  return static_cast<double>((distances_m.array() <= tau_m).count()) / static_cast<double>(distances_m.size());
}

}  // namespace

void MeshComparisonOptions::validate() const {
  core::require(!taus_m.empty(), "MeshComparisonOptions::taus_m", "at least one τ is needed");
  for (const double tau : taus_m) core::require_positive(tau, "MeshComparisonOptions::taus_m");
  core::require_count_in_range(reconstruction_samples, 1, 10'000'000, "MeshComparisonOptions::reconstruction_samples");
}

MeshComparison compare_meshes(const core::TriangleMesh& reconstruction, const core::TriangleMesh& truth,
                              const SurfaceSamples& truth_samples, const MeshComparisonOptions& options) {
  options.validate();
  if (truth_samples.size() == 0) throw std::invalid_argument("compare_meshes: no truth samples");
  const SurfaceSamples reconstruction_samples =
      sample_surface_uniformly(reconstruction, options.reconstruction_samples, options.seed);

  const OneDirection to_truth = measure(reconstruction_samples, truth);
  const OneDirection to_reconstruction = measure(truth_samples, reconstruction);

  MeshComparison comparison;
  comparison.reconstruction_to_truth = summarize_distances(to_truth.distances_m);
  comparison.truth_to_reconstruction = summarize_distances(to_reconstruction.distances_m);
  comparison.chamfer_m =
      0.5 * (comparison.reconstruction_to_truth.mean_m + comparison.truth_to_reconstruction.mean_m);
  comparison.hausdorff_m =
      std::max(comparison.reconstruction_to_truth.max_m, comparison.truth_to_reconstruction.max_m);
  comparison.normal_consistency = 0.5 * (to_truth.normal_agreement.mean() + to_reconstruction.normal_agreement.mean());

  std::vector<double> taus = options.taus_m;
  std::sort(taus.begin(), taus.end());
  taus.erase(std::unique(taus.begin(), taus.end()), taus.end());
  for (const double tau : taus) {
    FScore score;
    score.tau_m = tau;
    score.precision = fraction_within(to_truth.distances_m, tau);
    score.recall = fraction_within(to_reconstruction.distances_m, tau);
    const double sum = score.precision + score.recall;
    score.f = sum > 0.0 ? 2.0 * score.precision * score.recall / sum : 0.0;
    comparison.fscores.push_back(score);
  }
  return comparison;
}

}  // namespace palpate::evaluate
