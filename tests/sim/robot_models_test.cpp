// The shipped robots: sizes, skin, masses and published kinematic landmarks.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "palpate/core/input_error.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace palpate::sim {
namespace {

using test::robot_file;

double total_mass(const RobotModel& model) {
  return std::accumulate(model.links.begin(), model.links.end(), 0.0,
                         [](double sum, const LinkInfo& link) { return sum + link.inertia.mass_kg; });
}

Eigen::Vector3d position_in_palm(const MultibodyDynamics& dynamics, const std::string& link) {
  const Eigen::Isometry3d T_world_palm = dynamics.link_pose(*dynamics.find_link("palm"));
  return T_world_palm.inverse() * dynamics.link_pose(*dynamics.find_link(link)).translation();
}

TEST(RobotModels, DegreesOfFreedom) {
  EXPECT_EQ(load_urdf(robot_file("lwr.urdf")).num_dofs(), 7);
  EXPECT_EQ(load_urdf(robot_file("allegro.urdf")).num_dofs(), 16);
  EXPECT_EQ(load_urdf(robot_file("allegro-released.urdf")).num_dofs(), 16);
  EXPECT_EQ(load_urdf(robot_file("allegro-5finger.urdf")).num_dofs(), 20);
  EXPECT_EQ(test::arm_with_hand().num_dofs(), 23);
  EXPECT_EQ(test::arm_with_hand("allegro-5finger.urdf").num_dofs(), 27);
}

TEST(RobotModels, HandIsTactileArmIsNot) {
  const RobotModel robot = test::arm_with_hand();
  const int first_hand_link = *robot.find_link("hand_root");
  for (int i = 0; i < robot.num_links(); ++i) EXPECT_EQ(robot.links[i].tactile, i >= first_hand_link) << robot.links[i].name;
}

TEST(RobotModels, Masses) {
  // The public specifications: 0.955 kg from the Allegro link masses; LWR links 1–7 12.42 kg (+ 1.21 kg base).
  EXPECT_NEAR(total_mass(load_urdf(robot_file("allegro.urdf"))), 0.955, 0.001);
  EXPECT_NEAR(total_mass(load_urdf(robot_file("lwr.urdf"))), 13.63, 0.01);
  // A fourth finger (0.1388 kg) and a wider palm.
  EXPECT_GT(total_mass(load_urdf(robot_file("allegro-5finger.urdf"))), 0.955 + 0.1388);
}

TEST(RobotModels, ComposeOrdersArmThenHand) {
  const RobotModel arm = load_urdf(robot_file("lwr.urdf"));
  const RobotModel robot = test::arm_with_hand();
  EXPECT_EQ(robot.dof_joint(0).name, "lwr_a1");
  EXPECT_EQ(robot.dof_joint(6).name, "lwr_a6");
  EXPECT_EQ(robot.dof_joint(7).name, "index_joint_0");
  EXPECT_EQ(robot.dof_joint(22).name, "thumb_joint_3");
  EXPECT_EQ(robot.links[*robot.find_link("hand_root")].parent, *robot.find_link("lwr_link_7"));
  for (int j = 0; j < static_cast<int>(robot.joints.size()); ++j) {
    EXPECT_EQ(robot.joints[j].child_link, j + 1);
    EXPECT_LT(robot.joints[j].parent_link, robot.joints[j].child_link);
    if (robot.joints[j].dof >= 0) {
      EXPECT_EQ(robot.dof_joints[robot.joints[j].dof], j);
    }
  }
  EXPECT_THROW((void)compose_robot(arm, "no_such_link", arm, Eigen::Isometry3d::Identity()), core::InputError);
  EXPECT_THROW((void)compose_robot(arm, "lwr_link_7", arm, Eigen::Isometry3d::Identity()), core::InputError);
}

TEST(RobotModels, ReleasedHandBendsBothWays) {
  const RobotModel hand = load_urdf(robot_file("allegro.urdf"));
  const RobotModel released = load_urdf(robot_file("allegro-released.urdf"));
  for (int d = 0; d < hand.num_dofs(); ++d) {
    const JointInfo& original = hand.dof_joint(d);
    const JointInfo& free = released.dof_joint(d);
    const bool flexion = (d % 4 != 0) && !(d >= 12 && d <= 13);
    if (flexion) {
      EXPECT_DOUBLE_EQ(free.lower_rad, -free.upper_rad) << free.name;
      EXPECT_DOUBLE_EQ(free.upper_rad, std::max(-original.lower_rad, original.upper_rad)) << free.name;
      EXPECT_LT(free.lower_rad, -1.6) << free.name;
    } else {
      EXPECT_EQ(free.lower_rad, original.lower_rad) << free.name;
      EXPECT_EQ(free.upper_rad, original.upper_rad) << free.name;
    }
  }
}

TEST(RobotModels, ArmFlangeHeight) {
  const MultibodyDynamics arm(load_urdf(robot_file("lwr.urdf")), Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero());
  const Eigen::Vector3d flange = arm.link_pose(*arm.find_link("lwr_link_7")).translation();
  EXPECT_NEAR((flange - Eigen::Vector3d(0, 0, 1.1785)).norm(), 0.0, 1e-12);
}

TEST(RobotModels, HandLandmarksFromPublishedKinematics) {
  MultibodyDynamics hand(load_urdf(robot_file("allegro.urdf")), Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(16);
  hand.set_state(q, q);
  // The Allegro's published fingertip-sphere centres with straight fingers, palm frame.
  EXPECT_LT((position_in_palm(hand, "index_tip") - Eigen::Vector3d(0, 0.0553, 0.1334)).norm(), 2e-4);
  EXPECT_LT((position_in_palm(hand, "middle_tip") - Eigen::Vector3d(0, 0, 0.1362)).norm(), 1e-9);
  EXPECT_LT((position_in_palm(hand, "ring_tip") - Eigen::Vector3d(0, -0.0553, 0.1334)).norm(), 2e-4);
  // The palm frame is 0.095 m above the mount face.
  EXPECT_LT((hand.link_pose(*hand.find_link("palm")).translation() - Eigen::Vector3d(0, 0, 0.095)).norm(), 1e-12);
  // Thumb j13 origin, and the thumb tip in opposition at j12 = 1.2.
  EXPECT_LT((position_in_palm(hand, "thumb_link_1") - Eigen::Vector3d(-0.0132, 0.0567, -0.0764)).norm(), 2e-4);
  q[12] = 1.2;
  hand.set_state(q, Eigen::VectorXd::Zero(16));
  EXPECT_LT((position_in_palm(hand, "thumb_tip") - Eigen::Vector3d(0.1246, 0.0670, -0.0773)).norm(), 3e-4);
}

TEST(RobotModels, LittleFingerContinuesTheRow) {
  MultibodyDynamics hand(load_urdf(robot_file("allegro-5finger.urdf")), Eigen::Isometry3d::Identity(),
                         Eigen::Vector3d::Zero());
  const Eigen::Vector3d little = position_in_palm(hand, "little_tip");
  const Eigen::Vector3d ring = position_in_palm(hand, "ring_tip");
  // Rolled 10° outward from y = −0.087: the tip leans further toward −y than the ring's.
  EXPECT_NEAR(little.y(), -0.087 - std::sin(0.174533) * (0.1362 - 0.0007), 1e-4);
  EXPECT_LT(little.y(), ring.y() - 0.04);
}

}  // namespace
}  // namespace palpate::sim
