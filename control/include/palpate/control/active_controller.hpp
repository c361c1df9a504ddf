#pragma once
// The thesis' contact-maximizing controller (docs/ARCHITECTURE.md, "Control"):
//   τ = g(q) + τ_c + N_Cᵀ (τ_a + τ_t + τ_p)
// - τ_c = Σᵢ Jᵢᵀ (−nᵢ) f_d: open-loop Jacobian-transpose force f_d at every contact;
// - τ_a = Σⱼ Jⱼᵀ K_v (v_j − Jⱼ q̇): every free tactile link's desired contact
//   point servoed to the approach velocity of the thesis' eq. 4.4.1 (while at least
//   one contact exists; before the first one the posture term holds the hand);
// - τ_t: the arm task (palm impedance along the references), τ_p: weak joint
//   posture terms toward the rest posture, with joint-limit avoidance;
// - N_Cᵀ: the dynamically consistent null space of the contact normal rows
//   (and, as an option, the tangential rows), so that what explores cannot
//   change the contact forces.
// The velocity feedback of τ_a and τ_p is integrated implicitly over the
// control period (explicit damping on the light phalanges is at
// the stability limit at 1 kHz, and so is the arm task's on the wrist's
// last joint): with x₀ − B q̇ the torques τ_a + τ_t + τ_p split into their
// velocity-free part and their damping matrix B, the projected torque y
// solves (I + dt N_Cᵀ B M⁻¹) y = N_Cᵀ (x₀ − B q̇), i.e. the damping acts on the
// velocity the torque itself produces by the end of the step (implicit_damping.hpp).
// y stays in the range of N_Cᵀ, so the contact rows still see no
// acceleration from it.
//
// With arm_held, the arm is position-controlled by its own task (Exp 2): the
// projection acts on the hand's joints alone, with the hand block of M, and
// the arm gets g + τ_t + its posture term unprojected (its damping still
// integrated implicitly with the whole M).

#include <Eigen/Core>
#include <vector>

#include "palpate/control/arm_task.hpp"
#include "palpate/control/contact_null_space.hpp"
#include "palpate/control/controller.hpp"
#include "palpate/control/hand_arm_layout.hpp"
#include "palpate/control/implicit_damping.hpp"

namespace palpate::control {

struct ActiveControllerOptions {
  /// f_d, the desired normal force per contact, N; > 0.
  double contact_force_N = 0.5;
  /// λ of eq. 4.4.1, m/s; > 0.
  double approach_speed_m_s = 0.06;
  /// K_v, N·s/m; > 0. K_v·λ is the push a free link feels (0.9 N): too weak
  /// a push leaves links short of the wall (docs/NOTES.md).
  double approach_gain_N_s_m = 15.0;
  /// Where along a face the desired contact point sits, 0 (centre) … 1 (distal end).
  double distal_fraction = 0.7;
  /// The hand's posture term, N·m/rad and N·m·s/rad; ≥ 0. Weak, so that it
  /// does not pull curled fingers back against the approach.
  double posture_stiffness_N_m_rad = 0.005;
  double posture_damping_N_m_s_rad = 0.005;
  /// The posture stiffness while nothing is touched (N·m/rad, ≥ 0): the hand
  /// returns to its rest posture, slightly bent, ready for the next contact
  /// (with the weak term alone, fingers that lost contact stayed curled).
  double free_posture_stiffness_N_m_rad = 0.05;
  /// Joint-limit avoidance: within this margin of a limit (rad, ≥ 0) a
  /// spring of this stiffness (N·m/rad, ≥ 0) pushes the joint back. A joint
  /// on its limit takes load the null space cannot see, which shows as
  /// contact forces above f_d (docs/NOTES.md).
  double limit_margin_rad = 0.3;
  double limit_stiffness_N_m_rad = 1.0;
  /// Damping of a hand joint inside its limit margin that no contact row moves
  /// while some contact exists, N·m·s/rad (≥ 0): the spring drives it out at most
  /// at stiffness · depth / this, so a joint that a contact held deep in its margin
  /// does not fling its link back at the surface when the contact goes (docs/NOTES.md).
  double limit_damping_N_m_s_rad = 1.0;
  /// The speed above which a hand joint in its limit margin moving away from
  /// the limit is damped (with limit_damping_N_m_s_rad, toward this speed),
  /// rad/s, > 0: in every contact state, so that a finger freed from its
  /// limits is not flung by the spring (docs/NOTES.md).
  double limit_release_speed_rad_s = 0.5;
  /// The margin at lower limits, rad (≥ 0): for the flexion joints, the
  /// extension limit, which a distal phalanx lying flat on a wall needs to
  /// approach.
  double lower_limit_margin_rad = 0.3;
  /// Also project out the tangential rows of each contact (sliding no longer free).
  bool tangential_rows = false;
  /// ε of the damped inverse, relative to the mean diagonal of J_C M⁻¹ J_Cᵀ; ≥ 0.
  double damping = 0.0;
  /// The arm is held by its task (position control) and left out of the projection.
  bool arm_held = false;

