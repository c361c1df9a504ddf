#pragma once
// Stage 1 of bump localization: the dominant plane of a tactile cloud.
// Internal to palpate_evaluate.

#include <Eigen/Core>
#include <optional>

#include "palpate/core/tactile_cloud.hpp"
#include "palpate/evaluate/bump.hpp"

namespace palpate::evaluate::bump_detail {

/// The plane with an orthonormal frame in it, to express samples as in-plane
/// coordinates (u, v) and a signed height above the plane.
struct PlaneFrame {
  SupportingPlane plane;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();   ///< on the plane: the inliers' projected centroid, m
  Eigen::Vector3d u_axis = Eigen::Vector3d::UnitX();  ///< unit, in the plane
  Eigen::Vector3d v_axis = Eigen::Vector3d::UnitY();  ///< unit, normal × u_axis

  /// Signed distance along plane.normal, m (positive = out of the object).
  [[nodiscard]] double height(const Eigen::Vector3d& p_world) const {
    return plane.normal.dot(p_world) + plane.offset_m;
  }
  [[nodiscard]] Eigen::Vector2d in_plane(const Eigen::Vector3d& p_world) const {
    const Eigen::Vector3d d = p_world - origin;
    return {u_axis.dot(d), v_axis.dot(d)};
  }
  [[nodiscard]] Eigen::Vector3d on_plane(const Eigen::Vector2d& uv) const {
    return origin + uv.x() * u_axis + uv.y() * v_axis;
  }
};

/// RANSAC (PCL) on the finite positions of `cloud` (at least 3), then least
/// squares on the inliers, twice (refit, re-select inliers, refit). The normal
/// is oriented along the inliers' mean sensed normal, or +z when the cloud has
/// no normals. Returns nothing for samples along a line (their spread across
/// it below the inlier band) or when RANSAC finds no plane.
[[nodiscard]] std::optional<PlaneFrame> fit_supporting_plane(const core::TactileCloud& cloud,
                                                             double distance_threshold_m, int max_iterations);

}  // namespace palpate::evaluate::bump_detail
