#pragma once
// The Bullet world in which a robot moves: btMultiBodyDynamicsWorld, PGS
// multibody solver, fixed time step, static colliders. One step is
//   actuate (clamp τ to the effort limits, add joint damping and friction)
//   → integrate (one Bullet step) → read back q, q̇.
// Sensing (tactile skin), objects from meshes and the episode loop are built
// on top of it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

struct WorldOptions {
  /// Integration step, s; > 0. Each step() is exactly one Bullet step.
  double time_step_s = 1e-3;
  /// Gravity in the world frame, m/s².
  Eigen::Vector3d gravity_m_s2{0.0, 0.0, -9.81};
  /// PGS iterations of the multibody constraint solver; > 0.
  int solver_iterations = 10;
  /// Contact error reduction (Bullet's erp2), in (0, 1]: the fraction of a
  /// penetration removed per step.
  double contact_erp = 0.2;
  /// Coulomb friction coefficient of robot links and static colliders (their
  /// product applies to a contact); ≥ 0.
  double friction_coefficient = 1.0;
  /// Collision margin of boxes, cylinders and meshes, m; > 0. Bullet's 0.04 m
  /// default is wider than a phalanx. Boxes and cylinders keep their outer
  /// size; a mesh's convex hull grows by the margin.
  double collision_margin_m = 1e-3;
  /// Contact points farther apart than this are not processed, m; > 0
  /// (Bullet's default of infinity made steps 2.5–3× slower; 0 chattered).
  double contact_processing_threshold_m = 1e-4;

  /// Throws core::InputError naming the bad field.
  void validate() const;
};

class World {
 public:
  /// The robot's root link is fixed at T_world_base; it starts at q = 0
  /// clamped into the joint limits, q̇ = 0. Links of the robot do not collide
  /// with each other. Joint limits are Bullet joint-limit constraints.
  World(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, const WorldOptions& options);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds a static box (full edge lengths size_m, metres) at T_world_box.
  void add_static_box(const Eigen::Isometry3d& T_world_box, const Eigen::Vector3d& size_m);

  /// Teleports the robot to q (rad), q̇ (rad/s), size n each.
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot);

  /// Advances one time step with joint torques tau (size n, N·m), which are
  /// clamped to ±effort. Joint damping is applied implicitly (backward Euler:
  /// explicit damping of the light Allegro phalanges is at the stability
  /// limit at 1 kHz); Coulomb joint friction is a velocity motor bounded by
  /// the friction torque. Velocity limits are model data, not enforced here.
  /// Throws std::runtime_error if the state stops being finite. Allocates nothing.
  void step(const Eigen::Ref<const Eigen::VectorXd>& tau_N_m);

  [[nodiscard]] int n() const;
  [[nodiscard]] const Eigen::VectorXd& q() const;
  [[nodiscard]] const Eigen::VectorXd& qdot() const;
  /// Simulated time, s: the number of steps taken times time_step_s.
  [[nodiscard]] double time_s() const;
  /// The torques applied in the last step after clamping (without damping
  /// and friction), N·m, size n.
  [[nodiscard]] const Eigen::VectorXd& applied_torques() const;

  /// Per link (size num_links), the sum of the normal forces of its contact
  /// points in the step just taken, N (impulse / time step).
  void contact_normal_forces(Eigen::Ref<Eigen::VectorXd> force_N) const;

  [[nodiscard]] const WorldOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace palpate::sim
