// A free link whose joint is on its limit is not pushed further into it by
// the approach (eq. 4.4.1): the limit would take the push, a load the
// contacts' null space cannot see. Away from the limit the same joint takes
// the push. Measured as what doubling the approach gain adds to the joint's
// torque, on the arm + hand at rest, with a contact on another finger (only
// the two fingertips tactile).
//
// A joint deep in its limit margin that no contact moves, while some contact
// exists, leaves the margin at a bounded speed: the avoidance's spring and
// damping cancel at stiffness · depth / damping, so a spring loaded while a
// contact held the joint does not fling the link when the contact goes. A
// joint a contact moves is not damped, nor is any joint with no contact at all,
// below the release speed (active_controller_release_test.cpp).

#include <gtest/gtest.h>

#include <cmath>

#include "palpate/control/active_controller.hpp"
#include "palpate/control/approach_velocity.hpp"
#include "palpate/control/link_surface.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;

class ActiveControllerLimit : public ::testing::Test {
 protected:
  ActiveControllerLimit() {
    q[1] = 0.5;
    q[3] = -1.0;
    for (int d = layout.first_hand_dof; d < n; ++d) q[d] = 0.5 * (dynamics.q_lower()[d] + dynamics.q_upper()[d]);
    for (int d = 0; d < n; ++d)
      if (robot.dof_joint(d).name == "index_joint_3") joint = d;
    for (int s = 0; s < static_cast<int>(layout.tactile_surfaces.size()); ++s) {
      if (layout.tactile_surfaces[s].link == *robot.find_link("index_tip")) free_surface = s;
      if (layout.tactile_surfaces[s].link == *robot.find_link("middle_tip")) touched_surface = s;
    }
  }

  /// The index tip's approach push on `joint` (Jᵀ v, N·m per N·s/m) at the current state.
  double push(const core::Contact& contact) const {
    const geometry::LinkPrimitive& surface = layout.tactile_surfaces[free_surface];
    const Eigen::Isometry3d T_world_link = dynamics.link_pose(surface.link);
    const Eigen::Vector3d centre = T_world_link * surface.T_link_shape.translation();
    const Eigen::Vector3d toward = control::approach_velocity(contact, centre, 1.0);
    const Eigen::Vector3d p = control::desired_contact_point(surface, T_world_link, toward, options.distal_fraction);
    const Eigen::Vector3d v = control::approach_velocity(contact, p, options.approach_speed_m_s);
    Eigen::Matrix3Xd J(3, n);
    dynamics.point_jacobian(surface.link, p, J);
    return J.col(joint).dot(v);
  }

  /// The controller's torques with `o` for one contact, at the dynamics' state.
  Eigen::VectorXd torques(const control::ActiveControllerOptions& o, const core::Contact& contact) {
    Eigen::VectorXd tau(n);
    control::ArmTask arm_task(control::ArmTaskOptions{}, {{dynamics.link_pose(layout.palm_link), {}}},
                              layout.palm_link, layout.first_hand_dof, layout.rest_posture);
    control::ActiveController controller(o, layout, arm_task);
    controller.compute(dynamics, std::span(&contact, 1), 0.0, tau);
    return tau;
  }

  /// A contact with a wall below the centre of tactile surface `s`.
  core::Contact contact_below(int s) const {
    const geometry::LinkPrimitive& surface = layout.tactile_surfaces[s];
    core::Contact contact;
    contact.link = surface.link;
    contact.position = dynamics.link_pose(surface.link) * surface.T_link_shape.translation();
    contact.normal = Eigen::Vector3d::UnitZ();
    contact.force_N = 0.5;
    return contact;
  }

  /// What doubling the approach gain adds to `joint`'s torque.
  double added_torque(const core::Contact& contact) {
    Eigen::VectorXd tau_1(n), tau_2(n);
    control::ActiveControllerOptions doubled = options;
    doubled.approach_gain_N_s_m *= 2.0;
    for (auto [o, tau] : {std::pair{&options, &tau_1}, std::pair{&doubled, &tau_2}}) {
      control::ArmTask arm_task(control::ArmTaskOptions{}, {{dynamics.link_pose(layout.palm_link), {}}},
                                layout.palm_link, layout.first_hand_dof, layout.rest_posture);
      control::ActiveController controller(*o, layout, arm_task);
      controller.compute(dynamics, std::span(&contact, 1), 0.0, *tau);
    }
    return tau_2[joint] - tau_1[joint];
  }

  /// Only the two fingertips are tactile, so that no other link's approach moves the joint.
  sim::RobotModel robot = [] {
    sim::RobotModel model = sim::test::arm_with_hand();
    for (auto& link : model.links) link.tactile = link.name == "index_tip" || link.name == "middle_tip";
    return model;
  }();
  int n = robot.num_dofs();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  sim::MultibodyDynamics dynamics{robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81)};
  control::HandArmLayout layout = sim::hand_arm_layout(robot, q, 1e-12);
  control::ActiveControllerOptions options = [] {
    control::ActiveControllerOptions o;
    o.arm_held = true;
    return o;
  }();
  int joint = -1, free_surface = -1, touched_surface = -1;
};

