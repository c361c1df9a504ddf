#include "palpate/evaluate/accuracy.hpp"

namespace palpate::evaluate {

DistanceSummary compute_accuracy(const Eigen::MatrixX3d& positions, const SurfaceDistanceTree& object) {
  return summarize_distances(object.distances(positions));
}

DistanceSummary compute_accuracy(const Eigen::MatrixX3d& positions, const core::TriangleMesh& object) {
  return compute_accuracy(positions, SurfaceDistanceTree(object));
}

}  // namespace palpate::evaluate
