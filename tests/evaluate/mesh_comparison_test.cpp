#include "palpate/evaluate/mesh_comparison.hpp"

#include <gtest/gtest.h>

#include "support/test_meshes.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::evaluate {
namespace {

MeshComparison compare(const core::TriangleMesh& reconstruction, const core::TriangleMesh& truth,
                       Eigen::Index samples = 20000) {
  MeshComparisonOptions options;
  options.reconstruction_samples = samples;
  return compare_meshes(reconstruction, truth, sample_surface_uniformly(truth, samples, 0), options);
}

const FScore& at_tau(const MeshComparison& comparison, double tau) {
  for (const FScore& score : comparison.fscores) {
    if (score.tau_m == tau) return score;
  }
  throw std::out_of_range("no such tau");
}

TEST(MeshComparison, MeshAgainstItselfIsPerfect) {
  const core::TriangleMesh sphere = testing::icosphere(0.05, 3);
  const MeshComparison comparison = compare(sphere, sphere);
  EXPECT_LT(comparison.chamfer_m, 1e-15);
  EXPECT_LT(comparison.hausdorff_m, 1e-15);
  EXPECT_NEAR(comparison.normal_consistency, 1.0, 1e-12);
  ASSERT_EQ(comparison.fscores.size(), 5U);
  for (const FScore& score : comparison.fscores) {
    EXPECT_EQ(score.precision, 1.0);
    EXPECT_EQ(score.recall, 1.0);
    EXPECT_EQ(score.f, 1.0);
  }
}

TEST(MeshComparison, PlaneShiftedAlongItsNormalByDHasChamferD) {
  const double d = 0.004;
  const core::TriangleMesh truth = testing::plane_grid(0.1, 0.1, 10);
  const core::TriangleMesh shifted = testing::plane_grid(0.1, 0.1, 7, d);
  const MeshComparison comparison = compare(shifted, truth);
  EXPECT_NEAR(comparison.chamfer_m, d, 1e-12);
  EXPECT_NEAR(comparison.hausdorff_m, d, 1e-12);
  EXPECT_NEAR(comparison.normal_consistency, 1.0, 1e-12);
  // Everything lies at exactly d: nothing within 2 mm, everything within 5 mm.
  EXPECT_EQ(at_tau(comparison, 0.002).f, 0.0);
  EXPECT_EQ(at_tau(comparison, 0.005).f, 1.0);
}

TEST(MeshComparison, SphereScaledByDHasChamferAboutD) {
  // r → r + d scales each face's plane distance from the centre too: on an
  // icosphere of 1280 faces that distance is ≥ 0.995 r, so Chamfer ∈ [0.99 d, d].
  const double r = 0.05;
  const double d = 0.002;
  const MeshComparison comparison = compare(testing::icosphere(r + d, 3), testing::icosphere(r, 3));
  EXPECT_NEAR(comparison.chamfer_m, d, 0.02 * d);
  EXPECT_LE(comparison.hausdorff_m, d * 1.02);
}

TEST(MeshComparison, ChamferIsSymmetric) {
  // A small square above a large one: the two directions differ a lot (every
  // point of the small one is 3 mm away; most of the large one is farther).
  const core::TriangleMesh large = testing::plane_grid(0.1, 0.1, 10);
  core::TriangleMesh small = testing::plane_grid(0.05, 0.05, 5, 0.003);
  small.vertices.col(0).array() += 0.025;
  small.vertices.col(1).array() += 0.025;
  const MeshComparison ab = compare(small, large, 40000);
  const MeshComparison ba = compare(large, small, 40000);
  EXPECT_NEAR(ab.reconstruction_to_truth.mean_m, 0.003, 1e-12);
  EXPECT_GT(ab.truth_to_reconstruction.mean_m, 0.01);
  // Different samples in each order: equal within sampling error (< 1 %).
  EXPECT_NEAR(ab.chamfer_m, ba.chamfer_m, 0.01 * ab.chamfer_m);
  EXPECT_NEAR(ab.hausdorff_m, ba.hausdorff_m, 0.02 * ab.hausdorff_m);
  // Precision and recall swap roles.
  EXPECT_NEAR(at_tau(ab, 0.005).precision, at_tau(ba, 0.005).recall, 0.01);
  EXPECT_NEAR(at_tau(ab, 0.005).recall, at_tau(ba, 0.005).precision, 0.01);
  EXPECT_EQ(at_tau(ab, 0.005).precision, 1.0);
  // Recall: the large square's points within horizontal reach h = √(0.005² − 0.003²)
  // = 0.004 of the small one: (0.05² + 4 · 0.05 · h + π h²) / 0.1² = 0.335.
  EXPECT_NEAR(at_tau(ab, 0.005).recall, 0.335, 0.01);
}

TEST(MeshComparison, ExtraTauIsReportedOnce) {
  const core::TriangleMesh plane = testing::plane_grid(0.1, 0.1, 2);
  MeshComparisonOptions options;
  options.reconstruction_samples = 100;
  options.taus_m.push_back(0.005);  // already there
  options.taus_m.push_back(0.003);
  const MeshComparison comparison = compare_meshes(plane, plane, sample_surface_uniformly(plane, 100, 0), options);
  EXPECT_EQ(comparison.fscores.size(), 6U);
}

TEST(MeshComparison, BadOptionsAreRejected) {
  MeshComparisonOptions options;
  options.taus_m = {0.0};
  EXPECT_THROW(options.validate(), core::InputError);
  options.taus_m = {0.001};
  options.reconstruction_samples = 0;
  EXPECT_THROW(options.validate(), core::InputError);
}

}  // namespace
}  // namespace palpate::evaluate
