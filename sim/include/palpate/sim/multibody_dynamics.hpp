#pragma once
// control::Dynamics from a Bullet multibody built for the purpose: the
// controller's own copy of the robot, set to the simulator's state each step,
// so control never depends on where the simulator is in its step.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "palpate/control/dynamics.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

class MultibodyDynamics final : public control::Dynamics {
 public:
  /// The robot's root link placed at T_world_base; gravity_world in m/s².
  /// Starts at q = 0 clamped into the joint limits, q̇ = 0.
  MultibodyDynamics(const RobotModel& model, const Eigen::Isometry3d& T_world_base,
                    const Eigen::Vector3d& gravity_world_m_s2);
  ~MultibodyDynamics() override;
  MultibodyDynamics(const MultibodyDynamics&) = delete;
  MultibodyDynamics& operator=(const MultibodyDynamics&) = delete;

  /// Sets q (rad) and q̇ (rad/s), both size n, and brings kinematics up to
  /// date; the articulated-body inertias that M⁻¹ products need are refreshed
  /// at the first such product after it. Allocates nothing.
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot);

  [[nodiscard]] int n() const override;
  [[nodiscard]] const Eigen::VectorXd& q() const override;
  [[nodiscard]] const Eigen::VectorXd& qdot() const override;
  [[nodiscard]] const Eigen::VectorXd& q_lower() const override;
  [[nodiscard]] const Eigen::VectorXd& q_upper() const override;
  [[nodiscard]] const Eigen::VectorXd& effort_limit() const override;
  [[nodiscard]] int num_links() const override;
  [[nodiscard]] const std::string& link_name(int link) const override;
  [[nodiscard]] std::optional<int> find_link(std::string_view name) const override;
  [[nodiscard]] Eigen::Isometry3d link_pose(int link) const override;
  void gravity_torques(Eigen::Ref<Eigen::VectorXd> tau_N_m) const override;
  void apply_inverse_mass(const Eigen::Ref<const Eigen::VectorXd>& f,
                          Eigen::Ref<Eigen::VectorXd> out) const override;
  void inverse_mass_matrix(Eigen::Ref<Eigen::MatrixXd> M_inv) const override;
  void mass_matrix(Eigen::Ref<Eigen::MatrixXd> M) const override;
  void point_jacobian(int link, const Eigen::Vector3d& p_world, Eigen::Ref<Eigen::Matrix3Xd> J) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace palpate::sim
