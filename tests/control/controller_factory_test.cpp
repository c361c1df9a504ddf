// Controllers by name, and the errors a scene's controller block can cause.

#include "palpate/control/controller_factory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "palpate/core/input_error.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;
using ::testing::HasSubstr;

std::string error_of(const std::string& name, const std::map<std::string, std::string>& parameters,
                     bool with_references = true) {
  const sim::RobotModel robot = sim::test::arm_with_hand();
  const control::HandArmLayout layout =
      sim::hand_arm_layout(robot, Eigen::VectorXd::Zero(robot.num_dofs()), 1e-3);
  std::vector<control::ArmReference> references;
  if (with_references) references.push_back({});
  try {
    (void)control::make_controller(name, parameters, layout, references);
  } catch (const core::InputError& error) {
    return error.what();
  }
  return "";
}

TEST(ControllerFactory, MakesEveryNamedController) {
  for (const std::string& name : control::controller_names()) EXPECT_EQ(error_of(name, {{"f_d", "0.4"}}), "") << name;
}

TEST(ControllerFactory, RejectsBadNamesParametersAndMissingReferences) {
  EXPECT_THAT(error_of("passive", {}), HasSubstr("unknown controller (controllers: active, low-compliance"));
  EXPECT_THAT(error_of("active", {{"f_D", "0.5"}}), HasSubstr("f_D: unknown controller parameter"));
  EXPECT_THAT(error_of("active", {{"f_d", "0"}}), HasSubstr("f_d: must be > 0"));
  EXPECT_THAT(error_of("active", {{"f_d", "-0.5"}}), HasSubstr("f_d: must be > 0"));
  EXPECT_THAT(error_of("active", {{"f_d", "half"}}), HasSubstr("f_d: 'half' is not a number"));
  EXPECT_THAT(error_of("active", {{"approach_gain_N_s_m", "-1"}}), HasSubstr("approach_gain_N_s_m: must be > 0"));
  EXPECT_THAT(error_of("low-compliance", {{"arm_stiffness_N_m", "-5"}}), HasSubstr("arm_stiffness_N_m: must be > 0"));
  EXPECT_THAT(error_of("active", {{"arm_held", "2"}}), HasSubstr("arm_held: must be 0 or 1"));
  EXPECT_THAT(error_of("active", {{"limit_damping_N_m_s_rad", "-1"}}),
              HasSubstr("limit_damping_N_m_s_rad: must be >= 0"));
  EXPECT_THAT(error_of("active", {{"limit_release_speed_rad_s", "0"}}),
              HasSubstr("limit_release_speed_rad_s: must be > 0"));
  EXPECT_THAT(error_of("active", {{"arm_force_limit_N", "-1"}}), HasSubstr("arm_force_limit_N: must be >= 0"));
  EXPECT_THAT(error_of("low-compliance", {{"arm_held_force_limit_N", "-0.1"}}),
              HasSubstr("arm_held_force_limit_N: must be >= 0"));
  EXPECT_THAT(error_of("high-compliance", {{"arm_force_admittance_m_s_N", "0"}}),
              HasSubstr("arm_force_admittance_m_s_N: must be > 0"));
  EXPECT_THAT(error_of("high-compliance", {}, false), HasSubstr("needs reference frames"));
}

TEST(ControllerFactory, TheHeldLimitFollowsTheForceTargetUnlessTheSceneSetsIt) {
  // The palm (a held contact: no hand joint moves it) pressed at 0.5 N, over
  // 1.2 f_d with f_d = 0.3 N, under it with the default 0.5 N or a limit of 0.7 N.
  const sim::RobotModel robot = sim::test::arm_with_hand();
  const int n = robot.num_dofs();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  q[1] = 0.5;
  q[3] = -1.0;
  sim::MultibodyDynamics dynamics(robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81));
  dynamics.set_state(q, Eigen::VectorXd::Zero(n));
  const control::HandArmLayout layout = sim::hand_arm_layout(robot, q, 1e-3);
  core::Contact palm;
  palm.link = layout.palm_link;
  palm.position = dynamics.link_pose(palm.link).translation();
  palm.normal = Eigen::Vector3d::UnitX();
  palm.force_N = 0.5;
  const auto yields = [&](const std::map<std::string, std::string>& parameters) {
    const std::unique_ptr<control::Controller> controller =
        control::make_controller("active", parameters, layout, {{dynamics.link_pose(layout.palm_link), {}}});
    Eigen::VectorXd tau(n);
    for (int tick = 0; tick < 3; ++tick) controller->compute(dynamics, std::span(&palm, 1), 1e-3 * tick, tau);
    return controller->arm_events().size();
  };
  EXPECT_EQ(yields({{"f_d", "0.3"}}), 1u);
  EXPECT_EQ(yields({}), 0u);
  EXPECT_EQ(yields({{"f_d", "0.3"}, {"arm_held_force_limit_N", "0.7"}}), 0u);
}

}  // namespace
