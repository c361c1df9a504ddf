#pragma once
// Stage 1 of bump localization: the dominant plane of a tactile cloud.
// Internal to palpate_evaluate.

#include <Eigen/Core>
#include <optional>
#include <vector>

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

/// RANSAC (PCL) on the finite positions of `cloud` (at least 3) with the
/// band min_band_m, then least squares on the inliers, re-selected against
/// each refit. Between refits the noise scale of the inliers' residuals sets
/// the band to max(min_band_m, band_per_noise · scale), until the band
/// settles. The normal is oriented along the inliers' mean sensed normal, or
/// +z when the cloud has no normals. Returns nothing for samples along a line
/// (their spread across it below min_band_m) or when RANSAC finds no plane.
[[nodiscard]] std::optional<PlaneFrame> fit_supporting_plane(const core::TactileCloud& cloud, double min_band_m,
                                                             double band_per_noise, int max_iterations);

/// 1.4826 × the median absolute deviation of `values` from their median: the
/// standard deviation for Gaussian values, unmoved by up to half of them
/// being outliers. Zero for no values.
[[nodiscard]] double robust_scale(std::vector<double> values);

}  // namespace palpate::evaluate::bump_detail
