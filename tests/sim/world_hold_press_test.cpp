// Physical facts of the world with the controller's dynamics in the loop:
// gravity compensation holds the robot still, and a Jacobian-transpose push
// produces the commanded contact force.

#include <gtest/gtest.h>

#include <cstdio>

#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/world.hpp"
#include "sim_test_robots.hpp"

namespace palpate::sim {
namespace {

constexpr const char* kTips[] = {"index_tip", "middle_tip", "ring_tip", "thumb_tip"};

TEST(WorldHoldPress, GravityCompensationHoldsArmAndHandStill) {
  const RobotModel robot = test::arm_with_hand();
  const Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  WorldOptions options;
  World world(robot, T_world_base, options);
  MultibodyDynamics dynamics(robot, T_world_base, options.gravity_m_s2);
  const int n = robot.num_dofs();
  // Arm bent forward (its heaviest gravity load), fingers slightly bent.
  Eigen::VectorXd q(n);
  q << 0.3, 0.6, -0.2, -1.1, 0.4, 0.9, 0.2,  // arm
      0.1, 0.3, 0.3, 0.3,                    // index
      0.0, 0.3, 0.3, 0.3,                    // middle
      -0.1, 0.3, 0.3, 0.3,                   // ring
      0.9, 0.3, 0.3, 0.3;                    // thumb
  world.set_state(q, Eigen::VectorXd::Zero(n));
  dynamics.set_state(world.q(), world.qdot());
  std::vector<Eigen::Vector3d> start;
  for (const char* tip : kTips) start.push_back(dynamics.link_pose(*dynamics.find_link(tip)).translation());

  Eigen::VectorXd tau(n);
  for (int k = 0; k < 5000; ++k) {
    dynamics.set_state(world.q(), world.qdot());
    dynamics.gravity_torques(tau);
    world.step(tau);
  }
  dynamics.set_state(world.q(), world.qdot());
  double drift_m = 0.0;
  for (size_t i = 0; i < start.size(); ++i)
    drift_m = std::max(drift_m, (dynamics.link_pose(*dynamics.find_link(kTips[i])).translation() - start[i]).norm());
  std::printf("fingertip drift over %.1f s of gravity compensation: %.3g m\n", world.time_s(), drift_m);
  EXPECT_LT(drift_m, 1e-3);
  EXPECT_DOUBLE_EQ(world.time_s(), 5.0);
}

TEST(WorldHoldPress, FingertipPushGivesTheCommandedNormalForce) {
  // The hand alone on a fixed base, palm facing down (palm +x → world −z,
  // fingers along world +x), the index fingertip 1 mm above a static box.
  const RobotModel hand = load_urdf(test::robot_file("allegro.urdf"));
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear().col(0) = Eigen::Vector3d(0, 0, -1);
  T_world_base.linear().col(1) = Eigen::Vector3d(0, 1, 0);
  T_world_base.linear().col(2) = Eigen::Vector3d(1, 0, 0);
  T_world_base.translation() = Eigen::Vector3d(0, 0, 0.3);
  WorldOptions options;
  World world(hand, T_world_base, options);
  MultibodyDynamics dynamics(hand, T_world_base, options.gravity_m_s2);
  const int n = hand.num_dofs();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  q.segment<3>(1).setConstant(0.25);  // index flexion: the index tip is the lowest point
  q[12] = hand.dof_joint(12).lower_rad;
  world.set_state(q, Eigen::VectorXd::Zero(n));
  dynamics.set_state(world.q(), world.qdot());

  const int tip = *dynamics.find_link("index_tip");
  const double radius = 0.012;
  const Eigen::Vector3d tip_start = dynamics.link_pose(tip).translation();
  const Eigen::Vector3d normal(0, 0, 1);  // the box's top face, out of the box
  const Eigen::Vector3d box_size(0.04, 0.03, 0.02);
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  T_world_box.translation() = tip_start - (radius + 0.001 + 0.5 * box_size.z()) * normal;
  world.add_static_box(T_world_box, box_size);

  const double desired_force_N = 0.5;
  Eigen::VectorXd tau(n), forces(hand.num_links());
  Eigen::Matrix3Xd J(3, n);
  double force_sum_N = 0.0, other_links_N = 0.0;
  int samples = 0;
  for (int k = 0; k < 2000; ++k) {
    dynamics.set_state(world.q(), world.qdot());
    dynamics.gravity_torques(tau);
    const Eigen::Vector3d contact = dynamics.link_pose(tip).translation() - radius * normal;
    dynamics.point_jacobian(tip, contact, J);
    tau += J.transpose() * (-normal * desired_force_N);
    world.step(tau);
    if (k >= 1500) {
      world.contact_normal_forces(forces);
      force_sum_N += forces[tip];
      other_links_N += forces.sum() - forces[tip];
      ++samples;
    }
  }
  const double force_N = force_sum_N / samples;
  std::printf("pressed fingertip: mean normal force %.4f N over the last %d steps (other links %.3g N)\n", force_N,
              samples, other_links_N / samples);
  EXPECT_NEAR(force_N, desired_force_N, 0.05);
  EXPECT_EQ(other_links_N, 0.0);
}

}  // namespace
}  // namespace palpate::sim
