#pragma once
// The robot as the controllers and recorders see it: which joints are the
// arm's and which the hand's (the hand being the subtree of the palm), and
// the primitives of the hand's links.

#include <Eigen/Core>
#include <vector>

#include "palpate/control/hand_arm_layout.hpp"
#include "palpate/geometry/primitive_shape.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

/// The link whose frame the arm task moves along the references.
inline constexpr const char* kPalmLink = "palm";

/// The controllers' view of `robot`: arm joints before the hand's (the hand
/// being the subtree of kPalmLink), the tactile links' first primitive
/// collision shapes, the rest posture. Throws core::InputError (naming
/// robot.source) when there is no palm link or the arm's joints do not all
/// come first.
[[nodiscard]] control::HandArmLayout hand_arm_layout(const RobotModel& robot, const Eigen::VectorXd& rest_posture,
                                                     double time_step_s);

/// Every primitive collision shape of the palm and the links that hang from
/// it (what the occupancy recorder sweeps as free space); empty without a palm.
[[nodiscard]] std::vector<geometry::LinkPrimitive> hand_primitives(const RobotModel& robot);

}  // namespace palpate::sim
