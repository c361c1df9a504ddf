#pragma once
// Rejects point sets without 3-D extent, on which the methods built on a 3-D
// Delaunay triangulation have nothing to work with; private to reconstruct/.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

/// The smallest over the largest principal standard deviation of the points:
/// 0 on a plane or a line, about 0.3 for a blob or a closed surface.
inline double thickness_ratio(const OrientedPoints& points) {
  const Eigen::RowVector3d mean = points.points.colwise().mean();
  const Eigen::MatrixX3d centred = points.points.rowwise() - mean;
  const Eigen::Matrix3d covariance = centred.transpose() * centred;
  const Eigen::Vector3d variances = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
  return variances(2) > 0.0 ? std::sqrt(std::max(variances(0), 0.0) / variances(2)) : 0.0;
}

/// Throws core::InputError naming points.source when thickness_ratio(points)
/// is below `min_ratio` (default: exactly planar up to rounding), e.g. a
/// raster scan of a flat face.
inline void require_spanning_volume(const OrientedPoints& points, const std::string& method,
                                    double min_ratio = 1e-9) {
  const double ratio = thickness_ratio(points);
  if (ratio >= min_ratio) return;
  char text[96];
  std::snprintf(text, sizeof text, " (thickness ratio %.3g < %.3g)", ratio, min_ratio);
  throw core::InputError(points.source, "the " + std::to_string(points.size()) +
                                            " points lie (nearly) on a plane or a line" + text + ": " + method +
                                            " needs points that span a volume");
}

}  // namespace palpate::reconstruct
