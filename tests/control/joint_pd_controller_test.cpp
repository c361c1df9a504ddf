// The compliant baselines apply exactly the gains of the thesis' Table 4.2,
// with the damping evaluated at the end-of-step velocity.

#include "palpate/control/joint_pd_controller.hpp"

#include <gtest/gtest.h>

#include "palpate/control/controller_factory.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;

TEST(JointPdController, TableFourTwoGains) {
  EXPECT_EQ(control::JointPdOptions::low_compliance().p_gain, 0.05);
  EXPECT_EQ(control::JointPdOptions::low_compliance().d_gain, 0.01);
  EXPECT_EQ(control::JointPdOptions::high_compliance().p_gain, 0.005);
  EXPECT_EQ(control::JointPdOptions::high_compliance().d_gain, 0.01);
}

TEST(JointPdController, HandTorqueIsPdOnTheEndOfStepVelocity) {
  const sim::RobotModel robot = sim::test::arm_with_hand();
  sim::MultibodyDynamics dynamics(robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81));
  const int n = robot.num_dofs();
  Eigen::VectorXd rest = Eigen::VectorXd::Zero(n);
  rest.segment(7, 16).setConstant(0.3);
  rest[1] = 0.5;
  rest[3] = -1.0;
  const control::HandArmLayout layout = sim::hand_arm_layout(robot, rest, 1e-3);
  ASSERT_EQ(layout.first_hand_dof, 7);

  for (const char* name : {"low-compliance", "high-compliance"}) {
    SCOPED_TRACE(name);
    const control::JointPdOptions gains = std::string(name) == "low-compliance"
                                              ? control::JointPdOptions::low_compliance()
                                              : control::JointPdOptions::high_compliance();
    // The palm's current frame as the only reference: the arm task adds no
    // stiffness torque, and its damping acts on the arm's joints only.
    Eigen::VectorXd q = rest;
    q.segment(7, 16) += 0.1 * Eigen::VectorXd::LinSpaced(16, -1.0, 1.0);
    Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
    qdot.segment(7, 16) = 0.2 * Eigen::VectorXd::LinSpaced(16, 1.0, -1.0);
    dynamics.set_state(q, qdot);
    auto controller = control::make_controller(name, {}, layout, {{dynamics.link_pose(layout.palm_link), {}}});

    Eigen::VectorXd tau(n), g(n);
    controller->compute(dynamics, {}, 0.0, tau);
    dynamics.gravity_torques(g);
    Eigen::MatrixXd M_inv(n, n);
    dynamics.inverse_mass_matrix(M_inv);
    // Only the hand moves and the arm's reference is where the palm is, so
    // the arm's torques are gravity's and the damping of the arm task.
    const Eigen::VectorXd y = tau - g;
    const Eigen::VectorXd qdot_next = qdot + 1e-3 * M_inv * y;
    const Eigen::VectorXd expected_hand =
        gains.p_gain * (rest.segment(7, 16) - q.segment(7, 16)) - gains.d_gain * qdot_next.segment(7, 16);
    EXPECT_LT((y.segment(7, 16) - expected_hand).cwiseAbs().maxCoeff(), 1e-12);
  }
}

}  // namespace
