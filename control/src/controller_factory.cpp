#include "palpate/control/controller_factory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <utility>

#include "palpate/control/active_controller.hpp"
#include "palpate/control/arm_task.hpp"
#include "palpate/control/joint_pd_controller.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"

namespace palpate::control {
namespace {

using Parameters = std::map<std::string, std::string>;

/// The held contacts' soft limit by default, as a multiple of the contact
/// force target f_d: a fifth over it (0.6 N at the default 0.5 N).
constexpr double kHeldLimitOverTarget = 1.2;

double parse_number(const std::string& key, const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc{} || stop != end) throw core::OptionError(key, "'" + text + "' is not a number");
  return value;
}

/// Reads the parameters a controller knows into its options, and keeps the
/// names it was asked for (the known parameters) and the options field each sets.
class ParameterReader {
 public:
  explicit ParameterReader(const Parameters& parameters) : parameters_(parameters) {}
  void number(const std::string& key, const char* field_name, double& field) {
    if (const std::optional<double> value = read(key, field_name)) field = *value;
  }
  void count(const std::string& key, const char* field_name, int& field) {
    const std::optional<double> value = read(key, field_name);
    if (!value) return;
    if (*value != std::floor(*value) || std::abs(*value) > 1e9)
      throw core::OptionError(key, "must be a whole number, got " + parameters_.at(key));
    field = static_cast<int>(*value);
  }
  void flag(const std::string& key, bool& field) {
    const std::optional<double> value = read(key, nullptr);
    if (!value) return;
    if (*value != 0.0 && *value != 1.0) throw core::OptionError(key, "must be 0 or 1");
    field = *value == 1.0;
  }
  /// Throws core::OptionError for the first parameter no read asked for.
  void reject_unknown() const {
    for (const auto& [key, value] : parameters_)
      if (!known_.contains(key)) throw core::OptionError(key, "unknown controller parameter");
  }
  /// Runs options.validate(), its errors naming the parameter.
  template <class Options>
  void validate(const Options& options) const {
    names_.translate([&] { options.validate(); });
  }

 private:
  /// Declares `key` (setting options field `field_name`, when given) and
  /// returns its number when the scene gives it.
  std::optional<double> read(const std::string& key, const char* field_name) {
    known_.insert(key);
    if (field_name != nullptr) names_.add(field_name, key);
    const auto it = parameters_.find(key);
    if (it == parameters_.end()) return std::nullopt;
    return parse_number(key, it->second);
  }

