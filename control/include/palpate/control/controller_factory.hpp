#pragma once
// Controllers by name, as scenes and the command line choose them:
//   active           the contact-maximizing null-space controller
//   low-compliance   joint PD on the hand, Table 4.2's P = 0.05, D = 0.01
//   high-compliance  joint PD on the hand, Table 4.2's P = 0.005, D = 0.01
// each with the same arm task along the scene's reference frames.
//
// Parameters (a scene's `controller.parameters`, scalars; booleans 0 or 1):
//   arm task (all controllers): arm_stiffness_N_m, arm_damping_N_s_m,
//     arm_rotational_stiffness_N_m_rad, arm_rotational_damping_N_m_s_rad,
//     arm_speed_m_s, arm_angular_speed_rad_s, reference_tolerance_m,
//     reference_tolerance_rad, reference_timeout_s,
//     arm_posture_stiffness_N_m_rad, arm_posture_damping_N_m_s_rad,
//     the force guard's arm_force_limit_N (soft), arm_held_force_limit_N
//     (soft, of a held contact; default 1.2 f_d), arm_force_admittance_m_s_N,
//     arm_force_relax_time_s, arm_force_hard_limit_N, arm_force_hold_s,
//     arm_force_hold_window_s,
//     arm_retreat_speed_m_s, arm_retreat_release_N, arm_retreat_max_m,
//     arm_retreats_to_abandon (a whole number), arm_resume_speed_fraction
//   active only: f_d, approach_speed_m_s, approach_gain_N_s_m,
//     distal_fraction, posture_stiffness_N_m_rad, posture_damping_N_m_s_rad,
//     free_posture_stiffness_N_m_rad,
//     limit_margin_rad, lower_limit_margin_rad, limit_stiffness_N_m_rad,
//     limit_damping_N_m_s_rad, tangential_rows, damping,
//     arm_held
// A scene may carry the parameters of several controllers (Exp 2 chooses
// the controller on the command line); each reads its own.

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "palpate/control/controller.hpp"
#include "palpate/control/arm_task.hpp"
#include "palpate/control/hand_arm_layout.hpp"

namespace palpate::control {

/// "active", "low-compliance", "high-compliance".
[[nodiscard]] const std::vector<std::string>& controller_names();
/// The same, joined by ", ", for messages.
[[nodiscard]] std::string controller_name_list();
/// Whether `name` is one of them.
[[nodiscard]] bool is_controller_name(std::string_view name);

/// Throws core::InputError for an unknown name (listing the known ones) or an
/// arm without reference frames, and core::OptionError naming the parameter
/// for an unknown parameter, a value that is not a number or one out of range.
/// `source` (not owned; may be null) supplies the arm task's later references.
[[nodiscard]] std::unique_ptr<Controller> make_controller(std::string_view name,
                                                          const std::map<std::string, std::string>& parameters,
                                                          const HandArmLayout& layout,
                                                          std::vector<ArmReference> references,
                                                          ReferenceSource* source = nullptr);

}  // namespace palpate::control
