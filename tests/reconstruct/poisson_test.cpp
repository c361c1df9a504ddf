// Poisson's surface trimmed to the points on open patches, as touch gives them
// (a band of touches inside cup1, the noisy inside of cup4): it stays on the
// points and still covers them; the closed option still closes.

#include "palpate/reconstruct/poisson.hpp"

#include <gtest/gtest.h>

#include "palpate/core/option_check.hpp"
#include "palpate/evaluate/mesh_comparison.hpp"
#include "palpate/evaluate/point_index.hpp"
#include "palpate/geometry/mesh_validity.hpp"
#include "palpate/geometry/surface_distance.hpp"
#include "palpate/reconstruct/pcl_poisson.hpp"
#include "reconstruct_test_clouds.hpp"

namespace palpate::reconstruct {
namespace {

OrientedPoints oriented(const core::TactileCloud& cloud) {
  return preprocess(cloud, {}, /*need_normals=*/true, "patch");
}

/// Largest distance from 20,000 uniform samples of `mesh` to the nearest of `points`, m.
double surface_to_points_max_m(const core::TriangleMesh& mesh, const Eigen::MatrixX3d& points) {
  const evaluate::SurfaceSamples samples = evaluate::sample_surface_uniformly(mesh, 20000, 5);
  return evaluate::PointIndex(points).nearest_distances_within(samples.points, 1.0).maxCoeff();
}

/// Fraction of `points` within `tau_m` of the surface of `mesh`.
double points_within(const Eigen::MatrixX3d& points, const core::TriangleMesh& mesh, double tau_m) {
  const Eigen::VectorXd distances = geometry::SurfaceDistanceTree(mesh).distances(points);
  return static_cast<double>((distances.array() <= tau_m).count()) / static_cast<double>(distances.size());
}

class PoissonOnABand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    points_ = oriented(testing::cup_band_cloud());
    spacing_m_ = average_spacing_m(points_.points, PoissonOptions{}.spacing_neighbours);
  }
  static OrientedPoints points_;
  static double spacing_m_;
};
OrientedPoints PoissonOnABand::points_;
double PoissonOnABand::spacing_m_ = 0.0;

TEST_F(PoissonOnABand, TrimmedSurfaceStaysOnThePointsAndCoversThem) {
  const core::TriangleMesh mesh = reconstruct_poisson(points_, {});
  // Every kept face has its corners and centroid within 3 s of a point; the
  // rest of a face lies at most about half an edge farther.
  EXPECT_LE(surface_to_points_max_m(mesh, points_.points), 4.0 * spacing_m_) << "s = " << spacing_m_;
  // The cut follows the points to about s, so the points near it stay covered.
  EXPECT_GE(points_within(points_.points, mesh, 0.001), 0.99);
  // Manifold, open at the band's two edges where the points end.
  const geometry::MeshValidity validity = geometry::check_mesh_validity(mesh);
  EXPECT_TRUE(validity.oriented_manifold);
  EXPECT_FALSE(validity.closed);
}

TEST_F(PoissonOnABand, ClosedOptionClosesTheBandFarFromThePoints) {
  PoissonOptions closed;
  closed.trim_distance_spacings = 0.0;
  const core::TriangleMesh mesh = reconstruct_poisson(points_, closed);
  const geometry::MeshValidity validity = geometry::check_mesh_validity(mesh);
  EXPECT_TRUE(validity.closed);
  EXPECT_GT(validity.volume_m3, 0.0);
  EXPECT_GE(points_within(points_.points, mesh, 0.001), 0.99);
  // What the trimming removes: the level set closes the band far from it.
  EXPECT_GT(surface_to_points_max_m(mesh, points_.points), 10.0 * spacing_m_);
}

TEST_F(PoissonOnABand, PclPoissonTheBenchsPeerCoversThePoints) {
  const core::TriangleMesh mesh = reconstruct_pcl_poisson(points_, {});
  EXPECT_GE(points_within(points_.points, mesh, 0.001), 0.99);
  PclPoissonOptions deeper_than_possible;
  deeper_than_possible.depth = 13;
  EXPECT_THROW(deeper_than_possible.validate(), core::OptionError);
}

TEST(PoissonTrim, NoisyCupInsideIsWithinFiveMillimetresOfTheWholeCup) {
  // 10,000 samples of cup4's inside, σ = 1 mm along the normal; precision
  // against the whole cup, recall against the inside.
  const core::GroundTruthObject cup = testing::load_object("cup4");
  const OrientedPoints points = oriented(testing::noisy_region_cloud(cup, "inside", 10000, 0.001, 21));
  const core::TriangleMesh mesh = reconstruct_poisson(points, {});
  evaluate::MeshComparisonOptions options;
  options.taus_m = {0.005};
  options.reconstruction_samples = 20000;
  const evaluate::MeshComparison comparison = evaluate::compare_meshes(
      mesh, cup.mesh, evaluate::sample_surface_uniformly(core::region_mesh(cup, "inside"), 20000, 3), options);
  EXPECT_GE(comparison.fscores.front().f, 0.97);
  EXPECT_LE(comparison.hausdorff_m, 0.010);
}

TEST(PoissonTrim, NegativeTrimIsRejected) {
  PoissonOptions options;
  options.trim_distance_spacings = -1.0;
  EXPECT_THROW(options.validate(), core::OptionError);
}

}  // namespace
}  // namespace palpate::reconstruct
