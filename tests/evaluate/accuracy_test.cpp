#include "palpate/evaluate/accuracy.hpp"

#include <gtest/gtest.h>

#include "support/test_meshes.hpp"
#include "palpate/evaluate/surface_sampling.hpp"

namespace palpate::evaluate {
namespace {

TEST(Accuracy, SamplesOnTheSurfaceHaveZeroError) {
  const core::TriangleMesh sphere = testing::icosphere(0.05, 3);
  const SurfaceSamples samples = sample_surface_uniformly(sphere, 5000, 1);
  const DistanceSummary accuracy = compute_accuracy(samples.points, sphere);
  EXPECT_EQ(accuracy.count, 5000);
  EXPECT_LT(accuracy.max_m, 1e-15);
}

TEST(Accuracy, OutwardOffsetByDHasErrorD) {
  // On a convex polyhedron a point moved out along its face normal by d is at
  // distance exactly d from the surface.
  const core::TriangleMesh sphere = testing::icosphere(0.05, 3);
  const SurfaceSamples samples = sample_surface_uniformly(sphere, 5000, 2);
  const double d = 0.003;
  const DistanceSummary accuracy = compute_accuracy(samples.points + d * samples.normals, sphere);
  EXPECT_NEAR(accuracy.mean_m, d, 1e-12);
  EXPECT_NEAR(accuracy.median_m, d, 1e-12);
  EXPECT_NEAR(accuracy.p95_m, d, 1e-12);
  EXPECT_NEAR(accuracy.max_m, d, 1e-12);
}

TEST(Accuracy, SummaryOfKnownDistances) {
  // 0, 1, …, 100: mean 50, median 50, p95 95, max 100.
  const Eigen::VectorXd distances = Eigen::VectorXd::LinSpaced(101, 0.0, 100.0);
  const DistanceSummary summary = summarize_distances(distances);
  EXPECT_DOUBLE_EQ(summary.mean_m, 50.0);
  EXPECT_DOUBLE_EQ(summary.median_m, 50.0);
  EXPECT_DOUBLE_EQ(summary.p95_m, 95.0);
  EXPECT_DOUBLE_EQ(summary.max_m, 100.0);
  // Interpolated: the median of {1, 2} is 1.5.
  EXPECT_DOUBLE_EQ(summarize_distances(Eigen::Vector2d(2.0, 1.0)).median_m, 1.5);
  EXPECT_THROW(static_cast<void>(summarize_distances(Eigen::VectorXd())), std::invalid_argument);
}

}  // namespace
}  // namespace palpate::evaluate
