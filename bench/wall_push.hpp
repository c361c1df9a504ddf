#pragma once
// The torques the simulation benches press the hand with: gravity
// compensation, the arm held at its start posture by a joint PD (so that the
// pushes' reactions do not move it), and 0.5 N pushes on chosen links.

#include <Eigen/Core>
#include <span>
#include <utility>
#include <vector>

#include "palpate/control/controller.hpp"
#include "palpate/control/dynamics.hpp"

namespace palpate::bench {

/// One pushed link: 0.5 N along a world direction at the link's origin.
struct Push {
  int link = 0;
  Eigen::Vector3d direction_world = Eigen::Vector3d::UnitX();
  /// Where on the link, link frame, m.
  Eigen::Vector3d point_link = Eigen::Vector3d::Zero();
};

/// Gravity compensation; the arm held at its start posture by a joint PD
/// (so that the pushes' reactions do not move it); 0.5 N pushes on the hand
/// through the hand's columns of Jᵀ only.
class WallPush final : public control::Controller {
 public:
  /// through_arm: the pushes act through every column of Jᵀ (as external
  /// forces would), so that the arm carries the walls' reactions instead of
  /// yielding to them.
  WallPush(std::vector<Push> pushes, const Eigen::VectorXd& q_hold, int arm_dofs, bool through_arm)
      : pushes_(std::move(pushes)), q_hold_(q_hold), arm_dofs_(arm_dofs), through_arm_(through_arm), J_(3, q_hold.size()) {}
  void compute(const control::Dynamics& dynamics, std::span<const core::Contact>, double,
               Eigen::Ref<Eigen::VectorXd> tau_N_m) override {
    dynamics.gravity_torques(tau_N_m);
    const int held_dofs = arm_dofs_ - 1;
    // Joints 1–6 only: the wrist joint carries the light hand, on which an
    // explicit PD this stiff is unstable at 1 kHz; the pushes' moments about
    // its axis (along the fingers) nearly cancel.
    tau_N_m.head(held_dofs) += 1000.0 * (q_hold_.head(held_dofs) - dynamics.q().head(held_dofs)) -
                               1.0 * dynamics.qdot().head(held_dofs);
    for (const Push& push : pushes_) {
      dynamics.point_jacobian(push.link, dynamics.link_pose(push.link) * push.point_link, J_);
      const int pushed_dofs = through_arm_ ? static_cast<int>(tau_N_m.size()) : static_cast<int>(tau_N_m.size()) - arm_dofs_;
      tau_N_m.tail(pushed_dofs).noalias() += J_.rightCols(pushed_dofs).transpose() * (0.5 * push.direction_world);
    }
  }

 private:
  std::vector<Push> pushes_;
  Eigen::VectorXd q_hold_;
  int arm_dofs_;
  bool through_arm_;
  Eigen::Matrix3Xd J_;
};

}  // namespace palpate::bench