  /// Throws core::OptionError naming the bad field.
  void validate() const;
};

class ActiveController final : public Controller {
 public:
  ActiveController(const ActiveControllerOptions& options, const HandArmLayout& layout, ArmTask arm_task);

  void compute(const Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
               Eigen::Ref<Eigen::VectorXd> tau_N_m) override;
  [[nodiscard]] int reference_index() const override { return arm_task_.reference_index(); }
  [[nodiscard]] std::span<const ArmEvent> arm_events() const override { return arm_task_.events(); }

  [[nodiscard]] const ActiveControllerOptions& options() const { return options_; }
  [[nodiscard]] const ArmTask& arm_task() const { return arm_task_; }

 private:
  // The stages of compute(), in order.
  /// The contact rows J_C (and the null space they leave) and the contact
  /// forces' Jᵀ f_d; returns the number of rows.
  int constrain_contacts(const Dynamics& dynamics, std::span<const core::Contact> contacts);
  /// Each free tactile link's approach toward the surface (eq. 4.4.1) into x_ and B_.
  void approach_free_links(const Dynamics& dynamics, std::span<const core::Contact> contacts);
  /// The hand's posture and joint-limit avoidance into x_ and B_ (`free`: no
  /// contact yet), given the first `rows` rows of J_rows_.
  void hold_posture(const Dynamics& dynamics, bool free, int rows);
  /// The task torques projected into the contacts' null space and integrated
  /// implicitly with their damping, plus gravity and the contact forces.
  void project_and_integrate(const Dynamics& dynamics, int rows, Eigen::Ref<Eigen::VectorXd> tau_N_m);
  /// y_ from x_ and B_ (with the arm task's), projected and integrated implicitly.
  void integrate(const Dynamics& dynamics, int rows);
  /// Adds the release damping (ActiveControllerOptions::limit_release_speed_rad_s)
  /// of every joint y_ would carry out of its margin too fast; whether it added any.
  bool damp_release(const Dynamics& dynamics);
  /// Zeroes the share of y_ that drives a hand joint further onto the limit
  /// it is on, where no contact row moves the joint.
  void unload_joints_on_limits(const Dynamics& dynamics, int rows);
  /// Scales each finger's share of y_ by one factor so that tau_base + y_
  /// stays within the effort limits on every joint of the finger
  /// (HandArmLayout::finger).
  void scale_fingers_to_effort(const Eigen::VectorXd& effort, const Eigen::Ref<const Eigen::VectorXd>& tau_base);
  /// Whether joint d moves one of the first `rows` contact rows.
  [[nodiscard]] bool moved_by_contact(int d, int rows) const;

  ActiveControllerOptions options_;
  HandArmLayout layout_;
  ArmTask arm_task_;
  /// First joint and number of joints of the projection.
  int block_start_;
  int block_size_;
  /// Rows of J_C at most: one per tactile link, three with tangential rows.
  int max_rows_;
  ContactNullSpace null_space_;
  ImplicitDamping implicit_;

  // Workspaces (sized once).
  Eigen::VectorXd g_, tau_c_, tau_task_, x_, x_full_, r_, y_, qddot_;
  /// J_rows_ and V_ (max_rows × n): the contact rows and Λ J_C M⁻¹, zero
  /// outside the projection's columns.
  Eigen::MatrixXd M_, J_rows_, V_, B_, B_arm_, B_full_;
  Eigen::Matrix3Xd J_point_;
  /// The projection's joints that move the link being approached.
  std::vector<int> moving_;
  std::vector<char> in_contact_;
  /// Per joint of the projection: +1 inside the lower limit's margin, −1
  /// inside the upper's, 0 outside both; whether the limit damping holds it.
  std::vector<int> margin_side_;
  /// The joints (indices into q) of each finger of HandArmLayout::finger.
  std::vector<std::vector<int>> fingers_;
  std::vector<char> limit_damped_;
};

}  // namespace palpate::control
