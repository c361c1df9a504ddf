#pragma once
// A KD-tree over a fixed set of 3-D points (nanoflann, kept out of this header)
// answering the radius-bounded nearest-neighbour queries of coverage.

#include <Eigen/Core>
#include <memory>

namespace palpate::evaluate {

class PointIndex {
 public:
  /// Indexes the rows of `points` (N×3, metres; copied, so `points` may die).
  explicit PointIndex(const Eigen::MatrixX3d& points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  [[nodiscard]] Eigen::Index size() const;

  /// For each row of `queries` (M×3, metres): the distance to the nearest
  /// indexed point when it is ≤ `max_distance_m`, +infinity otherwise. The
  /// bound prunes the search, so queries far from every point are cheap;
  /// queries in a spatially coherent order are faster still.
  [[nodiscard]] Eigen::VectorXd nearest_distances_within(const Eigen::MatrixX3d& queries,
                                                         double max_distance_m) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace palpate::evaluate
