#pragma once
// Rejects point sets without 3-D extent, on which the methods built on a 3-D
// Delaunay triangulation have nothing to work with; private to reconstruct/.

#include <Eigen/Eigenvalues>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

/// Throws core::InputError naming points.source when the points lie on one
/// plane (smallest principal extent below 1e-9 of the largest), e.g. a raster
/// scan of a flat face.
inline void require_spanning_volume(const OrientedPoints& points, const std::string& method) {
  const Eigen::RowVector3d mean = points.points.colwise().mean();
  const Eigen::MatrixX3d centred = points.points.rowwise() - mean;
  const Eigen::Matrix3d covariance = centred.transpose() * centred;
  const Eigen::Vector3d variances = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
  if (variances(2) > 0.0 && variances(0) > 1e-18 * variances(2)) return;
  throw core::InputError(points.source, "the " + std::to_string(points.size()) + " points lie on a plane or a line: " +
                                            method + " needs points that span a volume");
}

}  // namespace palpate::reconstruct
