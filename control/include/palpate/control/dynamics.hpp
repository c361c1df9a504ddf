#pragma once
// What a controller may ask of the robot's rigid-body dynamics, at the state
// last given to the implementation (sim::MultibodyDynamics implements it from a
// Bullet multibody; control/ never sees Bullet).
//
// Conventions shared by every method:
// - n joint coordinates q (rad), ordered as the model's degrees of freedom;
//   the base is fixed, so there are no base coordinates.
// - Links are numbered 0 … num_links()−1 in the model's order, 0 being the
//   root (the fixed base); a link's frame is its URDF frame, not its centre of mass.
// - Every vector and matrix is in the world frame unless its name says otherwise.
// - Outputs are written into caller-owned Eigen objects of the right size
//   (std::invalid_argument otherwise), so a 1 kHz loop allocates nothing.
// - Queries are const but may use scratch space inside the implementation:
//   one instance must not be used from two threads at once.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>

namespace palpate::control {

class Dynamics {
 public:
  virtual ~Dynamics() = default;

  /// n, the number of joint coordinates.
  [[nodiscard]] virtual int n() const = 0;
  /// Joint positions (rad) and velocities (rad/s), size n.
  [[nodiscard]] virtual const Eigen::VectorXd& q() const = 0;
  [[nodiscard]] virtual const Eigen::VectorXd& qdot() const = 0;
  /// Joint position limits, rad, size n; lower < upper.
  [[nodiscard]] virtual const Eigen::VectorXd& q_lower() const = 0;
  [[nodiscard]] virtual const Eigen::VectorXd& q_upper() const = 0;
  /// Actuator torque limits |τ_j| ≤ effort_j, N·m, size n; each > 0.
  [[nodiscard]] virtual const Eigen::VectorXd& effort_limit() const = 0;

  /// Number of links, the root included.
  [[nodiscard]] virtual int num_links() const = 0;
  [[nodiscard]] virtual const std::string& link_name(int link) const = 0;
  /// The index of the link called `name`, if there is one.
  [[nodiscard]] virtual std::optional<int> find_link(std::string_view name) const = 0;

  /// T_world_link of `link` at q.
  [[nodiscard]] virtual Eigen::Isometry3d link_pose(int link) const = 0;

  /// g(q), size n, N·m: the joint torques that hold the robot still against
  /// gravity (τ = g(q) at q̇ = 0 gives q̈ = 0): g = −Σᵢ mᵢ J_com,iᵀ g_world.
  virtual void gravity_torques(Eigen::Ref<Eigen::VectorXd> tau_N_m) const = 0;

  /// out = M(q)⁻¹ · f; f and out of size n (out must not alias f). Only the
  /// mass matrix: no gravity, Coriolis, damping or contact terms.
  virtual void apply_inverse_mass(const Eigen::Ref<const Eigen::VectorXd>& f,
                                  Eigen::Ref<Eigen::VectorXd> out) const = 0;

  /// M(q)⁻¹, n × n, symmetric positive definite (n products of apply_inverse_mass).
  virtual void inverse_mass_matrix(Eigen::Ref<Eigen::MatrixXd> M_inv) const = 0;

  /// M(q), n × n, symmetric positive definite (kg·m² for revolute joints). A
  /// controller that needs many M⁻¹ products, or blocks of M, factors this
  /// once per step.
  virtual void mass_matrix(Eigen::Ref<Eigen::MatrixXd> M) const = 0;

  /// J, 3 × n: the world-frame velocity of the point of `link` that is at
  /// p_world now is J · q̇ (m/s). The point need not lie on the link's shapes.
  /// The root link gives J = 0. J may be a 3-row block of a larger matrix
  /// (`J_stack.middleRows<3>(3 * i)`).
  virtual void point_jacobian(int link, const Eigen::Vector3d& p_world,
                              Eigen::Ref<Eigen::Matrix3Xd> J) const = 0;
};

}  // namespace palpate::control