TEST_F(ActiveControllerLimit, AFreeLinkOnItsJointLimitIsNotPushedFurtherIn) {
  ASSERT_GE(joint, 0);
  ASSERT_GE(free_surface, 0);
  ASSERT_GE(touched_surface, 0);
  dynamics.set_state(q, Eigen::VectorXd::Zero(n));
  // A vanishing control period turns the implicit damping off, so that the
  // index finger's torques are the approach's own: with the arm held and the
  // only contact on the middle finger, N_Cᵀ is the identity on them.
  layout = sim::hand_arm_layout(robot, q, 1e-12);

  // A wall below the middle fingertip, its contact the one the index tip approaches.
  const core::Contact contact = contact_below(touched_surface);

  // The limit the push drives the joint toward, and the joint on it / inside it.
  const bool toward_upper = push(contact) > 0.0;
  const double limit = toward_upper ? dynamics.q_upper()[joint] : dynamics.q_lower()[joint];
  const double inward = toward_upper ? -1.0 : 1.0;

  Eigen::VectorXd q_inside = q;
  q_inside[joint] = limit + inward * 0.1;
  dynamics.set_state(q_inside, Eigen::VectorXd::Zero(n));
  const double push_inside = push(contact);
  ASSERT_GT(std::abs(push_inside), 1e-4) << "the approach moves the joint";
  ASSERT_EQ(push_inside > 0.0, toward_upper);
  const double added_inside = added_torque(contact);
  EXPECT_NEAR(added_inside, options.approach_gain_N_s_m * push_inside, 1e-6 * std::abs(options.approach_gain_N_s_m * push_inside));

  Eigen::VectorXd q_on = q;
  q_on[joint] = limit;
  dynamics.set_state(q_on, Eigen::VectorXd::Zero(n));
  const double push_on = push(contact);
  ASSERT_EQ(push_on > 0.0, toward_upper) << "on the limit it would still push further in";
  EXPECT_LT(std::abs(added_torque(contact)), 1e-6 * std::abs(options.approach_gain_N_s_m * push_on));
}

TEST_F(ActiveControllerLimit, AFreeJointDeepInItsMarginLeavesItAtABoundedSpeed) {
  ASSERT_GE(joint, 0);
  // Vanishing control period: the torques are x − B q̇ as they are, undamped
  // by the implicit step. Only the middle tip touches: the index finger is free.
  layout = sim::hand_arm_layout(robot, q, 1e-12);
  const double depth = 0.25;  // rad inside the upper margin
  Eigen::VectorXd q_deep = q;
  q_deep[joint] = dynamics.q_upper()[joint] - (options.limit_margin_rad - depth);
  const double bounded_speed = options.limit_stiffness_N_m_rad * depth / options.limit_damping_N_m_s_rad;
  ASSERT_GT(options.limit_damping_N_m_s_rad, 0.0);
  // Round-off of the projection (and of the vanishing implicit step).
  const double tolerance_N_m = 1e-6 * options.limit_stiffness_N_m_rad * depth;
  control::ActiveControllerOptions no_avoidance = options;
  no_avoidance.limit_stiffness_N_m_rad = 0.0;
  no_avoidance.limit_damping_N_m_s_rad = 0.0;

  // At rest the spring pushes the joint out of the margin with its full torque.
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  dynamics.set_state(q_deep, qdot);
  const core::Contact on_middle = contact_below(touched_surface);
  const double spring = torques(options, on_middle)[joint] - torques(no_avoidance, on_middle)[joint];
  EXPECT_NEAR(spring, -options.limit_stiffness_N_m_rad * depth, tolerance_N_m);

  // Leaving the margin at the bounded speed, the avoidance pushes no more.
  qdot[joint] = -bounded_speed;
  dynamics.set_state(q_deep, qdot);
  EXPECT_NEAR(torques(options, on_middle)[joint] - torques(no_avoidance, on_middle)[joint], 0.0, tolerance_N_m);

  // With the index tip in contact the joint moves a contact row: it keeps its
  // compliance, whatever the limit damping.
  control::ActiveControllerOptions undamped = options;
  undamped.limit_damping_N_m_s_rad = 0.0;
  const core::Contact on_index = contact_below(free_surface);
  EXPECT_NEAR(torques(options, on_index)[joint], torques(undamped, on_index)[joint], tolerance_N_m);

  // With no contact at all (the hand carried onto a surface) nothing is
  // damped while it leaves slower than the release speed.
  ASSERT_LT(bounded_speed, options.limit_release_speed_rad_s);
  Eigen::VectorXd tau_damped(n), tau_undamped(n);
  for (auto [o, tau] : {std::pair{&options, &tau_damped}, std::pair{&undamped, &tau_undamped}}) {
    control::ArmTask arm_task(control::ArmTaskOptions{}, {{dynamics.link_pose(layout.palm_link), {}}},
                              layout.palm_link, layout.first_hand_dof, layout.rest_posture);
    control::ActiveController controller(*o, layout, arm_task);
    controller.compute(dynamics, {}, 0.0, *tau);
  }
  EXPECT_NEAR(tau_damped[joint], tau_undamped[joint], tolerance_N_m);
}

}  // namespace
