#include "palpate/control/arm_task.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "palpate/control/held_contacts.hpp"
#include "palpate/core/option_check.hpp"

namespace palpate::control {
namespace {

// Regularizes J Jᵀ of the palm rows near the arm's singularities (m², rad²).
constexpr double kPostureProjectionDamping = 1e-9;

// The force guard judges this many contacts at most (a contact per link of the hand).
constexpr int kMaxJudgedContacts = 32;

}  // namespace

Eigen::Vector3d rotation_error(const Eigen::Matrix3d& R_to, const Eigen::Matrix3d& R_from) {
  const Eigen::AngleAxisd error(R_to * R_from.transpose());
  return error.angle() * error.axis();
}

void ArmTaskOptions::validate() const {
  core::require_positive(stiffness_N_m, "ArmTaskOptions::stiffness_N_m");
  core::require_positive(damping_N_s_m, "ArmTaskOptions::damping_N_s_m");
  core::require_positive(rotational_stiffness_N_m_rad, "ArmTaskOptions::rotational_stiffness_N_m_rad");
  core::require_positive(rotational_damping_N_m_s_rad, "ArmTaskOptions::rotational_damping_N_m_s_rad");
  core::require_positive(speed_m_s, "ArmTaskOptions::speed_m_s");
  core::require_positive(angular_speed_rad_s, "ArmTaskOptions::angular_speed_rad_s");
  core::require_positive(tolerance_m, "ArmTaskOptions::tolerance_m");
  core::require_positive(tolerance_rad, "ArmTaskOptions::tolerance_rad");
  core::require_positive(timeout_s, "ArmTaskOptions::timeout_s");
  // Infinity (the default) waits for timeout_s.
  core::require(settle_timeout_s > 0.0, "ArmTaskOptions::settle_timeout_s",
                "must be > 0, got " + core::format_number(settle_timeout_s));
  core::require_non_negative(posture_stiffness_N_m_rad, "ArmTaskOptions::posture_stiffness_N_m_rad");
  core::require_non_negative(posture_damping_N_m_s_rad, "ArmTaskOptions::posture_damping_N_m_s_rad");
  core::require_positive(hand_posture_speed_rad_s, "ArmTaskOptions::hand_posture_speed_rad_s");
  core::require_positive(limit_fade_rad, "ArmTaskOptions::limit_fade_rad");
  guard.validate();
}

void angular_jacobian(const Dynamics& dynamics, int link, Eigen::Ref<Eigen::Matrix3Xd> J_w,
                      Eigen::Ref<Eigen::Matrix3Xd> J_p, Eigen::Ref<Eigen::Matrix3Xd> difference) {
  const Eigen::Vector3d p = dynamics.link_pose(link).translation();
  dynamics.point_jacobian(link, p, J_p);
  // J(p + e_y) − J(p) = ω × e_y = (−ω_z, 0, ω_x).
  dynamics.point_jacobian(link, p + Eigen::Vector3d::UnitY(), difference);
  difference -= J_p;
  J_w.row(0) = difference.row(2);
  J_w.row(2) = -difference.row(0);
  // J(p + e_z) − J(p) = ω × e_z = (ω_y, −ω_x, 0).
  dynamics.point_jacobian(link, p + Eigen::Vector3d::UnitZ(), difference);
  difference -= J_p;
  J_w.row(1) = difference.row(0);
}

ArmTask::ArmTask(const ArmTaskOptions& options, std::vector<ArmReference> references, int palm_link,
                 int num_arm_dofs, const Eigen::VectorXd& rest_posture, ReferenceSource* source)
    : options_(options),
      references_(std::move(references)),
      palm_link_(palm_link),
      num_arm_dofs_(num_arm_dofs),
      rest_posture_(rest_posture),
      source_(source),
      guard_(options.guard),
      rest_(rest_posture, options.hand_posture_speed_rad_s),
      J_v_(3, rest_posture.size()),
      J_w_(3, rest_posture.size()),
      J_scratch_(3, rest_posture.size()),
      J_difference_(3, rest_posture.size()),
      palm_rows_(6, num_arm_dofs),
      gram_inv_palm_rows_(6, num_arm_dofs),
      posture_projector_(num_arm_dofs, num_arm_dofs),
      posture_error_(num_arm_dofs),
      held_(num_arm_dofs, static_cast<int>(rest_posture.size()), kMaxJudgedContacts) {
  options_.validate();
  if (num_arm_dofs < 0 || num_arm_dofs > rest_posture.size())
    throw std::invalid_argument("ArmTask: num_arm_dofs out of range");
  for (const ArmReference& reference : references_) check_reference(reference);
}

void ArmTask::check_reference(const ArmReference& reference) const {
  if (reference.rest_posture.size() != 0 && reference.rest_posture.size() != rest_posture_.size())
    throw std::invalid_argument("ArmTask: a reference's rest_posture must be empty or of size n");
  const double facing = reference.until_facing.norm();
  if (!(facing == 0.0 || std::abs(facing - 1.0) < 1e-9))
    throw std::invalid_argument("ArmTask: a reference's until_facing must be zero or unit");
  if (!(reference.front_depth_m > 0.0)) throw std::invalid_argument("ArmTask: a reference's front_depth_m must be > 0");
  if (!(reference.wait_s >= 0.0)) throw std::invalid_argument("ArmTask: a reference's wait_s must be >= 0");
  if (!(reference.ends_off_contact_m > 0.0))
    throw std::invalid_argument("ArmTask: a reference's ends_off_contact_m must be > 0");
  if (!(reference.speed_fraction > 0.0 && reference.speed_fraction <= 1.0))
    throw std::invalid_argument("ArmTask: a reference's speed_fraction must be in (0, 1]");
}

bool ArmTask::can_move_on() const {
  return index_ + 1 < static_cast<int>(references_.size()) || (source_ != nullptr && !source_done_);
}

bool ArmTask::touching(std::span<const core::Contact> contacts) const {
  const ArmReference& reference = references_[index_];
  const auto& groups = reference.until_touching;
  if (groups.empty()) return false;
  const Eigen::Vector3d& facing = reference.until_facing;
  const Eigen::Vector3d front = last_T_world_palm_ * reference.p_palm_front;
  const auto counts = [&](const core::Contact& contact) {
    if (facing.squaredNorm() == 0.0) return true;
    return contact.normal.dot(facing) <= -std::sqrt(0.5) && (contact.position - front).dot(facing) >= -reference.front_depth_m;
  };
  return std::all_of(groups.begin(), groups.end(), [&](const std::vector<int>& group) {
    return std::any_of(contacts.begin(), contacts.end(), [&](const core::Contact& contact) {
      return std::find(group.begin(), group.end(), contact.link) != group.end() && counts(contact);
    });
  });
}

void ArmTask::move_on(const Eigen::Vector3d& not_made, double t_s, ReferenceEnd end) {
  if (!can_move_on()) return;
  for (std::size_t later = index_ + 1; later < references_.size(); ++later)
    references_[later].T_world_palm.translation() -= not_made;
  if (source_ != nullptr) source_->reference_ended(index_, end, t_s);
  if (index_ + 1 >= static_cast<int>(references_.size())) {
    // The source's references are planned where it wants them: they are not shifted.
    std::vector<ArmReference> more = source_->next_references(t_s, last_T_world_palm_);
    if (more.empty()) {
      source_done_ = true;
      return;
    }
    for (ArmReference& reference : more) {
      check_reference(reference);
      references_.push_back(std::move(reference));
    }
  }
  ++index_;
  segment_start_s_ = t_s;
  arrived_s_ = -1.0;
  commanded_arrived_s_ = -1.0;
  retreats_here_ = 0;
  slow_for_m_ = 0.0;
  off_contact_m_ = 0.0;
}

void ArmTask::advance(const Eigen::Isometry3d& T_world_palm, std::span<const core::Contact> contacts, double t_s) {
  last_T_world_palm_ = T_world_palm;
  if (!started_) {
    started_ = true;
    T_world_commanded_ = T_world_palm;
    last_t_s_ = segment_start_s_ = t_s;
  }
  const double dt = std::max(0.0, t_s - last_t_s_);
  last_t_s_ = t_s;
  const Eigen::Vector3d approach_m_s = v_commanded_;
  v_commanded_.setZero();
  w_commanded_.setZero();
  const bool own_posture = !references_.empty() && references_[index_].rest_posture.size() != 0;
  rest_.update(own_posture ? references_[index_].rest_posture : rest_posture_, dt);
  switch (guard_.update(contacts, t_s, dt, approach_m_s, T_world_palm.translation(), held_.held())) {
    case ForceGuard::Action::retreat: {
      const Eigen::Vector3d step = guard_.retreat_step(dt);
      T_world_commanded_.translation() += step;
      if (dt > 0.0) v_commanded_ = step / dt;
      return;
    }
    case ForceGuard::Action::retreat_done:
      // The reference resumes from where the hand backed off to (a bump in a
      // stroke), unless it ends on a retreat (as touching ends it) or this
      // retreat is the one that abandons it. The references after one the
      // retreats' count abandons stay where the scene put them: shifted as a
      // touch shifts them, every later stroke of Exp 1 would miss the object.
      if (references_.empty()) return;
      if (references_[index_].ends_on_retreat) {
        // Where the soft limit had yielded to as well: returning, its offset
        // would press again what the hand backed off from (a plunge's
        // knuckles on a rim, 3.9 then 4.4 N; docs/NOTES.md).
        T_world_commanded_.translation() += guard_.take_offset();
        move_on(not_made(), t_s, ReferenceEnd::abandoned);
      }
      else if (++retreats_here_ == guard_.options().retreats_to_abandon)
        move_on(Eigen::Vector3d::Zero(), t_s, ReferenceEnd::abandoned);
      else
        slow_for_m_ = 2.0 * guard_.last_retreat_m();
      break;
    case ForceGuard::Action::track:
      break;
  }
  if (references_.empty()) return;

  if (can_move_on() && touching(contacts))
    move_on(not_made(), t_s, ReferenceEnd::touched);
  const Eigen::Isometry3d& target = references_[index_].T_world_palm;
  const Eigen::Vector3d to_target = target.translation() - T_world_commanded_.translation();
  const Eigen::Vector3d turn = rotation_error(target.linear(), T_world_commanded_.linear());
  const bool arrived = to_target.norm() < 1e-9 && turn.norm() < 1e-9;
  if (!arrived && dt > 0.0) {
    // Both motions take the same time, so the frame moves on a straight line
    // while it turns about a fixed axis.
    const double speed_fraction = references_[index_].speed_fraction *
                                  (slow_for_m_ > 0.0 ? guard_.options().resume_speed_fraction : 1.0);
    const double duration = std::max(to_target.norm() / options_.speed_m_s, turn.norm() / options_.angular_speed_rad_s) /
                            speed_fraction;
    const double fraction = std::min(1.0, dt / duration);
    v_commanded_ = fraction * to_target / dt;
    w_commanded_ = fraction * turn / dt;
    T_world_commanded_.translation() += fraction * to_target;
    slow_for_m_ = std::max(0.0, slow_for_m_ - fraction * to_target.norm());
    off_contact_m_ = contacts.empty() ? off_contact_m_ + fraction * to_target.norm() : 0.0;
    T_world_commanded_.linear() =
        Eigen::AngleAxisd(fraction * turn.norm(), turn.norm() > 0 ? turn.normalized() : Eigen::Vector3d::UnitZ())
            .toRotationMatrix() *
        T_world_commanded_.linear();
  }
  const bool palm_there =
      (target.translation() + guard_.offset() - T_world_palm.translation()).norm() < options_.tolerance_m &&
      rotation_error(target.linear(), T_world_palm.linear()).norm() < options_.tolerance_rad;
  if (arrived && palm_there && arrived_s_ < 0.0) arrived_s_ = t_s;
  if (arrived && commanded_arrived_s_ < 0.0) commanded_arrived_s_ = t_s;
  const bool waited = arrived_s_ >= 0.0 && t_s - arrived_s_ >= references_[index_].wait_s;
  const bool unsettled =
      arrived_s_ < 0.0 && commanded_arrived_s_ >= 0.0 && t_s - commanded_arrived_s_ > options_.settle_timeout_s;
  if (can_move_on() && off_contact_m_ > references_[index_].ends_off_contact_m) {
    move_on(Eigen::Vector3d::Zero(), t_s, ReferenceEnd::left_contact);
    return;
  }
  if (can_move_on() && (waited || unsettled || t_s - segment_start_s_ > options_.timeout_s))
    move_on(Eigen::Vector3d::Zero(), t_s, waited ? ReferenceEnd::arrived : ReferenceEnd::timed_out);
}

void ArmTask::compute(const Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
                      Eigen::Ref<Eigen::VectorXd> tau_task, Eigen::Ref<Eigen::MatrixXd> B) {
  const Eigen::Isometry3d T_world_palm = dynamics.link_pose(palm_link_);
  held_.update(dynamics, contacts);
  advance(T_world_palm, contacts, t_s);

  dynamics.point_jacobian(palm_link_, T_world_palm.translation(), J_v_);
  angular_jacobian(dynamics, palm_link_, J_w_, J_scratch_, J_difference_);
  const int a = num_arm_dofs_;
  J_v_.rightCols(J_v_.cols() - a).setZero();
  J_w_.rightCols(J_w_.cols() - a).setZero();
  const Eigen::Vector3d force_N =
      options_.stiffness_N_m * (T_world_commanded_.translation() + guard_.offset() - T_world_palm.translation()) +
      options_.damping_N_s_m * v_commanded_;
  const Eigen::Vector3d torque_N_m =
      options_.rotational_stiffness_N_m_rad * rotation_error(T_world_commanded_.linear(), T_world_palm.linear()) +
      options_.rotational_damping_N_m_s_rad * w_commanded_;
  tau_task.noalias() = J_v_.transpose() * force_N;
  tau_task.noalias() += J_w_.transpose() * torque_N_m;

  // The posture acts only in the null space of the palm's six rows: unprojected,
  // its pull on the joints that turn the hand held the palm 11 mm off the
  // turned reference of Exp 2, beyond the tolerance, until the timeout.
  palm_rows_.topRows<3>() = J_v_.leftCols(a);
  palm_rows_.bottomRows<3>() = J_w_.leftCols(a);
  Eigen::Matrix<double, 6, 6> gram = palm_rows_ * palm_rows_.transpose();
  gram.diagonal().array() += kPostureProjectionDamping;
  gram_inv_palm_rows_ = palm_rows_;
  Eigen::LLT<Eigen::Matrix<double, 6, 6>>(gram).solveInPlace(gram_inv_palm_rows_);
  posture_projector_.setIdentity();
  posture_projector_.noalias() -= palm_rows_.transpose() * gram_inv_palm_rows_;
  posture_error_ = rest_posture_.head(a) - dynamics.q().head(a);
  tau_task.head(a).noalias() += options_.posture_stiffness_N_m_rad * (posture_projector_ * posture_error_);
  const Eigen::VectorXd& q = dynamics.q();
  for (int d = 0; d < a; ++d) {
    const double room_rad = tau_task[d] < 0.0 ? q[d] - dynamics.q_lower()[d] : dynamics.q_upper()[d] - q[d];
    if (room_rad < options_.limit_fade_rad) tau_task[d] *= std::max(0.0, room_rad) / options_.limit_fade_rad;
  }

  // Only the arm's block is nonzero: the n × n products cost ten times as much.
  B.setZero();
  auto B_arm = B.topLeftCorner(a, a);
  B_arm.noalias() = options_.damping_N_s_m * (J_v_.leftCols(a).transpose() * J_v_.leftCols(a));
  B_arm.noalias() += options_.rotational_damping_N_m_s_rad * (J_w_.leftCols(a).transpose() * J_w_.leftCols(a));
  B_arm.noalias() += options_.posture_damping_N_m_s_rad * posture_projector_;
}

}  // namespace palpate::control
