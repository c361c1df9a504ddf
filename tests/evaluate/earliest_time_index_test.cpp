#include "palpate/evaluate/earliest_time_index.hpp"

#include <gtest/gtest.h>

#include "support/test_meshes.hpp"

#include <limits>
#include <random>

namespace palpate::evaluate {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

using testing::random_points;

/// The earliest time within `radius` of each query, by checking every point.
Eigen::VectorXd brute_force(const Eigen::MatrixX3d& points, const Eigen::VectorXd& times,
                            const Eigen::MatrixX3d& queries, double radius) {
  Eigen::VectorXd earliest = Eigen::VectorXd::Constant(queries.rows(), kInfinity);
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    for (Eigen::Index i = 0; i < points.rows(); ++i) {
      if ((points.row(i) - queries.row(q)).squaredNorm() <= radius * radius) {
        earliest[q] = std::min(earliest[q], times[i]);
      }
    }
  }
  return earliest;
}

TEST(EarliestTimeIndex, MatchesBruteForceForRandomTimes) {
  const Eigen::MatrixX3d points = random_points(3000, 1);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> uniform(0.0, 35.0);
  Eigen::VectorXd times(points.rows());
  for (Eigen::Index i = 0; i < times.size(); ++i) times[i] = uniform(rng);
  const Eigen::MatrixX3d queries = random_points(400, 3);
  for (const double radius : {0.0, 0.004, 0.01, 0.03}) {
    const Eigen::VectorXd expected = brute_force(points, times, queries, radius);
    EXPECT_EQ(EarliestTimeIndex(points, times).earliest_within(queries, radius), expected) << radius;
  }
}

TEST(EarliestTimeIndex, MatchesBruteForceForASweep) {
  // Times growing along x, as when a hand sweeps a surface.
  const Eigen::MatrixX3d points = random_points(3000, 4);
  const Eigen::VectorXd times = 100.0 * points.col(0);
  const Eigen::MatrixX3d queries = random_points(400, 5);
  const Eigen::VectorXd expected = brute_force(points, times, queries, 0.008);
  EXPECT_EQ(EarliestTimeIndex(points, times).earliest_within(queries, 0.008), expected);
}

TEST(EarliestTimeIndex, MatchesBruteForceForCoherentQueriesAndWholeSeconds) {
  // Queries along a line (each near the last, so each search starts from the
  // previous answer) and times in whole seconds with many ties, as coverage uses.
  const Eigen::MatrixX3d points = random_points(3000, 8);
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> second(0, 20);
  Eigen::VectorXd times(points.rows());
  for (Eigen::Index i = 0; i < times.size(); ++i) times[i] = second(rng);
  Eigen::MatrixX3d queries(500, 3);
  for (Eigen::Index q = 0; q < queries.rows(); ++q) queries.row(q) << 0.0002 * q, 0.05, 0.05 + 0.0001 * q;
  for (const double radius : {0.003, 0.01}) {
    const Eigen::VectorXd expected = brute_force(points, times, queries, radius);
    EXPECT_EQ(EarliestTimeIndex(points, times).earliest_within(queries, radius), expected) << radius;
  }
}

TEST(EarliestTimeIndex, RadiusIsInclusive) {
  const Eigen::MatrixX3d points = (Eigen::MatrixX3d(2, 3) << 0, 0, 0, 0.5, 0, 0).finished();
  const Eigen::MatrixX3d query = (Eigen::MatrixX3d(1, 3) << 0.25, 0, 0).finished();
  const EarliestTimeIndex index(points, Eigen::Vector2d(7.0, 3.0));
  EXPECT_EQ(index.earliest_within(query, 0.25)[0], 3.0);
  EXPECT_EQ(index.earliest_within(query, 0.2499)[0], kInfinity);
}

TEST(EarliestTimeIndex, EmptyIndexFindsNothing) {
  const EarliestTimeIndex index(Eigen::MatrixX3d(0, 3), Eigen::VectorXd(0));
  EXPECT_EQ(index.earliest_within(random_points(2, 6), 1.0)[1], kInfinity);
  EXPECT_THROW(EarliestTimeIndex(random_points(2, 7), Eigen::VectorXd(3)), std::invalid_argument);
}

}  // namespace
}  // namespace palpate::evaluate
