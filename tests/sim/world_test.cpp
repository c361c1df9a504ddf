// The world's actuation stage: torque limits, implicit joint damping, joint
// limits and joint friction, on a one-link pendulum with known answers; the
// skin's strike, of a point and of a face.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "palpate/core/input_error.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/world.hpp"
#include "sim_test_robots.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::sim {
namespace {

WorldOptions without_gravity() {
  WorldOptions options;
  options.gravity_m_s2.setZero();
  return options;
}

/// M of the pendulum (1 × 1), from the controller model.
double pendulum_inertia(const RobotModel& model) {
  const MultibodyDynamics dynamics(model, Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::MatrixXd M_inv(1, 1);
  dynamics.inverse_mass_matrix(M_inv);
  return 1.0 / M_inv(0, 0);
}

TEST(World, ImplicitDampingDecaysExactlyAndStaysStable) {
  // Backward Euler gives q̇_k = q̇_0 / (1 + dt·d/M)^k, also where explicit
  // damping (factor 1 − dt·d/M) would diverge.
  for (const double ratio : {0.01, 5.0}) {
    const RobotModel probe = parse_urdf(test::pendulum_urdf(), "pendulum.urdf");
    const double M = pendulum_inertia(probe);
    const double damping = ratio * M / 1e-3;
    const RobotModel model = parse_urdf(
        test::pendulum_urdf("<dynamics damping=\"" + std::to_string(damping) + "\" friction=\"0\"/>"), "pendulum.urdf");
    World world(model, Eigen::Isometry3d::Identity(), without_gravity());
    world.set_state(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 1.0));
    const Eigen::VectorXd no_torque = Eigen::VectorXd::Zero(1);
    for (int k = 1; k <= 100; ++k) {
      world.step(no_torque);
      const double expected = std::pow(1.0 + ratio * model.dof_joint(0).damping_N_m_s / damping, -k);
      ASSERT_NEAR(world.qdot()[0], expected, 1e-6 * expected + 1e-300) << "ratio " << ratio << " step " << k;
    }
  }
}

/// A 1 cm sphere (or a cube of 2 cm, face down) of 0.3 kg, 0.1 m from a
/// hinge about y, swung at 0.02 m/s onto a static box 1 mm below it: a finger
/// that the arm drives into the object at its speed (Exp 2's entry). The
/// contact force of each step.
std::vector<double> strike_forces(const WorldOptions& options,
                                  const std::string& geometry = R"(<sphere radius="0.01"/>)") {
  const RobotModel model = parse_urdf(R"(<?xml version="1.0"?>
<robot name="tip">
  <link name="base"/>
  <link name="tip">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.3"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><origin xyz="0.1 0 0"/><geometry>)" + geometry + R"(</geometry></collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/><child link="tip"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="10"/>
  </joint>
</robot>)",
                                      "tip.urdf");
  World world(model, Eigen::Isometry3d::Identity(), options);
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  T_world_box.translation() = Eigen::Vector3d(0.1, 0.0, 1.0 - 0.011 - 0.05);
  world.add_static_box(T_world_box, Eigen::Vector3d(0.1, 0.1, 0.1));
  world.set_state(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 0.02 / 0.1));
  std::vector<double> forces_N;
  Eigen::VectorXd per_link(model.num_links());
  for (int k = 0; k < 100; ++k) {
    world.step(Eigen::VectorXd::Zero(1));
    world.contact_normal_forces(per_link);
    forces_N.push_back(per_link[1]);
  }
  return forces_N;
}

