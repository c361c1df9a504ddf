#pragma once
// The robot every simulation bench runs: the LWR-like arm with the
// Allegro-like hand mounted on its flange (n = 23), loaded once.

#include <Eigen/Geometry>
#include <filesystem>

#include "palpate/sim/compose.hpp"
#include "palpate/sim/urdf_loader.hpp"

namespace palpate::bench {

inline const sim::RobotModel& arm_with_hand() {
  static const sim::RobotModel robot = [] {
    const std::filesystem::path robots = std::filesystem::path(PALPATE_DATA_DIR) / "robots";
    return sim::compose_robot(sim::load_urdf(robots / "lwr.urdf"), "lwr_link_7",
                              sim::load_urdf(robots / "allegro.urdf"), Eigen::Isometry3d::Identity());
  }();
  return robot;
}

}  // namespace palpate::bench
