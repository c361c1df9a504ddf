#include "palpate/evaluate/point_index.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nanoflann.hpp>
#include <stdexcept>
#include <vector>

namespace palpate::evaluate {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Leaves of ~16 points balance tree depth against the linear scan in a leaf.
constexpr std::size_t kLeafSize = 16;

/// The point array in the form nanoflann's dataset adaptor expects.
struct PointArray {
  std::vector<std::array<double, 3>> points;

  [[nodiscard]] std::size_t kdtree_get_point_count() const { return points.size(); }
  [[nodiscard]] double kdtree_get_pt(std::uint32_t index, std::size_t dim) const { return points[index][dim]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*unused*/) const {
    return false;  // let nanoflann compute it
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointArray>, PointArray,
                                                   3, std::uint32_t>;

/// The nearest point within a fixed radius: a 1-NN result set whose worst
/// distance starts at radius² instead of +∞, so the tree prunes every branch
/// farther than the radius from the first step on.
class NearestWithinRadius {
 public:
  using DistanceType = double;
  using IndexType = std::uint32_t;

  explicit NearestWithinRadius(double radius_squared) : best_squared_(radius_squared) {}

  [[nodiscard]] bool full() const { return true; }
  [[nodiscard]] double worstDist() const { return best_squared_; }
  bool addPoint(double distance_squared, std::uint32_t /*index*/) {
    // nanoflann offers the points of a leaf that beat worstDist() as it was on
    // entering the leaf, so each must still be compared with the best so far.
    if (distance_squared < best_squared_) {
      best_squared_ = distance_squared;
      found_ = true;
    }
    return true;
  }
  [[nodiscard]] bool found() const { return found_; }
  [[nodiscard]] double best_squared() const { return best_squared_; }

 private:
  double best_squared_;
  bool found_ = false;
};

/// radius² nudged up one ulp: nanoflann keeps distances strictly below the
/// bound, the metrics count points at distance ≤ radius.
double inclusive_squared_bound(double radius_m) {
  if (!(radius_m >= 0.0)) throw std::invalid_argument("PointIndex: the radius must be >= 0");
  return std::nextafter(radius_m * radius_m, kInfinity);
}

}  // namespace

struct PointIndex::Tree {
  PointArray data;
  KdTree kd_tree;

  explicit Tree(PointArray points)
      : data(std::move(points)), kd_tree(3, data, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {}
};

PointIndex::PointIndex(const Eigen::MatrixX3d& points) {
  if (points.rows() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("PointIndex: more than 2^32 points");
  }
  PointArray array;
  array.points.resize(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    array.points[static_cast<std::size_t>(i)] = {points(i, 0), points(i, 1), points(i, 2)};
  }
  tree_ = std::make_unique<Tree>(std::move(array));
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

Eigen::Index PointIndex::size() const { return static_cast<Eigen::Index>(tree_->data.points.size()); }

Eigen::VectorXd PointIndex::nearest_distances_within(const Eigen::MatrixX3d& queries, double max_distance_m) const {
  const double bound_squared = inclusive_squared_bound(max_distance_m);
  Eigen::VectorXd distances = Eigen::VectorXd::Constant(queries.rows(), kInfinity);
  if (size() == 0) return distances;
  const nanoflann::SearchParams params;
  for (Eigen::Index i = 0; i < queries.rows(); ++i) {
    const std::array<double, 3> query{queries(i, 0), queries(i, 1), queries(i, 2)};
    NearestWithinRadius result(bound_squared);
    tree_->kd_tree.findNeighbors(result, query.data(), params);
    if (result.found()) distances[i] = std::sqrt(result.best_squared());
  }
  return distances;
}

}  // namespace palpate::evaluate
