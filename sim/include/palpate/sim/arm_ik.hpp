#pragma once
// Inverse kinematics of the arm: the joint angles that put a link (the palm)
// at a given frame, found from a seed posture so that the solution stays on
// the seed's branch (elbow, wrist).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

/// Arm joint angles (joints [0, num_arm_dofs) of q_seed changed, within their
/// limits) that put `link` at T_world_target, by damped least squares from
/// q_seed. Returns q; the residual is reported through the pointers if given.
[[nodiscard]] Eigen::VectorXd solve_arm_ik(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, int link,
                                           const Eigen::Isometry3d& T_world_target, const Eigen::VectorXd& q_seed,
                                           int num_arm_dofs, double* position_error_m = nullptr,
                                           double* orientation_error_rad = nullptr);

}  // namespace palpate::sim
