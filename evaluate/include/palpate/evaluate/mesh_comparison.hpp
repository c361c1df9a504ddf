#pragma once
// A reconstructed mesh against the ground-truth region: Chamfer and Hausdorff
// distances, normal consistency and the F-score of Tanks and Temples (Knapitsch
// et al. 2017), all from uniform area samples of each mesh measured against
// the other mesh's exact surface.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/evaluate/distance_summary.hpp"
#include "palpate/evaluate/surface_sampling.hpp"

namespace palpate::evaluate {

struct MeshComparisonOptions {
  /// The τ at which the F-score is reported, metres; each > 0.
  std::vector<double> taus_m{0.001, 0.002, 0.005, 0.010, 0.020};
  /// Uniform area samples drawn on the reconstruction; in [1, 10⁷].
  Eigen::Index reconstruction_samples = 200000;
  /// Seed of the reconstruction's samples (std::mt19937_64).
  std::uint64_t seed = 1;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

struct FScore {
  double tau_m = 0.0;
  /// Fraction of reconstruction samples within τ of the truth.
  double precision = 0.0;
  /// Fraction of truth samples within τ of the reconstruction.
  double recall = 0.0;
  /// Harmonic mean of precision and recall; 0 when both are 0.
  double f = 0.0;
};

struct MeshComparison {
  /// Mean of the two directions' mean distances, metres.
  double chamfer_m = 0.0;
  /// Larger of the two directions' largest distances, metres: the Hausdorff
  /// distance as seen by the samples (never above the true one).
  double hausdorff_m = 0.0;
  /// Mean of the two directions' means of |n_sample · n_closest face|, in [0, 1]
  /// (1 when every sample's face is parallel to the face closest to it).
  double normal_consistency = 0.0;
  /// One per τ, ascending τ.
  std::vector<FScore> fscores;
  /// Distances of the reconstruction's samples to the truth surface.
  DistanceSummary reconstruction_to_truth;
  /// Distances of the truth's samples to the reconstruction surface.
  DistanceSummary truth_to_reconstruction;
};

/// Compares `reconstruction` with `truth` (both metres, same frame, both with
/// area). `truth_samples` are uniform area samples of `truth` (drawn once by
/// the caller, who also uses them for coverage); the reconstruction's samples
/// are drawn here. Throws core::InputError for bad options and
/// std::invalid_argument for a mesh without area or empty truth samples.
[[nodiscard]] MeshComparison compare_meshes(const core::TriangleMesh& reconstruction, const core::TriangleMesh& truth,
                                            const SurfaceSamples& truth_samples,
                                            const MeshComparisonOptions& options);

}  // namespace palpate::evaluate