  const Parameters& parameters_;
  std::set<std::string> known_;
  core::OptionNames names_;
};

/// `contact_force_N`: the active controller's f_d, which a held contact's
/// soft limit follows unless the scene sets it (it yields just above the
/// force the hand would hold it at).
ArmTaskOptions read_arm_task(ParameterReader& read, double contact_force_N) {
  ArmTaskOptions options;
  options.guard.held_soft_limit_N = kHeldLimitOverTarget * contact_force_N;
  read.number("arm_stiffness_N_m", "ArmTaskOptions::stiffness_N_m", options.stiffness_N_m);
  read.number("arm_damping_N_s_m", "ArmTaskOptions::damping_N_s_m", options.damping_N_s_m);
  read.number("arm_rotational_stiffness_N_m_rad", "ArmTaskOptions::rotational_stiffness_N_m_rad",
              options.rotational_stiffness_N_m_rad);
  read.number("arm_rotational_damping_N_m_s_rad", "ArmTaskOptions::rotational_damping_N_m_s_rad",
              options.rotational_damping_N_m_s_rad);
  read.number("arm_speed_m_s", "ArmTaskOptions::speed_m_s", options.speed_m_s);
  read.number("arm_angular_speed_rad_s", "ArmTaskOptions::angular_speed_rad_s", options.angular_speed_rad_s);
  read.number("reference_tolerance_m", "ArmTaskOptions::tolerance_m", options.tolerance_m);
  read.number("reference_tolerance_rad", "ArmTaskOptions::tolerance_rad", options.tolerance_rad);
  read.number("reference_timeout_s", "ArmTaskOptions::timeout_s", options.timeout_s);
  read.number("reference_settle_timeout_s", "ArmTaskOptions::settle_timeout_s", options.settle_timeout_s);
  read.number("arm_posture_stiffness_N_m_rad", "ArmTaskOptions::posture_stiffness_N_m_rad",
              options.posture_stiffness_N_m_rad);
  read.number("hand_posture_speed_rad_s", "ArmTaskOptions::hand_posture_speed_rad_s", options.hand_posture_speed_rad_s);
  read.number("arm_posture_damping_N_m_s_rad", "ArmTaskOptions::posture_damping_N_m_s_rad",
              options.posture_damping_N_m_s_rad);
  ForceGuardOptions& guard = options.guard;
  read.number("arm_force_limit_N", "ForceGuardOptions::soft_limit_N", guard.soft_limit_N);
  read.number("arm_held_force_limit_N", "ForceGuardOptions::held_soft_limit_N", guard.held_soft_limit_N);
  read.number("arm_force_admittance_m_s_N", "ForceGuardOptions::admittance_m_s_N", guard.admittance_m_s_N);
  read.number("arm_force_relax_time_s", "ForceGuardOptions::relax_time_s", guard.relax_time_s);
  read.number("arm_force_hard_limit_N", "ForceGuardOptions::hard_limit_N", guard.hard_limit_N);
  read.number("arm_force_hold_s", "ForceGuardOptions::hold_s", guard.hold_s);
  read.number("arm_force_hold_window_s", "ForceGuardOptions::hold_window_s", guard.hold_window_s);
  read.number("arm_retreat_speed_m_s", "ForceGuardOptions::retreat_speed_m_s", guard.retreat_speed_m_s);
  read.number("arm_retreat_release_N", "ForceGuardOptions::release_N", guard.release_N);
  read.number("arm_retreat_max_m", "ForceGuardOptions::max_retreat_m", guard.max_retreat_m);
  read.count("arm_retreats_to_abandon", "ForceGuardOptions::retreats_to_abandon", guard.retreats_to_abandon);
  read.number("arm_resume_speed_fraction", "ForceGuardOptions::resume_speed_fraction", guard.resume_speed_fraction);
  read.validate(options);
  return options;
}

ActiveControllerOptions read_active(ParameterReader& read) {
  ActiveControllerOptions options;
  read.number("f_d", "ActiveControllerOptions::contact_force_N", options.contact_force_N);
  read.number("approach_speed_m_s", "ActiveControllerOptions::approach_speed_m_s", options.approach_speed_m_s);
  read.number("approach_gain_N_s_m", "ActiveControllerOptions::approach_gain_N_s_m", options.approach_gain_N_s_m);
  read.number("distal_fraction", "ActiveControllerOptions::distal_fraction", options.distal_fraction);
  read.number("posture_stiffness_N_m_rad", "ActiveControllerOptions::posture_stiffness_N_m_rad",
              options.posture_stiffness_N_m_rad);
  read.number("posture_damping_N_m_s_rad", "ActiveControllerOptions::posture_damping_N_m_s_rad",
              options.posture_damping_N_m_s_rad);
  read.number("free_posture_stiffness_N_m_rad", "ActiveControllerOptions::free_posture_stiffness_N_m_rad",
              options.free_posture_stiffness_N_m_rad);
  read.number("limit_margin_rad", "ActiveControllerOptions::limit_margin_rad", options.limit_margin_rad);
  read.number("lower_limit_margin_rad", "ActiveControllerOptions::lower_limit_margin_rad",
              options.lower_limit_margin_rad);
  read.number("limit_stiffness_N_m_rad", "ActiveControllerOptions::limit_stiffness_N_m_rad",
              options.limit_stiffness_N_m_rad);
  read.number("limit_damping_N_m_s_rad", "ActiveControllerOptions::limit_damping_N_m_s_rad",
              options.limit_damping_N_m_s_rad);
  read.number("limit_release_speed_rad_s", "ActiveControllerOptions::limit_release_speed_rad_s",
              options.limit_release_speed_rad_s);
  read.flag("tangential_rows", options.tangential_rows);
  read.number("damping", "ActiveControllerOptions::damping", options.damping);
  read.flag("arm_held", options.arm_held);
  read.validate(options);
  return options;
}

}  // namespace

const std::vector<std::string>& controller_names() {
  static const std::vector<std::string> names = {"active", "low-compliance", "high-compliance"};
  return names;
}

std::string controller_name_list() {
  std::string text;
  for (const std::string& name : controller_names()) text += (text.empty() ? "" : ", ") + name;
  return text;
}

bool is_controller_name(std::string_view name) {
  const auto& names = controller_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::unique_ptr<Controller> make_controller(std::string_view name, const Parameters& parameters,
                                            const HandArmLayout& layout, std::vector<ArmReference> references,
                                            ReferenceSource* source) {
  if (!is_controller_name(name))
    throw core::InputError(std::string(name), "unknown controller (controllers: " + controller_name_list() + ")");
  // Every controller reads the arm task's and the active controller's
  // parameters, so that one scene serves all three and a bad value is an
  // error whichever runs.
  ParameterReader read(parameters);
  const ActiveControllerOptions active_options = read_active(read);
  const ArmTaskOptions arm_options = read_arm_task(read, active_options.contact_force_N);
  read.reject_unknown();
  if (layout.first_hand_dof > 0 && references.empty())
    throw core::InputError(std::string(name), "the controller needs reference frames for the arm (the scene's `references`)");
  if (layout.palm_link < 0) throw core::InputError(std::string(name), "the controller needs a palm link");

  ArmTask arm_task(arm_options, std::move(references), layout.palm_link, layout.first_hand_dof, layout.rest_posture,
                   source);
  if (name == "active") return std::make_unique<ActiveController>(active_options, layout, std::move(arm_task));
  const JointPdOptions gains =
      name == "low-compliance" ? JointPdOptions::low_compliance() : JointPdOptions::high_compliance();
  return std::make_unique<JointPdController>(gains, layout, std::move(arm_task));
}

}  // namespace palpate::control
