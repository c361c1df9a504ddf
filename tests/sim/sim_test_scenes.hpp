#pragma once
// Scenes for the skin and episode tests: the Allegro-like hand alone on a
// fixed base, palm down, its index fingertip just above a flat triangulated
// square, and a controller that presses the fingertip on it.

#include <Eigen/Geometry>
#include <cmath>
#include <span>

#include "palpate/control/controller.hpp"
#include "palpate/core/triangle_mesh.hpp"
#include "support/test_meshes.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/world.hpp"
#include "sim_test_robots.hpp"

namespace palpate::sim::test {

using testing::flat_square;

constexpr double kTipRadius_m = 0.012;

/// The hand palm down (palm +x → world −z, fingers along world +x), index
/// fingers bent so that the index tip is the lowest point of the hand.
struct PalmDownHand {
  RobotModel hand = load_urdf(robot_file("allegro.urdf"));
  Eigen::Isometry3d T_world_base = [] {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = Eigen::Vector3d(0, 0, -1);
    T.linear().col(1) = Eigen::Vector3d(0, 1, 0);
    T.linear().col(2) = Eigen::Vector3d(1, 0, 0);
    T.translation() = Eigen::Vector3d(0, 0, 0.3);
    return T;
  }();
  Eigen::VectorXd q0 = [this] {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(hand.num_dofs());
    q.segment<3>(1).setConstant(0.25);
    q[12] = hand.dof_joint(12).lower_rad;
    return q;
  }();
  int tip = *hand.find_link("index_tip");

  /// The index tip's centre at q0.
  [[nodiscard]] Eigen::Vector3d tip_centre() const {
    MultibodyDynamics dynamics(hand, T_world_base, Eigen::Vector3d(0, 0, -9.81));
    dynamics.set_state(q0, Eigen::VectorXd::Zero(hand.num_dofs()));
    return dynamics.link_pose(tip).translation();
  }

  /// The pose of a horizontal plane `gap_m` below the tip at q0 (its normal +z).
  [[nodiscard]] Eigen::Isometry3d plane_below_tip(double gap_m) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = tip_centre() - Eigen::Vector3d(0, 0, kTipRadius_m + gap_m);
    return T;
  }
};

/// τ = g(q) + J_tipᵀ (−n) f at the tip's lowest point, plus, when slide_m_s is
/// non-zero, a tangential (x) spring-damper dragging the tip along +x at that
/// speed from where it started. Gravity compensation alone when force_N = 0.
class PressController final : public control::Controller {
 public:
  PressController(int tip, double force_N, const Eigen::Vector3d& normal = Eigen::Vector3d::UnitZ(),
                  double slide_m_s = 0.0)
      : tip_(tip), force_N_(force_N), normal_(normal), slide_m_s_(slide_m_s) {}

  void compute(const control::Dynamics& dynamics, std::span<const core::Contact>, double t_s,
               Eigen::Ref<Eigen::VectorXd> tau_N_m) override {
    if (J_.cols() != dynamics.n()) J_.resize(3, dynamics.n());
    dynamics.gravity_torques(tau_N_m);
    const Eigen::Vector3d centre = dynamics.link_pose(tip_).translation();
    const Eigen::Vector3d point = centre - kTipRadius_m * normal_;
    dynamics.point_jacobian(tip_, point, J_);
    Eigen::Vector3d force = -normal_ * force_N_;
    if (slide_m_s_ != 0.0) {
      if (!start_) start_ = centre;
      const Eigen::Vector3d velocity = J_ * dynamics.qdot();
      force.x() += 300.0 * (start_->x() + slide_m_s_ * t_s - centre.x()) - 3.0 * velocity.x();
      force.y() += 300.0 * (start_->y() - centre.y()) - 3.0 * velocity.y();
    }
    tau_N_m.noalias() += J_.transpose() * force;
  }

 private:
  int tip_;
  double force_N_;
  Eigen::Vector3d normal_;
  double slide_m_s_;
  std::optional<Eigen::Vector3d> start_;
  Eigen::Matrix3Xd J_;
};

}  // namespace palpate::sim::test
