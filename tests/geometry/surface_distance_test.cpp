#include "palpate/geometry/surface_distance.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/test_meshes.hpp"

namespace palpate::geometry {
namespace {

TEST(SurfaceDistanceTree, DistanceToASquareIsAnalytic) {
  // The unit square [0,1]² at z = 0: above it the distance is |z|, beyond an
  // edge it is the distance to that edge, beyond a corner to that corner.
  const geometry::SurfaceDistanceTree tree(testing::plane_grid(1.0, 1.0, 8));
  Eigen::MatrixX3d points(4, 3);
  points << 0.3, 0.7, 0.25,   // above the inside
      0.5, 0.5, -0.1,         // below
      1.3, 0.5, 0.4,          // beyond the edge x = 1
      -0.3, -0.4, 0.0;        // beyond the corner (0, 0)
  const Eigen::VectorXd distances = tree.distances(points);
  EXPECT_NEAR(distances[0], 0.25, 1e-15);
  EXPECT_NEAR(distances[1], 0.1, 1e-15);
  EXPECT_NEAR(distances[2], 0.5, 1e-15);
  EXPECT_NEAR(distances[3], 0.5, 1e-15);
}

TEST(SurfaceDistanceTree, ClosestFaceHoldsTheFoot) {
  const core::TriangleMesh plane = testing::plane_grid(1.0, 1.0, 4);
  const geometry::ClosestSurfacePoints closest =
      geometry::SurfaceDistanceTree(plane).closest((Eigen::MatrixX3d(1, 3) << 0.1, 0.05, 0.2).finished());
  // (0.1, 0.05) lies in cell (0, 0), in its lower-right triangle (face 0: a, a+1, a+n+1).
  EXPECT_EQ(closest.faces[0], 0);
  EXPECT_NEAR(closest.distances[0], 0.2, 1e-15);
}

TEST(SurfaceDistanceTree, RandomOrderQueriesMatchSortedOnes) {
  // Each query starts from the previous answer; the answer must not depend on order.
  const core::TriangleMesh sphere = testing::icosphere(1.0, 3);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixX3d points(500, 3);
  for (Eigen::Index i = 0; i < points.rows(); ++i) points.row(i) << normal(rng), normal(rng), normal(rng);
  const geometry::SurfaceDistanceTree tree(sphere);
  const Eigen::VectorXd all = tree.distances(points);
  for (Eigen::Index i = 0; i < points.rows(); i += 37) {
    EXPECT_EQ(tree.distances(points.row(i))[0], all[i]);
  }
}

TEST(SurfaceDistanceTree, AHintedClosestPointIsTheClosestPoint) {
  // Whatever face the hint names (none, a far one, a face without area, one
  // out of range), the answer is the exact closest point of the surface.
  core::TriangleMesh sphere = testing::icosphere(1.0, 3);
  const int faces = static_cast<int>(sphere.num_faces());
  sphere.faces.conservativeResize(faces + 1, 3);
  sphere.faces.row(faces) << 0, 0, 0;  // a face without area
  const geometry::SurfaceDistanceTree tree(sphere);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d p(normal(rng), normal(rng), normal(rng));
    const geometry::ClosestSurfacePoints exact = tree.closest(p.transpose());
    for (const int hint : {-1, 0, faces / 2, faces, faces + 7}) {
      const geometry::SurfacePoint found = tree.closest_point(p, hint);
      EXPECT_NEAR((found.point - p).norm(), exact.distances[0], 1e-12) << "hint " << hint;
      ASSERT_GE(found.face, 0);
      ASSERT_LT(found.face, faces) << "never the face without area";
    }
  }
}

TEST(SurfaceDistanceTree, RejectsAMeshWithoutArea) {
  core::TriangleMesh flat = testing::plane_grid(1.0, 1.0, 1);
  flat.vertices.col(1).setZero();
  EXPECT_THROW(geometry::SurfaceDistanceTree{flat}, std::invalid_argument);
}

}  // namespace
}  // namespace palpate::geometry
