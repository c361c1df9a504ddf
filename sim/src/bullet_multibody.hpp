#pragma once
// RobotModel → btMultiBody (fixed base), private to sim/. Bullet wants each
// body's frame at its centre of mass with principal inertia axes; palpate's
// link frames are URDF frames. Each link keeps T_link_body, the Bullet
// frame in the URDF frame, and everything leaving sim/ is in URDF frames.
//
// Bullet numbering: model link i is Bullet link i − 1 (the root is the base,
// −1); q[d] is Bullet DOF d (DOF offsets follow link order, as q does).

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "bullet_eigen.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

struct BulletMultibody {
  std::unique_ptr<btMultiBody> body;
  /// Per model link: the Bullet body frame (COM, principal axes) in the link frame.
  std::vector<Eigen::Isometry3d> T_link_body;
  /// Per DOF: the Bullet link it moves.
  std::vector<int> dof_bullet_link;
};

/// Builds the multibody with the root at T_world_base, at q = q0 (size n) and
/// q̇ = 0, with forward kinematics done. Linear and angular damping are 0
/// (Bullet's 0.04 defaults add drag); sleeping is off; links do not collide
/// with each other. No colliders: see bullet_colliders.hpp.
[[nodiscard]] BulletMultibody build_multibody(const RobotModel& model, const Eigen::Isometry3d& T_world_base,
                                              const Eigen::VectorXd& q0);

/// q = 0 clamped into each joint's limits, size n.
[[nodiscard]] Eigen::VectorXd clamped_zero_posture(const RobotModel& model);

}  // namespace palpate::sim
