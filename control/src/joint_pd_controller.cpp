#include "palpate/control/joint_pd_controller.hpp"

#include <stdexcept>
#include <utility>

#include "palpate/core/option_check.hpp"

namespace palpate::control {

void JointPdOptions::validate() const {
  core::require_non_negative(p_gain, "JointPdOptions::p_gain");
  core::require_non_negative(d_gain, "JointPdOptions::d_gain");
}

JointPdController::JointPdController(const JointPdOptions& options, const HandArmLayout& layout, ArmTask arm_task)
    : options_(options), layout_(layout), arm_task_(std::move(arm_task)), implicit_(layout.n) {
  options_.validate();
  layout_.check();
  const int n = layout.n;
  g_.setZero(n);
  tau_task_.setZero(n);
  rhs_.setZero(n);
  y_.setZero(n);
  M_.setZero(n, n);
  B_.setZero(n, n);
}

void JointPdController::compute(const Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
                                Eigen::Ref<Eigen::VectorXd> tau_N_m) {
  const int n = layout_.n, b = layout_.first_hand_dof, m = layout_.num_hand_dofs();
  if (dynamics.n() != n || tau_N_m.size() != n) throw std::invalid_argument("JointPdController: n mismatch");
  dynamics.gravity_torques(g_);
  dynamics.mass_matrix(M_);
  arm_task_.compute(dynamics, contacts, t_s, tau_task_, B_);

  // y = τ − g solves (I + dt B M⁻¹) y = x − B q̇ over all joints, B being the
  // arm task's damping and D on the hand's joints: the damping of each acts
  // on the velocity the other's torque produces too.
  B_.block(b, b, m, m).diagonal().array() += options_.d_gain;
  rhs_ = tau_task_;
  rhs_.segment(b, m) += options_.p_gain * (arm_task_.rest_posture().segment(b, m) - dynamics.q().segment(b, m));
  rhs_.noalias() -= B_ * dynamics.qdot();
  implicit_.solve(M_, B_, rhs_, layout_.time_step_s, y_);

  tau_N_m = g_ + y_;
  tau_N_m = tau_N_m.cwiseMax(-dynamics.effort_limit()).cwiseMin(dynamics.effort_limit());
}

}  // namespace palpate::control
