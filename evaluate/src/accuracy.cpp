#include "palpate/evaluate/accuracy.hpp"

namespace palpate::evaluate {

DistanceSummary compute_accuracy(const Eigen::MatrixX3d& positions, const geometry::SurfaceDistanceTree& object) {
  return summarize_distances(object.distances(positions));
}

DistanceSummary compute_accuracy(const Eigen::MatrixX3d& positions, const core::TriangleMesh& object) {
  return compute_accuracy(positions, geometry::SurfaceDistanceTree(object));
}

}  // namespace palpate::evaluate
