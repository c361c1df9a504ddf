#pragma once
// A scene's robot is one multibody: the hand mounted on the arm's flange.

#include <Eigen/Geometry>
#include <string_view>

#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

/// The robot made of `arm` with `hand`'s root link fixed to the arm link
/// `mount_link` (e.g. the flange) at T_mount_hand (the hand root's frame in
/// the mount link's frame). The new fixed joint is called
/// "<mount_link>_to_<hand root>". Links are the arm's followed by the hand's,
/// so q = [q_arm; q_hand]; tactile flags are kept from each model.
/// Throws core::InputError when `mount_link` is not a link of the arm or a
/// link or joint name occurs in both models.
[[nodiscard]] RobotModel compose_robot(const RobotModel& arm, std::string_view mount_link,
                                       const RobotModel& hand, const Eigen::Isometry3d& T_mount_hand);

}  // namespace palpate::sim
