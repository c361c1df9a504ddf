#include "palpate/control/active_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "palpate/control/approach_velocity.hpp"
#include "palpate/control/joint_limit.hpp"
#include "palpate/core/option_check.hpp"

namespace palpate::control {
namespace {

/// Two unit vectors completing the unit n to an orthonormal basis.
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangents(const Eigen::Vector3d& n) {
  const Eigen::Vector3d t1 = n.unitOrthogonal();
  return {t1, n.cross(t1)};
}

}  // namespace

void ActiveControllerOptions::validate() const {
  core::require_positive(contact_force_N, "ActiveControllerOptions::contact_force_N");
  core::require_positive(approach_speed_m_s, "ActiveControllerOptions::approach_speed_m_s");
  core::require_positive(approach_gain_N_s_m, "ActiveControllerOptions::approach_gain_N_s_m");
  core::require_in_range(distal_fraction, 0.0, 1.0, "ActiveControllerOptions::distal_fraction");
  core::require_non_negative(posture_stiffness_N_m_rad, "ActiveControllerOptions::posture_stiffness_N_m_rad");
  core::require_non_negative(posture_damping_N_m_s_rad, "ActiveControllerOptions::posture_damping_N_m_s_rad");
  core::require_non_negative(free_posture_stiffness_N_m_rad, "ActiveControllerOptions::free_posture_stiffness_N_m_rad");
  core::require_non_negative(limit_margin_rad, "ActiveControllerOptions::limit_margin_rad");
  core::require_non_negative(lower_limit_margin_rad, "ActiveControllerOptions::lower_limit_margin_rad");
  core::require_non_negative(limit_stiffness_N_m_rad, "ActiveControllerOptions::limit_stiffness_N_m_rad");
  core::require_non_negative(limit_damping_N_m_s_rad, "ActiveControllerOptions::limit_damping_N_m_s_rad");
  core::require_positive(limit_release_speed_rad_s, "ActiveControllerOptions::limit_release_speed_rad_s");
  core::require_non_negative(damping, "ActiveControllerOptions::damping");
}

ActiveController::ActiveController(const ActiveControllerOptions& options, const HandArmLayout& layout,
                                   ArmTask arm_task)
    : options_(options),
      layout_(layout),
      arm_task_(std::move(arm_task)),
      block_start_(options.arm_held ? layout.first_hand_dof : 0),
      block_size_(layout.n - block_start_),
      max_rows_((options.tangential_rows ? 3 : 1) * static_cast<int>(layout.tactile_surfaces.size())),
      null_space_(block_size_, max_rows_, options.damping),
      implicit_(layout.n, max_rows_) {
  options_.validate();
  layout_.check();
  const int n = layout.n, m = block_size_;
  g_.setZero(n);
  tau_c_.setZero(n);
  tau_task_.setZero(n);
  x_.setZero(m);
  x_full_.setZero(n);
  r_.setZero(n);
  y_.setZero(n);
  M_.setZero(n, n);
  J_rows_.setZero(std::max(max_rows_, 1), n);
  V_.setZero(std::max(max_rows_, 1), n);
  B_.setZero(m, m);
  B_arm_.setZero(n, n);
  B_full_.setZero(n, n);
  J_point_.setZero(3, n);
  moving_.assign(m, 0);
  for (int k = 0; k < static_cast<int>(layout.finger.size()); ++k) {
    const int d = layout.first_hand_dof + k;
    const auto it = std::find_if(fingers_.begin(), fingers_.end(), [&](const std::vector<int>& joints) {
      return layout.finger[joints.front() - layout.first_hand_dof] == layout.finger[k];
    });
    if (it == fingers_.end())
      fingers_.push_back({d});
    else
      it->push_back(d);
  }
  margin_side_.assign(m, 0);
  limit_damped_.assign(m, 0);
  qddot_.setZero(n);
  int max_link = 0;
  for (const geometry::LinkPrimitive& surface : layout.tactile_surfaces) max_link = std::max(max_link, surface.link);
  in_contact_.assign(max_link + 1, 0);
}

void ActiveController::compute(const Dynamics& dynamics, std::span<const core::Contact> contacts, double t_s,
                               Eigen::Ref<Eigen::VectorXd> tau_N_m) {
  if (dynamics.n() != layout_.n || tau_N_m.size() != layout_.n)
    throw std::invalid_argument("ActiveController: n mismatch");
  dynamics.gravity_torques(g_);
  dynamics.mass_matrix(M_);
  const int rows = constrain_contacts(dynamics, contacts);
  arm_task_.compute(dynamics, contacts, t_s, tau_task_, B_arm_);
  x_.setZero();
  B_.setZero();
  approach_free_links(dynamics, contacts);
  hold_posture(dynamics, contacts.empty(), rows);
  project_and_integrate(dynamics, rows, tau_N_m);
}

int ActiveController::constrain_contacts(const Dynamics& dynamics, std::span<const core::Contact> contacts) {
  const int b = block_start_, m = block_size_;
  std::fill(in_contact_.begin(), in_contact_.end(), 0);
  tau_c_.setZero();
  int rows = 0;
  for (const core::Contact& contact : contacts) {
    if (rows + (options_.tangential_rows ? 3 : 1) > max_rows_) break;
    dynamics.point_jacobian(contact.link, contact.position, J_point_);
    // The normal row nᵀJ is also the force's Jᵀn.
    J_rows_.row(rows).noalias() = contact.normal.transpose() * J_point_;
    tau_c_ -= options_.contact_force_N * J_rows_.row(rows++).transpose();
    if (options_.tangential_rows) {
      const auto [t1, t2] = tangents(contact.normal);
      J_rows_.row(rows++).noalias() = t1.transpose() * J_point_;
      J_rows_.row(rows++).noalias() = t2.transpose() * J_point_;
    }
    if (contact.link >= 0 && contact.link < static_cast<int>(in_contact_.size())) in_contact_[contact.link] = 1;
  }
  null_space_.update(M_.block(b, b, m, m), J_rows_.block(0, b, rows, m));
  // Over all n joints, N_Cᵀ (the identity on the held arm's joints) is
  // I − J_rowsᵀ V with both zero outside the projection's columns.
  J_rows_.topLeftCorner(rows, b).setZero();
  V_.block(0, b, rows, m) = null_space_.lambda_J_M_inv();
  return rows;
}

void ActiveController::approach_free_links(const Dynamics& dynamics, std::span<const core::Contact> contacts) {
  // Only once there is a surface to approach.
  if (contacts.empty()) return;
  const int b = block_start_, m = block_size_;
  for (const geometry::LinkPrimitive& surface : layout_.tactile_surfaces) {
    if (in_contact_[surface.link]) continue;
    const Eigen::Isometry3d T_world_link = dynamics.link_pose(surface.link);
    const Eigen::Vector3d centre = T_world_link * surface.T_link_shape.translation();
    const Eigen::Vector3d toward = approach_velocity(contacts[*closest_contact(contacts, centre)], centre, 1.0);
    const Eigen::Vector3d p_desired = desired_contact_point(surface, T_world_link, toward, options_.distal_fraction);
    const Eigen::Vector3d v_desired = approach_velocity(contacts[*closest_contact(contacts, p_desired)], p_desired,
                                                        options_.approach_speed_m_s);
    dynamics.point_jacobian(surface.link, p_desired, J_point_);
    const auto J_block = J_point_.middleCols(b, m);
    // Jᵀ J couples only the joints that move the link (the arm's and its
    // finger's, 11 of 23; none when only joints outside the projection
    // move it): the m × m product cost more than the rest of the loop.
    // A joint on its limit whose push would drive it further in is left out:
    // the limit holds the link there, and the push would only load the
    // limit, which the null space cannot see (a finger blocked short of a wall).
    const Eigen::VectorXd& q = dynamics.q();
    int num_moving = 0;
    for (int j = 0; j < m; ++j) {
      if (J_block.col(j).isZero(0.0)) continue;
      const int d = b + j;
      const double push = J_block.col(j).dot(v_desired);
      const bool blocked = (push < 0.0 && q[d] <= dynamics.q_lower()[d] + kOnLimit_rad) ||
                           (push > 0.0 && q[d] >= dynamics.q_upper()[d] - kOnLimit_rad);
      if (!blocked) moving_[num_moving++] = j;
    }
    for (int u = 0; u < num_moving; ++u) {
      const int j = moving_[u];
      x_[j] += options_.approach_gain_N_s_m * J_block.col(j).dot(v_desired);
      for (int w = 0; w < num_moving; ++w) {
        const int i = moving_[w];
        B_(i, j) += options_.approach_gain_N_s_m * J_block.col(i).dot(J_block.col(j));
      }
    }
  }
}

void ActiveController::hold_posture(const Dynamics& dynamics, bool free, int rows) {
  const Eigen::VectorXd& q = dynamics.q();
  const Eigen::VectorXd& rest = arm_task_.rest_posture();
  const double posture_stiffness =
      free ? options_.free_posture_stiffness_N_m_rad : options_.posture_stiffness_N_m_rad;
  for (int d = layout_.first_hand_dof; d < layout_.n; ++d) {
    const int i = d - block_start_;
    x_[i] += posture_stiffness * (rest[d] - q[d]);
    // A rest posture a reference moved near a limit (a closed finger row)
    // is not fought: the margin ends at it, and grows back as the rest
    // posture returns (at the ramp's speed, so the finger does not spring).
    double lower_margin = options_.lower_limit_margin_rad, upper_margin = options_.limit_margin_rad;
    if (arm_task_.rest_posture_moved(d)) {
      lower_margin = std::min(lower_margin, std::max(0.0, rest[d] - dynamics.q_lower()[d]));
      upper_margin = std::min(upper_margin, std::max(0.0, dynamics.q_upper()[d] - rest[d]));
    }
    const double above_lower = q[d] - dynamics.q_lower()[d], below_upper = dynamics.q_upper()[d] - q[d];
    if (above_lower < lower_margin) x_[i] += options_.limit_stiffness_N_m_rad * (lower_margin - above_lower);
    if (below_upper < upper_margin) x_[i] -= options_.limit_stiffness_N_m_rad * (upper_margin - below_upper);
    // While a contact holds the joint, the projection keeps the spring off
    // that contact and the joint may stay deep in its margin; once no contact
    // row moves it (the contact went, or none was there) the loaded spring
    // would throw the link back at the surface within a step or two, and a
    // tip whose contact flickers would hammer the surface. Damped (implicitly,
    // with the other velocity terms), it leaves the margin at a bounded speed.
    // A joint a contact moves keeps its compliance; and with no contact at all
    // (before the first touch, after a retreat) nothing is damped here, so that
    // the hand carried onto a surface meets it with yielding fingers (a joint
    // leaving its margin too fast is damped all the same: damp_release).
    const bool in_lower_margin = above_lower < lower_margin, in_upper_margin = below_upper < upper_margin;
    margin_side_[i] = in_lower_margin ? 1 : in_upper_margin ? -1 : 0;
    limit_damped_[i] = 0;
    if (rows > 0 && margin_side_[i] != 0 && !moved_by_contact(d, rows)) {
      B_(i, i) += options_.limit_damping_N_m_s_rad;
      limit_damped_[i] = 1;
    }
    B_(i, i) += options_.posture_damping_N_m_s_rad;
  }
}

void ActiveController::project_and_integrate(const Dynamics& dynamics, int rows, Eigen::Ref<Eigen::VectorXd> tau_N_m) {
  const int b = block_start_, m = block_size_;
  integrate(dynamics, rows);
  // Each joint damped changes what the others would do: until none is added.
  while (damp_release(dynamics)) integrate(dynamics, rows);

  tau_N_m = g_;
  if (b == 0) {
    tau_N_m += tau_c_;
  } else {  // the held arm resists the contact forces itself
    tau_N_m.segment(b, m) += tau_c_.segment(b, m);
  }
  unload_joints_on_limits(dynamics, rows);
  scale_fingers_to_effort(dynamics.effort_limit(), tau_N_m);
  tau_N_m += y_;
  tau_N_m = tau_N_m.cwiseMax(-dynamics.effort_limit()).cwiseMin(dynamics.effort_limit());
}

void ActiveController::integrate(const Dynamics& dynamics, int rows) {
  const int b = block_start_, m = block_size_;
  // Over all n joints: P = N_Cᵀ on the projected block (with the arm held,
  // the identity on the arm's joints), the damping of the arm task and of
  // the block, and y = (I + dt P B M⁻¹)⁻¹ P (x − B q̇), which lies in P's range.
  B_full_ = B_arm_;
  B_full_.block(b, b, m, m) += B_;
  x_full_ = tau_task_;
  x_full_.segment(b, m) += x_;
  x_full_.noalias() -= B_full_ * dynamics.qdot();
  r_ = x_full_;
  null_space_.project(x_full_.segment(b, m), r_.segment(b, m));
  implicit_.solve_projected(M_, B_full_, J_rows_.topRows(rows), V_.topRows(rows), r_, layout_.time_step_s, y_);
}

bool ActiveController::damp_release(const Dynamics& dynamics) {
  // Inside its margin the spring drives a joint away from its limit, and
  // where no contact row holds the finger back nothing above damps that: a
  // finger pressed onto its limits (by a wall, or held there while the arm
  // pushed) is flung off them, into the wall, within a step of coming free
  // (docs/NOTES.md, "A finger on its limits"). The step's own prediction
  // decides, since a light distal joint gets there from rest in one step. A
  // joint that the step's torques would carry away from its limit faster than
  // the release speed is damped toward that speed, and the step solved again;
  // one pressed into its limit (a finger crushed on a surface) is not damped,
  // and keeps its compliance.
  dynamics.apply_inverse_mass(y_, qddot_);
  const Eigen::VectorXd& qdot = dynamics.qdot();
  bool damped = false;
  for (int d = layout_.first_hand_dof; d < layout_.n; ++d) {
    const int i = d - block_start_;
    if (margin_side_[i] == 0 || limit_damped_[i]) continue;
    const double away_rad_s = margin_side_[i] * (qdot[d] + layout_.time_step_s * qddot_[d]);
    if (away_rad_s <= options_.limit_release_speed_rad_s) continue;
    B_(i, i) += options_.limit_damping_N_m_s_rad;
    limit_damped_[i] = 1;
    x_[i] += margin_side_[i] * options_.limit_damping_N_m_s_rad * options_.limit_release_speed_rad_s;
    damped = true;
  }
  return damped;
}

void ActiveController::unload_joints_on_limits(const Dynamics& dynamics, int rows) {
  // A joint on its limit cannot go further in: a torque driving it there
  // only loads Bullet's limit constraint, which kicks the joint back out when
  // the torque drops within a step (a wrist held on its limit by the arm
  // task, let go as a contact went, flung the fingers). The torques that
  // carry a finger along with the held arm's predicted acceleration load a
  // free finger's limits the same way while the arm presses against what
  // stops its palm: that acceleration never comes. Unloaded, the joint stays
  // on its limit or leaves it as the other torques say. A joint that a
  // contact row moves keeps its torque, which the null space needs.
  const Eigen::VectorXd& q = dynamics.q();
  for (int d = 0; d < layout_.n; ++d) {
    if (moved_by_contact(d, rows)) continue;
    if ((y_[d] < 0.0 && q[d] <= dynamics.q_lower()[d] + kOnLimit_rad) ||
        (y_[d] > 0.0 && q[d] >= dynamics.q_upper()[d] - kOnLimit_rad))
      y_[d] = 0.0;
  }
}

void ActiveController::scale_fingers_to_effort(const Eigen::VectorXd& effort,
                                               const Eigen::Ref<const Eigen::VectorXd>& tau_base) {
  // y brakes a fast finger within the step (its damping is implicit): on a
  // light chain that can ask several times the effort limit of the proximal
  // joints. Clipped joint by joint, the distal joint would keep its share
  // while the others lost most of theirs, and the chain would whip (the
  // divergence of docs/NOTES.md, "A finger on its limits"). Scaled together,
  // a finger's torques keep their direction, which is also what keeps them in
  // the contacts' null space.
  for (const std::vector<int>& finger : fingers_) {
    double scale = 1.0;
    for (const int d : finger) {
      // The room y has before the limit; a joint whose base torque alone
      // exceeds it is left to the clip.
      const double room = (y_[d] > 0.0 ? effort[d] : -effort[d]) - tau_base[d];
      if (room * y_[d] > 0.0 && std::abs(y_[d]) > std::abs(room)) scale = std::min(scale, room / y_[d]);
    }
    if (scale < 1.0)
      for (const int d : finger) y_[d] *= scale;
  }
}

bool ActiveController::moved_by_contact(int d, int rows) const {
  return rows > 0 && !J_rows_.block(0, d, rows, 1).isZero(0.0);
}

}  // namespace palpate::control
