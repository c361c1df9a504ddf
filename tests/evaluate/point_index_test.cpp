#include "palpate/evaluate/point_index.hpp"

#include <gtest/gtest.h>

#include "support/test_meshes.hpp"

#include <cmath>
#include <limits>
#include <random>

namespace palpate::evaluate {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

using testing::random_points;

TEST(PointIndex, NearestWithinMatchesBruteForce) {
  const Eigen::MatrixX3d points = random_points(2000, 1);
  const Eigen::MatrixX3d queries = random_points(300, 2);
  const double bound = 0.006;
  const PointIndex index(points);
  const Eigen::VectorXd found = index.nearest_distances_within(queries, bound);
  int finite = 0;
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    const double nearest = (points.rowwise() - queries.row(q)).rowwise().norm().minCoeff();
    if (nearest <= bound) {
      EXPECT_NEAR(found[q], nearest, 1e-15);
      ++finite;
    } else {
      EXPECT_EQ(found[q], kInfinity);
    }
  }
  // Both branches were exercised.
  EXPECT_GT(finite, 10);
  EXPECT_LT(finite, 290);
}

TEST(PointIndex, BoundIsInclusive) {
  const Eigen::MatrixX3d points = (Eigen::MatrixX3d(1, 3) << 0.0, 0.0, 0.0).finished();
  const Eigen::MatrixX3d query = (Eigen::MatrixX3d(1, 3) << 0.25, 0.0, 0.0).finished();
  EXPECT_EQ(PointIndex(points).nearest_distances_within(query, 0.25)[0], 0.25);
  EXPECT_EQ(PointIndex(points).nearest_distances_within(query, 0.2499)[0], kInfinity);
}

TEST(PointIndex, EmptyIndexFindsNothing) {
  const PointIndex index(Eigen::MatrixX3d(0, 3));
  EXPECT_EQ(index.size(), 0);
  EXPECT_EQ(index.nearest_distances_within(random_points(3, 5), 1.0)[2], kInfinity);
}

}  // namespace
}  // namespace palpate::evaluate
