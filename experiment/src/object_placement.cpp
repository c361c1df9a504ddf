#include "palpate/experiment/object_placement.hpp"

#include <random>

#include "palpate/core/option_check.hpp"

namespace palpate::experiment {

void PlacementNoise::validate() const {
  core::require_non_negative(xy_m, "PlacementNoise::xy_m");
  core::require_non_negative(yaw_rad, "PlacementNoise::yaw_rad");
}

Eigen::Isometry3d draw_object_pose(const Eigen::Isometry3d& T_world_object, const PlacementNoise& noise,
                                   std::uint64_t seed) {
  if (noise.xy_m == 0.0 && noise.yaw_rad == 0.0) return T_world_object;
  // A stream apart from the tactile skin's, which seeds std::mt19937_64 with `seed` itself.
  constexpr std::uint32_t kPlacementStream = 0x0b1ec7;
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), kPlacementStream};
  std::mt19937_64 generator(sequence);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dx = noise.xy_m * unit(generator);
  const double dy = noise.xy_m * unit(generator);
  const double dyaw = noise.yaw_rad * unit(generator);
  Eigen::Isometry3d placed = T_world_object;
  placed.linear() = Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T_world_object.linear();
  placed.translation() += Eigen::Vector3d(dx, dy, 0.0);
  return placed;
}

}  // namespace palpate::experiment