TEST(World, SkinSpreadsAStrikeOverSeveralSteps) {
  // A rigid contact stops the sphere within one step, and the step's impulse
  // reads as a spike; the skin's spring and damper pass the same impulse over
  // several steps, at a fraction of the peak.
  const auto strike = [](const WorldOptions& options) {
    struct {
      double impulse_N_s = 0.0, peak_N = 0.0;
      int steps = 0;
    } strike;
    for (const double force : strike_forces(options)) {
      strike.impulse_N_s += force * options.time_step_s;
      strike.peak_N = std::max(strike.peak_N, force);
      strike.steps += force > 0.01;
    }
    return strike;
  };
  WorldOptions rigid_options = without_gravity();
  rigid_options.skin_stiffness_N_m = 0.0;
  const auto rigid = strike(rigid_options);
  const auto skin = strike(without_gravity());
  std::printf("rigid: %.3g N·s, peak %.2f N over %d steps; skin: %.3g N·s, peak %.2f N over %d steps\n",
              rigid.impulse_N_s, rigid.peak_N, rigid.steps, skin.impulse_N_s, skin.peak_N, skin.steps);
  EXPECT_GT(rigid.peak_N * 1e-3, 0.8 * rigid.impulse_N_s);
  EXPECT_GE(skin.steps, 3);
  EXPECT_LT(skin.peak_N, 0.5 * rigid.peak_N);
  EXPECT_NEAR(skin.impulse_N_s, rigid.impulse_N_s, 0.1 * rigid.impulse_N_s);
  // Both at least stop the sphere: m·v.
  EXPECT_GT(skin.impulse_N_s, 0.3 * 0.02);
}

TEST(World, AFaceStrikesAsOnePointDoes) {
  // A face meeting a surface flat is up to four manifold points; the skin is
  // one spring and damper shared among them, so the face strikes as the
  // sphere's one point does instead of four times as stiff and as damped.
  const auto peak_N = [](const std::vector<double>& forces_N) {
    return *std::max_element(forces_N.begin(), forces_N.end());
  };
  const double sphere = peak_N(strike_forces(without_gravity()));
  const double face = peak_N(strike_forces(without_gravity(), R"(<box size="0.02 0.02 0.02"/>)"));
  EXPECT_NEAR(face, sphere, 0.2 * sphere) << "sphere " << sphere << " N, face " << face << " N";
}

TEST(World, JointLimitStopsTheJoint) {
  const RobotModel model = parse_urdf(test::pendulum_urdf(), "pendulum.urdf");
  World world(model, Eigen::Isometry3d::Identity(), without_gravity());
  const Eigen::VectorXd push = Eigen::VectorXd::Constant(1, 1.0);
  for (int k = 0; k < 2000; ++k) world.step(push);
  EXPECT_NEAR(world.q()[0], model.dof_joint(0).upper_rad, 0.01);
  EXPECT_NEAR(world.qdot()[0], 0.0, 0.01);
}

TEST(World, CoulombFrictionHoldsBelowAndSlipsAbove) {
  const double friction = 0.05;
  const RobotModel model = parse_urdf(
      test::pendulum_urdf("<dynamics damping=\"0\" friction=\"" + std::to_string(friction) + "\"/>"), "pendulum.urdf");
  const double M = pendulum_inertia(model);
  {
    World world(model, Eigen::Isometry3d::Identity(), without_gravity());
    for (int k = 0; k < 500; ++k) world.step(Eigen::VectorXd::Constant(1, 0.8 * friction));
    EXPECT_LT(std::abs(world.q()[0]), 1e-6);
  }
  {
    World world(model, Eigen::Isometry3d::Identity(), without_gravity());
    const double torque = 2.0 * friction;
    for (int k = 0; k < 200; ++k) world.step(Eigen::VectorXd::Constant(1, torque));
    // Sliding friction opposes with its full value: q̈ = (τ − f) / M.
    EXPECT_NEAR(world.qdot()[0], (torque - friction) / M * world.time_s(), 0.02 * (torque - friction) / M * world.time_s());
  }
}

