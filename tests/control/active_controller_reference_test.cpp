// The active controller's tick against the controller written the direct
// way from the same public pieces (ContactNullSpace's N_Cᵀ as a matrix, the
// approach and posture terms, the arm task, and the implicit damping as the
// n × n system (I + dt P B M⁻¹) y = P (x − B q̇) with M⁻¹ formed): the
// controller solves it through one Cholesky factor and a k × k correction,
// which must not change its torques beyond round-off. Random states and
// contact sets on the arm + hand (n = 23), with the arm held and not, with
// and without tangential rows (dependent rows: the pseudo-inverse), undamped
// and damped; with the index finger on its limits and flung, so that the
// release damping, the unloaded limits and the fingers' torque scaling all act.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "palpate/control/active_controller.hpp"
#include "palpate/control/approach_velocity.hpp"
#include "palpate/control/contact_null_space.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;

/// Which of the controller's corrections a reference torque needed.
struct Corrections {
  bool released = false, unloaded = false, scaled = false;
};

/// τ = g + τ_c + y, y = (I + dt P B M⁻¹)⁻¹ P (x − B q̇), every matrix formed.
Eigen::VectorXd reference_torque(Corrections& used, const control::ActiveControllerOptions& options, const control::HandArmLayout& layout,
                                 control::ArmTask& arm_task, const control::Dynamics& dynamics,
                                 const std::vector<core::Contact>& contacts, double t_s) {
  const int n = layout.n, b = options.arm_held ? layout.first_hand_dof : 0, m = n - b;
  const int per_contact = options.tangential_rows ? 3 : 1;
  Eigen::VectorXd g(n);
  Eigen::MatrixXd M(n, n);
  dynamics.gravity_torques(g);
  dynamics.mass_matrix(M);

  Eigen::VectorXd tau_c = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd J_C(per_contact * static_cast<int>(contacts.size()), n);
  Eigen::Matrix3Xd J(3, n);
  std::vector<int> touched;
  for (int i = 0; i < static_cast<int>(contacts.size()); ++i) {
    const core::Contact& contact = contacts[i];
    dynamics.point_jacobian(contact.link, contact.position, J);
    tau_c -= options.contact_force_N * J.transpose() * contact.normal;
    const Eigen::Vector3d t1 = contact.normal.unitOrthogonal();
    const Eigen::Vector3d directions[3] = {contact.normal, t1, contact.normal.cross(t1)};
    for (int r = 0; r < per_contact; ++r) J_C.row(per_contact * i + r) = directions[r].transpose() * J;
    touched.push_back(contact.link);
  }
  const int max_rows = per_contact * static_cast<int>(layout.tactile_surfaces.size());
  control::ContactNullSpace null_space(m, max_rows, options.damping);
  null_space.update(M.block(b, b, m, m), J_C.middleCols(b, m));
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n);
  null_space.projector_transpose(P.block(b, b, m, m));

  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  arm_task.compute(dynamics, contacts, t_s, x, B);
  if (!contacts.empty()) {
    for (const geometry::LinkPrimitive& surface : layout.tactile_surfaces) {
      if (std::find(touched.begin(), touched.end(), surface.link) != touched.end()) continue;
      const Eigen::Isometry3d T_world_link = dynamics.link_pose(surface.link);
      const Eigen::Vector3d centre = T_world_link * surface.T_link_shape.translation();
      const Eigen::Vector3d toward =
          control::approach_velocity(contacts[*control::closest_contact(contacts, centre)], centre, 1.0);
      const Eigen::Vector3d p = control::desired_contact_point(surface, T_world_link, toward, options.distal_fraction);
      const Eigen::Vector3d v = control::approach_velocity(contacts[*control::closest_contact(contacts, p)], p,
                                                           options.approach_speed_m_s);
      dynamics.point_jacobian(surface.link, p, J);
      J.leftCols(b).setZero();  // outside the projection the links are not servoed
      // A joint within 0.01 rad of a limit is not pushed further into it.
      for (int d = b; d < n; ++d) {
        const double push = J.col(d).dot(v);
        if ((push < 0.0 && dynamics.q()[d] <= dynamics.q_lower()[d] + 0.01) ||
            (push > 0.0 && dynamics.q()[d] >= dynamics.q_upper()[d] - 0.01))
          J.col(d).setZero();
      }
      x += options.approach_gain_N_s_m * J.transpose() * v;
      B += options.approach_gain_N_s_m * J.transpose() * J;
    }
  }
  const double stiffness =
      contacts.empty() ? options.free_posture_stiffness_N_m_rad : options.posture_stiffness_N_m_rad;
  const Eigen::VectorXd& q = dynamics.q();
  std::vector<int> side(n, 0);
  std::vector<char> damped(n, 0);
  for (int d = layout.first_hand_dof; d < n; ++d) {
    x[d] += stiffness * (layout.rest_posture[d] - q[d]);
    const double above_lower = q[d] - dynamics.q_lower()[d], below_upper = dynamics.q_upper()[d] - q[d];
    if (above_lower < options.lower_limit_margin_rad)
      x[d] += options.limit_stiffness_N_m_rad * (options.lower_limit_margin_rad - above_lower);
    if (below_upper < options.limit_margin_rad)
      x[d] -= options.limit_stiffness_N_m_rad * (options.limit_margin_rad - below_upper);
    // Inside the margin, a joint that no contact row moves is damped while
    // some contact exists.
    side[d] = above_lower < options.lower_limit_margin_rad ? 1 : below_upper < options.limit_margin_rad ? -1 : 0;
    damped[d] = !contacts.empty() && side[d] != 0 && J_C.col(d).isZero(0.0);
    if (damped[d]) B(d, d) += options.limit_damping_N_m_s_rad;
    B(d, d) += options.posture_damping_N_m_s_rad;
  }

  const Eigen::MatrixXd M_inv = M.inverse();
  const auto solve = [&] {
    const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n) + layout.time_step_s * P * B * M_inv;
    return Eigen::VectorXd(S.partialPivLu().solve(P * (x - B * dynamics.qdot())));
  };
  Eigen::VectorXd y = solve();
  // A joint the step would carry out of its margin faster than the release
  // speed is damped toward it, and the step solved again, until none is added.
  for (bool released = true; released;) {
    const Eigen::VectorXd qdot_end = dynamics.qdot() + layout.time_step_s * M_inv * y;
    released = false;
    for (int d = layout.first_hand_dof; d < n; ++d) {
      if (side[d] == 0 || damped[d] || side[d] * qdot_end[d] <= options.limit_release_speed_rad_s) continue;
      B(d, d) += options.limit_damping_N_m_s_rad;
      x[d] += side[d] * options.limit_damping_N_m_s_rad * options.limit_release_speed_rad_s;
      damped[d] = 1;
      released = true;
    }
    if (released) y = solve();
    used.released |= released;
  }
  // No torque drives a joint that no contact row moves further onto its limit.
  for (int d = 0; d < n; ++d) {
    if (d >= b && !J_C.col(d).isZero(0.0)) continue;
    if ((y[d] < 0.0 && q[d] <= dynamics.q_lower()[d] + 0.01) || (y[d] > 0.0 && q[d] >= dynamics.q_upper()[d] - 0.01)) {
      y[d] = 0.0;
      used.unloaded = true;
    }
  }
  Eigen::VectorXd tau = g;
  if (b == 0) {
    tau += tau_c;
  } else {
    tau.segment(b, m) += tau_c.segment(b, m);
  }
  // Each finger's y is scaled by one factor to keep τ within the effort limits.
  const Eigen::VectorXd& effort = dynamics.effort_limit();
  std::vector<int> fingers = layout.finger;
  std::sort(fingers.begin(), fingers.end());
  fingers.erase(std::unique(fingers.begin(), fingers.end()), fingers.end());
  for (const int finger : fingers) {
    double scale = 1.0;
    for (int k = 0; k < static_cast<int>(layout.finger.size()); ++k) {
      const int d = layout.first_hand_dof + k;
      if (layout.finger[k] != finger || y[d] == 0.0) continue;
      const double room = (y[d] > 0.0 ? effort[d] : -effort[d]) - tau[d];
      if (room * y[d] > 0.0 && std::abs(y[d]) > std::abs(room)) scale = std::min(scale, room / y[d]);
    }
    for (int k = 0; k < static_cast<int>(layout.finger.size()); ++k)
      if (layout.finger[k] == finger) y[layout.first_hand_dof + k] *= scale;
    used.scaled |= scale < 1.0;
  }
  tau += y;
  return tau.cwiseMax(-dynamics.effort_limit()).cwiseMin(dynamics.effort_limit());
}

