#include "palpate/evaluate/earliest_time_index.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace palpate::evaluate {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Small leaves: a leaf is scanned in time order and left at the first point
// in range, so its size matters less than how finely boxes prune.
constexpr std::uint32_t kLeafSize = 8;
// Depth of a median-split tree over < 2^32 points stays far below this.
constexpr int kMaxStack = 128;

double squared_distance(const double a[3], const double b[3]) {
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

EarliestTimeIndex::EarliestTimeIndex(const Eigen::MatrixX3d& points, const Eigen::VectorXd& times_s) {
  if (points.rows() != times_s.size()) throw std::invalid_argument("EarliestTimeIndex: one time per point expected");
  if (points.rows() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("EarliestTimeIndex: too many points");
  }
  points_.resize(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    points_[static_cast<std::size_t>(i)] = {{points(i, 0), points(i, 1), points(i, 2)}, times_s[i]};
  }
  if (points_.empty()) return;
  nodes_.reserve(2 * points_.size() / kLeafSize + 1);
  build(0, static_cast<std::uint32_t>(points_.size()));
}

std::uint32_t EarliestTimeIndex::build(std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node{};
  node.begin = begin;
  node.end = end;
  node.earliest_s = kInfinity;
  for (int axis = 0; axis < 3; ++axis) {
    node.lower[axis] = kInfinity;
    node.upper[axis] = -kInfinity;
  }
  for (std::uint32_t i = begin; i < end; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      node.lower[axis] = std::min(node.lower[axis], points_[i].position[axis]);
      node.upper[axis] = std::max(node.upper[axis], points_[i].position[axis]);
    }
    node.earliest_s = std::min(node.earliest_s, points_[i].t_s);
  }
  const auto first = points_.begin() + begin;
  const auto last = points_.begin() + end;
  if (end - begin <= kLeafSize) {
    std::sort(first, last, [](const TimedPoint& a, const TimedPoint& b) { return a.t_s < b.t_s; });
  } else {
    // Median split across the longest side of the box.
    int axis = 0;
    for (int a = 1; a < 3; ++a) {
      if (node.upper[a] - node.lower[a] > node.upper[axis] - node.lower[axis]) axis = a;
    }
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(first, points_.begin() + middle, last, [axis](const TimedPoint& a, const TimedPoint& b) {
      return a.position[axis] < b.position[axis];
    });
    build(begin, middle);
    node.second_child = build(middle, end);
  }
  nodes_[index] = node;
  return index;
}

std::uint32_t EarliestTimeIndex::earliest_point_within(const double query[3], double radius_squared,
                                                      std::uint32_t bound) const {
  // Squared distance from the query to a node's box (0 inside).
  auto box_distance_squared = [query](const Node& node) {
    double sum = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double gap = std::max({node.lower[axis] - query[axis], query[axis] - node.upper[axis], 0.0});
      sum += gap * gap;
    }
    return sum;
  };
  std::uint32_t best = bound;
  double earliest = best == kNoPoint ? kInfinity : points_[best].t_s;
  if (earliest <= nodes_[0].earliest_s) return best;  // nothing in the tree is earlier
  if (box_distance_squared(nodes_[0]) > radius_squared) return best;
  std::uint32_t stack[kMaxStack];
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const std::uint32_t index = stack[--depth];
    const Node& node = nodes_[index];
    // Pushed nodes reach the ball and could win when pushed; `earliest` may
    // have dropped since.
    if (node.earliest_s >= earliest) continue;
    if (node.second_child == 0) {
      for (std::uint32_t i = node.begin; i < node.end; ++i) {
        const TimedPoint& p = points_[i];
        if (p.t_s >= earliest) break;  // time-sorted: no later point can win
        if (squared_distance(p.position, query) <= radius_squared) {
          earliest = p.t_s;
          best = i;
          break;
        }
      }
      if (earliest <= nodes_[0].earliest_s) break;  // nothing in the tree is earlier
      continue;
    }
    // Push the child holding the earlier time last, so it is visited first:
    // finding an early time soon prunes more of the rest.
    std::uint32_t sooner = index + 1;
    std::uint32_t later = node.second_child;
    if (nodes_[later].earliest_s < nodes_[sooner].earliest_s) std::swap(sooner, later);
    auto may_win = [&](std::uint32_t child) {
      return nodes_[child].earliest_s < earliest && box_distance_squared(nodes_[child]) <= radius_squared;
    };
    if (may_win(later)) stack[depth++] = later;
    if (may_win(sooner)) stack[depth++] = sooner;
  }
  return best;
}

Eigen::VectorXd EarliestTimeIndex::earliest_within(const Eigen::MatrixX3d& queries, double radius_m) const {
  if (!(radius_m >= 0.0)) throw std::invalid_argument("EarliestTimeIndex: the radius must be >= 0");
  Eigen::VectorXd earliest = Eigen::VectorXd::Constant(queries.rows(), kInfinity);
  if (points_.empty()) return earliest;
  const double radius_squared = radius_m * radius_m;
  std::uint32_t previous = kNoPoint;
  for (Eigen::Index i = 0; i < queries.rows(); ++i) {
    const double query[3] = {queries(i, 0), queries(i, 1), queries(i, 2)};
    const bool previous_in_range =
        previous != kNoPoint && squared_distance(points_[previous].position, query) <= radius_squared;
    const std::uint32_t bound = previous_in_range ? previous : kNoPoint;
    const std::uint32_t found = earliest_point_within(query, radius_squared, bound);
    if (found != kNoPoint) {
      earliest[i] = points_[found].t_s;
      previous = found;
    }
  }
  return earliest;
}

}  // namespace palpate::evaluate
