// Physical facts of a finger (and a wrist) on its joint limits, with Bullet's
// limit constraints and the active controller in the loop:
// - a finger pressed onto all its limits and then let go (no contact left to
//   hold it) leaves them at the release speed, where the avoidance's spring
//   alone flings the light chain off at several rad/s;
// - a wrist the arm task drives toward its limit is not pressed onto it (the
//   kick when such a load went in one step was seen in a whole run, not here:
//   this scene stays put when the task lets go with or without the fade, so
//   that check only guards against a kick the fade itself would cause);
// - a fast finger braked beyond its effort limits keeps the direction of its
//   torques, scaled as one, instead of being clipped joint by joint.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "palpate/control/active_controller.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/world.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;

class ActiveControllerRelease : public ::testing::Test {
 protected:
  ActiveControllerRelease() {
    // Arm bent forward, palm down; the hand half closed (its rest posture).
    q << 0.0, 0.6, 0.0, -1.2, 0.0, 0.9, 0.0, 0.0, 0.4, 0.4, 0.4, 0.0, 0.4, 0.4, 0.4, 0.0, 0.4, 0.4, 0.4, 0.9, 0.4, 0.4,
        0.4;
    index = dof("index_joint_0");
    wrist = dof("lwr_a6");
  }

  int dof(const std::string& name) const {
    for (int d = 0; d < n; ++d)
      if (robot.dof_joint(d).name == name) return d;
    ADD_FAILURE() << "no joint " << name;
    return 0;
  }

  /// The held arm's task toward T_world_reference (the palm's frame), the given options.
  control::ActiveController controller(const control::ActiveControllerOptions& options,
                                       const Eigen::Isometry3d& T_world_reference) const {
    control::ArmTaskOptions arm;
    arm.stiffness_N_m = 3000.0;
    arm.damping_N_s_m = 300.0;
    arm.rotational_stiffness_N_m_rad = 200.0;
    arm.rotational_damping_N_m_s_rad = 15.0;
    arm.angular_speed_rad_s = 1.0;
    return control::ActiveController(
        options, layout, control::ArmTask(arm, {{T_world_reference, {}}}, layout.palm_link, layout.first_hand_dof, q));
  }

  /// Runs `steps` steps of `c` with no contact; the largest |q̇| of the
  /// joints [first, first + count) seen.
  double run(control::ActiveController& c, sim::World& world, int steps, int first, int count) {
    Eigen::VectorXd tau(n);
    double fastest = 0.0;
    for (int k = 0; k < steps; ++k) {
      dynamics.set_state(world.q(), world.qdot());
      c.compute(dynamics, {}, world.time_s(), tau);
      world.step(tau);
      fastest = std::max(fastest, world.qdot().segment(first, count).cwiseAbs().maxCoeff());
    }
    dynamics.set_state(world.q(), world.qdot());
    return fastest;
  }

  sim::RobotModel robot = sim::test::arm_with_hand();
  int n = robot.num_dofs();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  sim::MultibodyDynamics dynamics{robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81)};
  control::HandArmLayout layout = sim::hand_arm_layout(robot, Eigen::VectorXd::Zero(n), 1e-3);
  control::ActiveControllerOptions options = [] {
    control::ActiveControllerOptions o;
    o.arm_held = true;
    return o;
  }();
  int index = -1, wrist = -1;
};

TEST_F(ActiveControllerRelease, AFingerLetGoOnItsLimitsLeavesThemAtTheReleaseSpeed) {
  layout.rest_posture = q;
  // The index finger turned onto its upper limit and bent back onto its
  // three lower ones: every limit spring at the margin's full depth.
  Eigen::VectorXd q_on_limits = q;
  q_on_limits[index] = dynamics.q_upper()[index];
  for (int d = index + 1; d < index + 4; ++d) q_on_limits[d] = dynamics.q_lower()[d];

  const auto fastest_release = [&](const control::ActiveControllerOptions& o, double& moved_rad) {
    sim::World world(robot, Eigen::Isometry3d::Identity(), sim::WorldOptions{});
    world.set_state(q_on_limits, Eigen::VectorXd::Zero(n));
    dynamics.set_state(world.q(), world.qdot());
    control::ActiveController c = controller(o, dynamics.link_pose(layout.palm_link));
    const double fastest = run(c, world, 500, index, 4);
    moved_rad = (world.q() - q_on_limits).segment(index, 4).cwiseAbs().maxCoeff();
    return fastest;
  };
  double moved_rad = 0.0, moved_unreleased_rad = 0.0;
  const double fastest = fastest_release(options, moved_rad);
  control::ActiveControllerOptions unreleased = options;
  unreleased.limit_release_speed_rad_s = 1e6;
  const double fastest_unreleased = fastest_release(unreleased, moved_unreleased_rad);
  std::printf("fastest index joint leaving its limits: %.2f rad/s (%.2f without the release damping); moved %.3f rad "
              "in 0.5 s\n",
              fastest, fastest_unreleased, moved_rad);
  EXPECT_GT(fastest_unreleased, 5.0);
  EXPECT_LT(fastest, 2.0 * options.limit_release_speed_rad_s);
  // The finger is not held on its limits: it leaves them.
  EXPECT_GT(moved_rad, 0.1);
}