TEST(World, TorquesAreClampedToTheEffortLimit) {
  const RobotModel model = parse_urdf(test::pendulum_urdf(), "pendulum.urdf");
  World world(model, Eigen::Isometry3d::Identity(), without_gravity());
  world.step(Eigen::VectorXd::Constant(1, -1e4));
  EXPECT_DOUBLE_EQ(world.applied_torques()[0], -model.dof_joint(0).effort_N_m);
  EXPECT_DOUBLE_EQ(world.time_s(), 1e-3);
  EXPECT_THROW(world.step(Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(World, StartsAtZeroClampedIntoTheLimits) {
  const RobotModel hand = load_urdf(test::robot_file("allegro.urdf"));
  World world(hand, Eigen::Isometry3d::Identity(), WorldOptions{});
  EXPECT_DOUBLE_EQ(world.q()[12], hand.dof_joint(12).lower_rad);  // thumb rotation: [0.263, 1.396]
  EXPECT_DOUBLE_EQ(world.q()[0], 0.0);
}

TEST(World, MeshColliderPushesOnStaticBox) {
  // A link colliding through the convex hull of a 2 cm cube mesh, 0.2 m from
  // the hinge, pressed by a hinge torque onto a static box: the normal force
  // balances the torque, F ≈ τ / 0.2 m (the lever spans 0.19–0.21 m).
  const std::filesystem::path dir = palpate::testing::fresh_test_dir();
  test::write_file(dir, "cube.obj",
                   "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                   "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                   "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
  std::string urdf = test::pendulum_urdf();
  urdf.replace(urdf.find("<collision>"), urdf.find("</collision>") - urdf.find("<collision>"),
               R"(<collision><origin xyz="0.2 0 0"/><geometry><mesh filename="cube.obj" scale="0.01 0.01 0.01"/></geometry>)");
  urdf.replace(urdf.find(R"(rpy="0 0 0.2")"), 13, R"(rpy="0 0 0")");
  const RobotModel model = parse_urdf(urdf, dir / "pendulum.urdf");
  // Frictionless: under the skin's compliance the cube creeps along the box
  // by micrometres and static friction then carries part of the torque
  // (0.452 N measured with μ = 1, against 0.476 N rigid or frictionless).
  WorldOptions options = without_gravity();
  options.friction_coefficient = 0.0;
  World world(model, Eigen::Isometry3d::Identity(), options);
  // The hull's bottom (with its 1 mm margin) at z = 1 − 0.011; the box top 0.5 mm below.
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  T_world_box.translation() = Eigen::Vector3d(0.2, 0.0, 1.0 - 0.0115 - 0.05);
  world.add_static_box(T_world_box, Eigen::Vector3d(0.1, 0.1, 0.1));
  const double torque = 0.1;
  Eigen::VectorXd forces(model.num_links());
  double force_N = 0.0;
  for (int k = 0; k < 1000; ++k) {
    world.step(Eigen::VectorXd::Constant(1, torque));
    world.contact_normal_forces(forces);
    force_N = forces[1];
  }
  EXPECT_GT(force_N, torque / 0.21);
  EXPECT_LT(force_N, torque / 0.19);
  EXPECT_NEAR(world.qdot()[0], 0.0, 1e-3);
}

TEST(World, OptionsNameTheBadField) {
  WorldOptions options;
  options.time_step_s = 0.0;
  EXPECT_THAT([&] { options.validate(); }, ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("time_step_s")));
  options = WorldOptions{};
  options.contact_erp = 1.5;
  EXPECT_THAT([&] { options.validate(); }, ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("contact_erp")));
  options = WorldOptions{};
  options.skin_damping_N_s_m = -1.0;
  EXPECT_THAT([&] { options.validate(); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("skin_damping_N_s_m")));
  options = WorldOptions{};
  options.collision_margin_m = -1.0;
  EXPECT_THROW(World(parse_urdf(test::pendulum_urdf(), "p.urdf"), Eigen::Isometry3d::Identity(), options),
               core::InputError);
}

}  // namespace
}  // namespace palpate::sim
