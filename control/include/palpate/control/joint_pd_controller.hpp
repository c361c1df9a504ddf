#pragma once
// The compliant baselines of the thesis' Exp 2 (Table 4.2): joint PD on every
// hand joint toward the rest posture,
//   τ_hand = g_hand + P (q_rest − q) − D q̇⁺,
// with the same arm task (and gravity compensation) as the active run. The
// damping acts on q̇⁺ = q̇ + dt M⁻¹ (τ − g), the velocity at the end of the
// control period (implicit, as in the active controller: explicit D = 0.01
// on the light phalanges is at the stability limit at 1 kHz), so that
// (I + dt B M⁻¹)(τ − g) = P (q_rest − q) − B q̇ on the hand, B = D I there.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "palpate/control/arm_task.hpp"
#include "palpate/control/controller.hpp"
#include "palpate/control/hand_arm_layout.hpp"
#include "palpate/control/implicit_damping.hpp"

namespace palpate::control {

struct JointPdOptions {
  /// P, N·m/rad, and D, N·m·s/rad, on every hand joint; ≥ 0.
  double p_gain = 0.05;
  double d_gain = 0.01;

  /// Table 4.2: low compliance P = 0.05, D = 0.01.
  [[nodiscard]] static JointPdOptions low_compliance() { return {0.05, 0.01}; }
  /// Table 4.2: high compliance P = 0.005, D = 0.01.
  [[nodiscard]] static JointPdOptions high_compliance() { return {0.005, 0.01}; }

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

class JointPdController final : public Controller {
 public:
  JointPdController(const JointPdOptions& options, const HandArmLayout& layout, ArmTask arm_task);

  void compute(const Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
               Eigen::Ref<Eigen::VectorXd> tau_N_m) override;
  [[nodiscard]] int reference_index() const override { return arm_task_.reference_index(); }
  [[nodiscard]] std::span<const ArmEvent> arm_events() const override { return arm_task_.events(); }
  [[nodiscard]] const JointPdOptions& options() const { return options_; }

 private:
  JointPdOptions options_;
  HandArmLayout layout_;
  ArmTask arm_task_;
  ImplicitDamping implicit_;
  Eigen::VectorXd g_, tau_task_, rhs_, y_;
  Eigen::MatrixXd M_, B_;
};

}  // namespace palpate::control