TEST_F(ActiveControllerRelease, AWristDrivenTowardItsLimitIsNotPressedOntoItAndStaysWhenLetGo) {
  layout.rest_posture = q;
  Eigen::VectorXd q_near = q;
  q_near[wrist] = dynamics.q_upper()[wrist] - 0.3;
  sim::World world(robot, Eigen::Isometry3d::Identity(), sim::WorldOptions{});
  world.set_state(q_near, Eigen::VectorXd::Zero(n));
  dynamics.set_state(world.q(), world.qdot());

  // A reference the wrist would reach 0.3 rad beyond its limit: the task
  // turns it onto the limit and keeps asking for more.
  Eigen::VectorXd q_beyond = q_near;
  q_beyond[wrist] += 0.6;
  dynamics.set_state(q_beyond, Eigen::VectorXd::Zero(n));
  const Eigen::Isometry3d T_world_beyond = dynamics.link_pose(layout.palm_link);
  dynamics.set_state(world.q(), world.qdot());
  control::ActiveController driving = controller(options, T_world_beyond);
  Eigen::VectorXd tau(n), g(n);
  run(driving, world, 100, wrist, 1);
  driving.compute(dynamics, {}, world.time_s(), tau);
  dynamics.gravity_torques(g);
  const double driving_start_N_m = tau[wrist] - g[wrist];
  ASSERT_GT(driving_start_N_m, 0.02) << "the task turns the wrist toward its limit";
  ASSERT_GT(dynamics.q_upper()[wrist] - world.q()[wrist], control::ArmTaskOptions{}.limit_fade_rad);
  run(driving, world, 1500, wrist, 1);
  const double room_rad = dynamics.q_upper()[wrist] - world.q()[wrist];
  // The task's torque fades near the limit: the wrist comes to it without
  // being pressed onto it.
  ASSERT_LT(room_rad, control::ArmTaskOptions{}.limit_fade_rad) << "the wrist came near its limit";
  EXPECT_GT(room_rad, 0.0) << "and stopped short of it";
  driving.compute(dynamics, {}, world.time_s(), tau);
  dynamics.gravity_torques(g);
  std::printf("wrist torque toward its limit: %.4f N·m driving it, %.4f N·m %.4f rad short of it\n", driving_start_N_m,
              tau[wrist] - g[wrist], room_rad);
  EXPECT_LE(tau[wrist] - g[wrist], 0.25 * driving_start_N_m) << "little torque drives the wrist onto its limit";

  // The task lets go (its reference where the palm is now): the wrist stays,
  // not kicked off its limit by the constraint's reaction.
  control::ActiveController letting_go = controller(options, dynamics.link_pose(layout.palm_link));
  const double fastest = run(letting_go, world, 100, wrist, 1);
  std::printf("fastest wrist turn after letting go: %.3f rad/s\n", fastest);
  EXPECT_LT(fastest, 0.05);
}

TEST_F(ActiveControllerRelease, AFingerBrakedBeyondItsEffortLimitsKeepsTheDirectionOfItsTorques) {
  // The same robot with a hundred times the efforts: its torques are the unlimited ones.
  sim::RobotModel strong_robot = robot;
  for (sim::JointInfo& joint : strong_robot.joints) joint.effort_N_m *= 100.0;
  sim::MultibodyDynamics strong{strong_robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81)};
  layout.rest_posture = q;

  // The index finger flung at 8 rad/s while the middle tip touches a wall:
  // its approach brakes it within the step.
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  qdot.segment(index + 1, 3).setConstant(8.0);
  dynamics.set_state(q, qdot);
  strong.set_state(q, qdot);
  core::Contact contact;
  contact.link = *robot.find_link("middle_tip");
  contact.position = dynamics.link_pose(contact.link).translation();
  contact.normal = Eigen::Vector3d::UnitZ();
  contact.force_N = 0.5;

  Eigen::VectorXd tau(n), tau_strong(n), g(n);
  const Eigen::Isometry3d T_world_palm = dynamics.link_pose(layout.palm_link);
  controller(options, T_world_palm).compute(dynamics, std::span(&contact, 1), 0.0, tau);
  controller(options, T_world_palm).compute(strong, std::span(&contact, 1), 0.0, tau_strong);
  dynamics.gravity_torques(g);

  const Eigen::VectorXd limited = (tau - g).segment(index, 4), unlimited = (tau_strong - g).segment(index, 4);
  const Eigen::VectorXd effort = dynamics.effort_limit().segment(index, 4);
  const double above_effort = (tau.segment(index, 4).cwiseAbs() - effort).maxCoeff();
  ASSERT_GT((tau_strong.segment(index, 4).cwiseAbs() - effort).maxCoeff(), 0.0) << "the braking exceeds the limits";
  EXPECT_LE(above_effort, 1e-9);
  EXPECT_GT(above_effort, -1e-9) << "one joint at its limit";
  // Scaled as one: parallel to the unlimited torques, shorter.
  EXPECT_NEAR(limited.normalized().dot(unlimited.normalized()), 1.0, 1e-9);
  EXPECT_LT(limited.norm(), unlimited.norm());
}

}  // namespace
