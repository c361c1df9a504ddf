#include "palpate/evaluate/surface_sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_meshes.hpp"

namespace palpate::evaluate {
namespace {

TEST(SurfaceSampling, PointsLieOnTheirFacesWithTheFaceNormal) {
  const core::TriangleMesh sphere = testing::icosphere(0.05, 2);
  const SurfaceSamples samples = sample_surface_uniformly(sphere, 2000, 7);
  ASSERT_EQ(samples.size(), 2000);
  const Eigen::MatrixX3d normals = core::face_normals(sphere);
  for (Eigen::Index i = 0; i < samples.size(); ++i) {
    const int face = samples.faces[i];
    const Eigen::RowVector3d a = sphere.vertices.row(sphere.faces(face, 0));
    // On the face's plane, inside the circumsphere of the sphere.
    EXPECT_NEAR((samples.points.row(i) - a).dot(normals.row(face)), 0.0, 1e-15);
    EXPECT_LE(samples.points.row(i).norm(), 0.05 + 1e-15);
    EXPECT_EQ(samples.normals.row(i), normals.row(face));
    if (i > 0) {
      EXPECT_LE(samples.faces[i - 1], face) << "not grouped by face";
    }
  }
}

TEST(SurfaceSampling, DensityIsUniformOverArea) {
  // Two unequal halves of a rectangle: [0, 0.25] and [0.25, 1] along x, the
  // second made of smaller triangles. Counts follow area, not face count.
  core::TriangleMesh coarse = testing::plane_grid(0.25, 1.0, 1);
  core::TriangleMesh fine = testing::plane_grid(0.75, 1.0, 6);
  fine.vertices.col(0).array() += 0.25;
  core::append(coarse, fine);
  const Eigen::Index count = 40000;
  const SurfaceSamples samples = sample_surface_uniformly(coarse, count, 3);
  const double left = static_cast<double>((samples.points.col(0).array() < 0.25).count()) / count;
  // Binomial standard error sqrt(0.25·0.75/40000) ≈ 0.0022; 5 σ.
  EXPECT_NEAR(left, 0.25, 0.011);
  // Uniform within a triangle too: the mean of x over the coarse half is its centroid, 0.125.
  const Eigen::ArrayXd x = samples.points.col(0).array();
  const double mean_left = (x < 0.25).select(x, 0.0).sum() / (x < 0.25).count();
  EXPECT_NEAR(mean_left, 0.125, 0.002);
}

TEST(SurfaceSampling, SameSeedSameSamples) {
  const core::TriangleMesh sphere = testing::icosphere(1.0, 1);
  const SurfaceSamples a = sample_surface_uniformly(sphere, 100, 11);
  const SurfaceSamples b = sample_surface_uniformly(sphere, 100, 11);
  const SurfaceSamples c = sample_surface_uniformly(sphere, 100, 12);
  EXPECT_EQ(a.points, b.points);
  EXPECT_NE(a.points, c.points);
}

TEST(SurfaceSampling, ZeroAreaFacesAreNeverDrawn) {
  core::TriangleMesh mesh = testing::plane_grid(1.0, 1.0, 1);
  mesh.vertices.conservativeResize(5, 3);
  mesh.vertices.row(4) << 2.0, 2.0, 0.0;
  mesh.faces.conservativeResize(3, 3);
  mesh.faces.row(2) << 0, 3, 3;  // a degenerate triangle
  const SurfaceSamples samples = sample_surface_uniformly(mesh, 5000, 1);
  EXPECT_EQ((samples.faces.array() == 2).count(), 0);
}

TEST(SurfaceSampling, RejectsAMeshWithoutArea) {
  core::TriangleMesh flat = testing::plane_grid(1.0, 1.0, 1);
  flat.vertices.col(1).setZero();
  EXPECT_THROW(static_cast<void>(sample_surface_uniformly(flat, 10, 0)), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(sample_surface_uniformly(testing::plane_grid(1, 1, 1), -1, 0)),
               std::invalid_argument);
}

}  // namespace
}  // namespace palpate::evaluate
