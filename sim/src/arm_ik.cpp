#include "palpate/sim/arm_ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>

#include "palpate/control/arm_task.hpp"
#include "palpate/sim/multibody_dynamics.hpp"

namespace palpate::sim {
namespace {

/// Within this of the target, the solution is taken (m, rad).
constexpr double kIkPositionTolerance_m = 1e-4;
constexpr double kIkOrientationTolerance_rad = 1e-3;

}  // namespace

Eigen::VectorXd solve_arm_ik(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, int link,
                             const Eigen::Isometry3d& T_world_target, const Eigen::VectorXd& q_seed, int num_arm_dofs,
                             double* position_error_m, double* orientation_error_rad) {
  constexpr int kIterations = 500;
  constexpr double kDamping = 0.02, kMaxStep_rad = 0.1, kSeedPull = 0.1;
  // Metres and radians weighted alike: 1 rad ~ 0.1 m at the hand.
  constexpr double kRotationWeight = 0.1;
  MultibodyDynamics dynamics(robot, T_world_base, Eigen::Vector3d::Zero());
  const int n = robot.num_dofs();
  Eigen::VectorXd q = q_seed;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::Matrix3Xd J_v(3, n), J_w(3, n), J_p(3, n), J_d(3, n);
  Eigen::MatrixXd J(6, num_arm_dofs);
  Eigen::Matrix<double, 6, 1> error;
  for (int iteration = 0; iteration <= kIterations; ++iteration) {
    dynamics.set_state(q, zero);
    const Eigen::Isometry3d T = dynamics.link_pose(link);
    error.head<3>() = T_world_target.translation() - T.translation();
    error.tail<3>() = kRotationWeight * control::rotation_error(T_world_target.linear(), T.linear());
    if (error.head<3>().norm() < kIkPositionTolerance_m &&
        error.tail<3>().norm() < kRotationWeight * kIkOrientationTolerance_rad)
      break;
    if (iteration == kIterations) break;
    dynamics.point_jacobian(link, T.translation(), J_v);
    control::angular_jacobian(dynamics, link, J_w, J_p, J_d);
    J.topRows<3>() = J_v.leftCols(num_arm_dofs);
    J.bottomRows<3>() = kRotationWeight * J_w.leftCols(num_arm_dofs);
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    // The task step, plus (in the first half) a pull toward the seed in the
    // task's null space, so that the solution stays on the seed's branch
    // (elbow, wrist); the damped inverse lets some of the pull leak into the
    // task, so the second half converges without it.
    const Eigen::MatrixXd J_pinv = J.transpose() * JJt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
    Eigen::VectorXd step = J_pinv * error;
    if (iteration < kIterations / 2)
      step += kSeedPull * (Eigen::MatrixXd::Identity(num_arm_dofs, num_arm_dofs) - J_pinv * J) *
              (q_seed.head(num_arm_dofs) - q.head(num_arm_dofs));
    if (const double largest = step.cwiseAbs().maxCoeff(); largest > kMaxStep_rad) step *= kMaxStep_rad / largest;
    for (int d = 0; d < num_arm_dofs; ++d)
      q[d] = std::clamp(q[d] + step[d], robot.dof_joint(d).lower_rad, robot.dof_joint(d).upper_rad);
  }
  dynamics.set_state(q, zero);
  const Eigen::Isometry3d T = dynamics.link_pose(link);
  if (position_error_m) *position_error_m = (T_world_target.translation() - T.translation()).norm();
  if (orientation_error_rad)
    *orientation_error_rad = control::rotation_error(T_world_target.linear(), T.linear()).norm();
  return q;
}

}  // namespace palpate::sim
