#pragma once
// Where a run puts its object. Repeated trials (the thesis runs each Exp 1
// exploration 10 times) differ in how the object was set down: each run
// draws its placement from the scene's pose and a seeded noise.

#include <Eigen/Geometry>
#include <cstdint>

namespace palpate::experiment {

/// Standard deviations of a run's placement of the object; 0 places it
/// exactly at the scene's pose.
struct PlacementNoise {
  /// Of the shift along world x and along world y, m (≥ 0).
  double xy_m = 0.0;
  /// Of the turn about the world z axis through the object's origin, rad (≥ 0).
  double yaw_rad = 0.0;

  /// Throws core::OptionError naming the first field that is not finite and ≥ 0.
  void validate() const;
};

/// T_world_object shifted by (dx, dy, 0) and turned by dψ about world z at
/// its origin, with dx, dy ~ N(0, xy_m²) and dψ ~ N(0, yaw_rad²) drawn from a
/// generator of its own seeded by `seed` (the sensor noise's sequence is not
/// shifted by it). Deterministic: the same arguments give the same pose.
[[nodiscard]] Eigen::Isometry3d draw_object_pose(const Eigen::Isometry3d& T_world_object, const PlacementNoise& noise,
                                                 std::uint64_t seed);

}  // namespace palpate::experiment
