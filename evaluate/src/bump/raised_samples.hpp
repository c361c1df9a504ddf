#pragma once
// Stage 2 of bump localization: which samples rise above the supporting plane
// by more than the sensor noise explains. Internal to palpate_evaluate.

#include <Eigen/Core>
#include <vector>

namespace palpate::evaluate::bump_detail {

struct RiseTest {
  double min_rise_m = 0.0;     ///< a raised sample's own height exceeds this, m
  double per_noise = 0.0;      ///< its cell's mean height exceeds this many standard errors
  double noise_sigma_m = 0.0;  ///< one sample's noise along the normal, m, ≥ 0
  double cell_m = 0.0;         ///< side of the square in-plane cells, m, > 0
  /// Samples lower than −below_plane_m (the object's sides, other surfaces)
  /// are not on the plane's surface and stay out of the cell means, m.
  double below_plane_m = 0.0;
};

/// One flag per sample (uv[i] its in-plane coordinates, height_m[i] its signed
/// height above the plane): raised when height_m[i] > test.min_rise_m and the
/// mean height of the samples in its cell (those not below −below_plane_m)
/// exceeds test.per_noise · test.noise_sigma_m / √(their number).
[[nodiscard]] std::vector<char> find_raised(const std::vector<Eigen::Vector2d>& uv, const std::vector<double>& height_m,
                                            const RiseTest& test);

}  // namespace palpate::evaluate::bump_detail
