#pragma once
// When was each place first touched? A KD-tree over timed points answering
// "the earliest time of any point within r of q", for the coverage-over-time
// curve.
//
// Why not nanoflann: a radius search there visits every point in the ball,
// and a dense tactile cloud holds hundreds of samples within 5 mm of a
// surface point. Here each node keeps the earliest time in its subtree, so
// subtrees that cannot beat the best time found so far are skipped whole; an
// aggregate nanoflann's nodes do not carry.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace palpate::evaluate {

class EarliestTimeIndex {
 public:
  /// Indexes the rows of `points` (N×3, metres) with times `times_s` (N, s,
  /// finite); both copied. Throws std::invalid_argument when the sizes differ.
  EarliestTimeIndex(const Eigen::MatrixX3d& points, const Eigen::VectorXd& times_s);

  [[nodiscard]] Eigen::Index size() const { return static_cast<Eigen::Index>(points_.size()); }

  /// For each row of `queries` (M×3, metres): the earliest time of an indexed
  /// point at distance ≤ `radius_m` (≥ 0, metres); +infinity when there is
  /// none. Each search starts from the previous query's answer when that
  /// point is in range too, so runs of nearby queries are much faster.
  [[nodiscard]] Eigen::VectorXd earliest_within(const Eigen::MatrixX3d& queries, double radius_m) const;

 private:
  struct TimedPoint {
    double position[3];  ///< m
    double t_s;
  };
  /// Nodes in depth-first order: a node's first child is the next node.
  struct Node {
    double lower[3];
    double upper[3];
    /// earliest t_s in the subtree
    double earliest_s;
    /// the subtree's points are points_[begin, end); leaves keep them by increasing t_s
    std::uint32_t begin;
    std::uint32_t end;
    /// index of the second child; 0 for a leaf
    std::uint32_t second_child;
  };

  static constexpr std::uint32_t kNoPoint = 0xffffffff;

  std::uint32_t build(std::uint32_t begin, std::uint32_t end);
  /// The earliest point within range of `query`, given `bound`: a point in
  /// range (or kNoPoint) whose time bounds the answer from above. Returns the
  /// index into points_ of the answer, or kNoPoint.
  [[nodiscard]] std::uint32_t earliest_point_within(const double query[3], double radius_squared,
                                                    std::uint32_t bound) const;

  std::vector<TimedPoint> points_;
  std::vector<Node> nodes_;
};

}  // namespace palpate::evaluate
