#pragma once
// The shipped robot models and small inline URDFs for the sim/ tests.

#include <filesystem>
#include <fstream>
#include <string>

#include "palpate/sim/compose.hpp"
#include "palpate/sim/urdf_loader.hpp"

namespace palpate::sim::test {

inline std::filesystem::path robot_file(const std::string& name) {
  return std::filesystem::path(PALPATE_DATA_DIR) / "robots" / name;
}

/// The LWR-like arm with the Allegro-like hand on its flange (23 DOF).
inline RobotModel arm_with_hand(const std::string& hand_file = "allegro.urdf") {
  return compose_robot(load_urdf(robot_file("lwr.urdf")), "lwr_link_7", load_urdf(robot_file(hand_file)),
                       Eigen::Isometry3d::Identity());
}

/// A one-link pendulum about the joint's y axis: the link's COM and inertia
/// frame are offset and rotated from the link frame.
inline std::string pendulum_urdf(const std::string& dynamics = "<dynamics damping=\"0\" friction=\"0\"/>") {
  return R"(<?xml version="1.0"?>
<robot name="pendulum">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0.02 -0.2" rpy="0.3 -0.4 0.5"/>
      <mass value="0.7"/>
      <inertia ixx="0.004" ixy="0.0005" ixz="-0.0003" iyy="0.003" iyz="0.0002" izz="0.002"/>
    </inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 1" rpy="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/>
    )" + dynamics + R"(
  </joint>
</robot>
)";
}

/// Writes `text` to `dir / name` and returns the path.
inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& text) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace palpate::sim::test
