#pragma once
// Scene YAML for the tests that run experiment::explore or `palpate explore`: the
// shipped LWR-like arm with the Allegro-like hand on its flange.

#include <string>

namespace palpate::testing {

/// The scene's `robot:` line, the arm's base at `base_xyz` ("[x, y, z]", m).
inline std::string arm_hand_robot_yaml(const std::string& base_xyz) {
  const std::string robots = std::string(PALPATE_DATA_DIR) + "/robots/";
  return "robot: {arm: " + robots + "lwr.urdf, hand: " + robots +
         "allegro.urdf, mount_link: lwr_link_7, base: {xyz: " + base_xyz + "}}\n";
}

}  // namespace palpate::testing
