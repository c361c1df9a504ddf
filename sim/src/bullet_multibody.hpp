#pragma once
// RobotModel → btMultiBody (fixed base), private to sim/. Bullet wants each
// body's frame at its centre of mass with principal inertia axes; palpate's
// link frames are URDF frames. Each link keeps T_link_body, the Bullet
// frame in the URDF frame, and everything leaving sim/ is in URDF frames.
//
// Links attached by fixed joints (the fingertips, the palm, the hand's root)
// are folded into the body of the link they hang from: one rigid body with
// their summed mass properties, since every pass of Bullet's multibody
// algorithms (and one per contact row) visits every Bullet link.
//
// Bullet numbering: the root and the links folded into it are the base (−1);
// every other body is a revolute link, numbered in model order; q[d] is
// Bullet DOF d (DOF offsets follow link order, as q does).

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "bullet_eigen.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

struct BulletMultibody {
  std::unique_ptr<btMultiBody> body;
  /// Per model link: the Bullet link of the body that carries it (−1: the base).
  std::vector<int> bullet_link;
  /// Per model link: the frame of the body that carries it (COM, principal
  /// axes) in the link frame.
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
