// The arm's inverse kinematics and the link-tree queries it relies on, on the
// shipped LWR arm with the Allegro hand on its flange.

#include <gtest/gtest.h>

#include <string>

#include "palpate/sim/arm_ik.hpp"
#include "palpate/sim/compose.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/urdf_loader.hpp"

namespace palpate::sim {
namespace {

constexpr int kArmDofs = 7;

RobotModel arm_and_hand() {
  const std::string robots = std::string(PALPATE_DATA_DIR) + "/robots/";
  return compose_robot(load_urdf(robots + "lwr.urdf"), "lwr_link_7", load_urdf(robots + "allegro.urdf"),
                       Eigen::Isometry3d::Identity());
}

int link_named(const RobotModel& robot, const std::string& name) {
  const std::optional<int> link = robot.find_link(name);
  EXPECT_TRUE(link.has_value()) << name;
  return link.value_or(-1);
}

Eigen::Isometry3d palm_pose(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, const Eigen::VectorXd& q) {
  MultibodyDynamics dynamics(robot, T_world_base, Eigen::Vector3d::Zero());
  dynamics.set_state(q, Eigen::VectorXd::Zero(robot.num_dofs()));
  return dynamics.link_pose(link_named(robot, kPalmLink));
}

TEST(ArmIk, ReachesAPoseTheArmCanTakeFromAnotherSeedAndLeavesTheHandAlone) {
  const RobotModel robot = arm_and_hand();
  ASSERT_EQ(robot.num_dofs(), kArmDofs + 16);
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.translation() = Eigen::Vector3d(-0.6, 0.0, 0.5);
  // The target is where a known posture puts the palm, so it is reachable.
  Eigen::VectorXd q_target = Eigen::VectorXd::Zero(robot.num_dofs());
  q_target.head(kArmDofs) << 0.2, -0.5, 0.1, 1.3, -0.2, 0.7, 0.3;
  const Eigen::Isometry3d target = palm_pose(robot, T_world_base, q_target);

  Eigen::VectorXd seed = Eigen::VectorXd::Zero(robot.num_dofs());
  seed.head(kArmDofs) << 0.0, -0.6, 0.0, 1.4, 0.0, 0.6, 0.0;
  seed.tail(16).setConstant(0.25);
  double position_error_m = -1.0, orientation_error_rad = -1.0;
  const Eigen::VectorXd q = solve_arm_ik(robot, T_world_base, link_named(robot, kPalmLink), target, seed, kArmDofs,
                                         &position_error_m, &orientation_error_rad);
  EXPECT_LT(position_error_m, 1e-4);
  EXPECT_LT(orientation_error_rad, 1e-3);
  // The reported residual is the real one.
  const Eigen::Isometry3d reached = palm_pose(robot, T_world_base, q);
  EXPECT_NEAR((reached.translation() - target.translation()).norm(), position_error_m, 1e-12);
  EXPECT_EQ(q.tail(16), seed.tail(16));
  for (int d = 0; d < kArmDofs; ++d) {
    EXPECT_GE(q[d], robot.dof_joint(d).lower_rad) << d;
    EXPECT_LE(q[d], robot.dof_joint(d).upper_rad) << d;
  }
}

TEST(ArmIk, AnUnreachableTargetIsReportedNotHidden) {
  const RobotModel robot = arm_and_hand();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(3.0, 0.0, 0.0);  // the arm is about 1 m long
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(robot.num_dofs());
  seed[3] = 1.0;
  double position_error_m = 0.0;
  const Eigen::VectorXd q = solve_arm_ik(robot, Eigen::Isometry3d::Identity(), link_named(robot, kPalmLink), target,
                                         seed, kArmDofs, &position_error_m);
  EXPECT_GT(position_error_m, 1.5);
  EXPECT_TRUE(q.allFinite());
}

TEST(RobotModel, InSubtreeFollowsTheParentChain) {
  const RobotModel robot = arm_and_hand();
  const int base = 0, flange = link_named(robot, "lwr_link_7"), palm = link_named(robot, kPalmLink);
  const int index_tip = link_named(robot, "index_link_3"), thumb_tip = link_named(robot, "thumb_link_3");
  const int index_root = link_named(robot, "index_link_0");
  EXPECT_TRUE(in_subtree(robot, palm, palm));  // a link is in its own subtree
  EXPECT_TRUE(in_subtree(robot, index_tip, index_root));
  EXPECT_TRUE(in_subtree(robot, index_tip, palm));
  EXPECT_TRUE(in_subtree(robot, thumb_tip, flange));
  EXPECT_TRUE(in_subtree(robot, palm, base));
  EXPECT_FALSE(in_subtree(robot, thumb_tip, index_root));  // a sibling finger
  EXPECT_FALSE(in_subtree(robot, palm, index_tip));        // the parent is not below its child
  EXPECT_FALSE(in_subtree(robot, flange, palm));
}

}  // namespace
}  // namespace palpate::sim