TEST(ActiveControllerReference, TorquesMatchTheDirectComputation) {
  const sim::RobotModel robot = sim::test::arm_with_hand();
  sim::MultibodyDynamics dynamics(robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81));
  const int n = dynamics.n();
  std::mt19937_64 rng(11);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto random_q = [&] {
    Eigen::VectorXd q(n);
    for (int d = 0; d < n; ++d) q[d] = uniform(dynamics.q_lower()[d], dynamics.q_upper()[d]);
    return q;
  };

  const Eigen::VectorXd rest = random_q();
  dynamics.set_state(rest, Eigen::VectorXd::Zero(n));
  const control::HandArmLayout layout = sim::hand_arm_layout(robot, rest, 1e-3);
  const int palm = layout.palm_link;
  // A reference away from the palm, so that the arm task pushes and damps.
  Eigen::Isometry3d T_world_reference = dynamics.link_pose(palm);
  T_world_reference.translation() += Eigen::Vector3d(0.05, -0.03, 0.02);
  const std::vector<control::ArmReference> references = {{T_world_reference, {}}};
  const int num_surfaces = static_cast<int>(layout.tactile_surfaces.size());
  ASSERT_GE(num_surfaces, 11);

  struct Case {
    bool arm_held, tangential_rows;
    double damping;
  };
  Corrections used;
  for (const Case& c : {Case{false, false, 0.0}, Case{true, false, 0.0}, Case{false, true, 0.0},
                        Case{true, true, 0.0}, Case{false, false, 0.05}, Case{true, false, 0.05}}) {
    control::ActiveControllerOptions options;
    options.arm_held = c.arm_held;
    options.tangential_rows = c.tangential_rows;
    options.damping = c.damping;
    control::ArmTask arm_task(control::ArmTaskOptions{}, references, palm, layout.first_hand_dof, layout.rest_posture);
    control::ActiveController controller(options, layout, arm_task);
    std::vector<int> order(num_surfaces);
    std::iota(order.begin(), order.end(), 0);
    Eigen::VectorXd tau(n);
    for (int trial = 0; trial < 12; ++trial) {
      // Every third state puts the index finger on its limits, every third
      // other flings it, so that each correction is exercised.
      Eigen::VectorXd q = random_q(), qdot = 0.5 * Eigen::VectorXd::Random(n);
      const int index = layout.first_hand_dof;
      if (trial % 3 == 1) {
        q[index] = dynamics.q_upper()[index];
        for (int d = index + 1; d < index + 4; ++d) q[d] = dynamics.q_lower()[d];
      } else if (trial % 3 == 2) {
        qdot.segment(index + 1, 3).setConstant(8.0);
      }
      dynamics.set_state(q, qdot);
      // 0, 1, …, 11 contacts at random points of random tactile links, normals random.
      std::shuffle(order.begin(), order.end(), rng);
      std::vector<core::Contact> contacts(trial);
      for (int i = 0; i < trial; ++i) {
        const geometry::LinkPrimitive& surface = layout.tactile_surfaces[order[i]];
        contacts[i].link = surface.link;
        contacts[i].position = dynamics.link_pose(surface.link) *
                               (surface.T_link_shape.translation() + 0.005 * Eigen::Vector3d::Random());
        contacts[i].normal = Eigen::Vector3d::Random().normalized();
        contacts[i].force_N = 0.5;
      }
      const double t_s = 1e-3 * trial;
      controller.compute(dynamics, contacts, t_s, tau);
      const Eigen::VectorXd expected = reference_torque(used, options, layout, arm_task, dynamics, contacts, t_s);
      EXPECT_LE((tau - expected).norm(), 1e-9 * expected.norm())
          << "arm_held " << c.arm_held << ", tangential " << c.tangential_rows << ", damping " << c.damping
          << ", k = " << trial << "\n  controller " << tau.transpose() << "\n  reference  " << expected.transpose();
    }
  }
  EXPECT_TRUE(used.released);
  EXPECT_TRUE(used.unloaded);
  EXPECT_TRUE(used.scaled);
}

}  // namespace
