// control::Dynamics from the multibody, checked against finite differences,
// analytic answers and Bullet's own forward dynamics.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>
#include <string>

#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/world.hpp"
#include "sim_test_robots.hpp"

namespace palpate::sim {
namespace {

/// q uniform within the limits, kept 0.05 rad away from them.
Eigen::VectorXd random_posture(const control::Dynamics& dynamics, std::mt19937_64& rng) {
  Eigen::VectorXd q(dynamics.n());
  for (int d = 0; d < dynamics.n(); ++d)
    q[d] = std::uniform_real_distribution<double>(dynamics.q_lower()[d] + 0.05, dynamics.q_upper()[d] - 0.05)(rng);
  return q;
}

Eigen::Isometry3d some_base_pose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  return T;
}

TEST(MultibodyDynamics, PointJacobianMatchesFiniteDifferences) {
  const RobotModel robot = test::arm_with_hand("allegro-5finger.urdf");
  MultibodyDynamics dynamics(robot, some_base_pose(), Eigen::Vector3d(0, 0, -9.81));
  const int n = dynamics.n();
  std::mt19937_64 rng(7);
  Eigen::Matrix3Xd J(3, n), J_fd(3, n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_posture(dynamics, rng);
    for (const char* name : {"lwr_link_4", "lwr_link_7", "palm", "index_link_2", "little_tip", "thumb_link_3"}) {
      const int link = *dynamics.find_link(name);
      dynamics.set_state(q, zero);
      // A point fixed to the link, a few cm from its frame origin.
      const Eigen::Vector3d p_link(0.01 * trial - 0.02, 0.03, 0.015);
      const Eigen::Vector3d p_world = dynamics.link_pose(link) * p_link;
      dynamics.point_jacobian(link, p_world, J);
      const double h = 1e-6;
      for (int d = 0; d < n; ++d) {
        Eigen::VectorXd q_step = q;
        q_step[d] += h;
        dynamics.set_state(q_step, zero);
        const Eigen::Vector3d plus = dynamics.link_pose(link) * p_link;
        q_step[d] -= 2 * h;
        dynamics.set_state(q_step, zero);
        const Eigen::Vector3d minus = dynamics.link_pose(link) * p_link;
        J_fd.col(d) = (plus - minus) / (2 * h);
      }
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-6) << name << " trial " << trial;
    }
  }
}

TEST(MultibodyDynamics, RootJacobianIsZero) {
  const MultibodyDynamics dynamics(test::arm_with_hand(), Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Constant(3, dynamics.n(), 1.0);
  dynamics.point_jacobian(0, Eigen::Vector3d(0.1, 0, 0), J);
  EXPECT_EQ(J.cwiseAbs().maxCoeff(), 0.0);
}

TEST(MultibodyDynamics, PendulumWithOffsetRotatedInertia) {
  // Known answers for one revolute link whose inertial frame is offset and
  // rotated: g(q) balances the weight's moment about the joint axis, and
  // M = aᵀ I_com a + m (|c|² − (a·c)²) (parallel axes; a the axis, c the COM).
  const RobotModel model = parse_urdf(test::pendulum_urdf(), "pendulum.urdf");
  const double gravity = 9.81;
  MultibodyDynamics dynamics(model, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -gravity));
  const LinkInertia& inertia = model.links[1].inertia;
  const Eigen::Matrix3d R_base_joint = model.joints[0].T_parent_child_zero.linear();
  const Eigen::Vector3d c = inertia.com_link_m;
  const Eigen::Vector3d axis(0, 1, 0);
  const double expected_M =
      axis.dot(inertia.inertia_link_kg_m2 * axis) + inertia.mass_kg * (c.squaredNorm() - std::pow(axis.dot(c), 2));
  Eigen::VectorXd tau(1), out(1);
  Eigen::MatrixXd M_inv(1, 1);
  for (const double q : {-1.0, 0.0, 0.7, 2.0}) {
    dynamics.set_state(Eigen::VectorXd::Constant(1, q), Eigen::VectorXd::Zero(1));
    // COM in the world: base → joint frame (rotated about z) → rotation about y by q.
    const Eigen::Vector3d com_world = R_base_joint * (Eigen::AngleAxisd(q, axis) * c);
    // Holding torque balances the weight's moment about the world joint axis.
    const Eigen::Vector3d axis_world = R_base_joint * axis;
    const double weight_moment = axis_world.dot(com_world.cross(Eigen::Vector3d(0, 0, -gravity * inertia.mass_kg)));
    dynamics.gravity_torques(tau);
    EXPECT_NEAR(tau[0], -weight_moment, 1e-12) << q;
    dynamics.inverse_mass_matrix(M_inv);
    EXPECT_NEAR(M_inv(0, 0), 1.0 / expected_M, 1e-9 / expected_M) << q;
    dynamics.apply_inverse_mass(Eigen::VectorXd::Constant(1, 2.0), out);
    EXPECT_NEAR(out[0], 2.0 / expected_M, 1e-9 / expected_M);
  }
}

TEST(MultibodyDynamics, LinksOnFixedJointsMoveAndWeighWithTheirParent) {
  // The pendulum's arm carries a bob on a fixed joint, and the bob a tip; a
  // massive mount hangs from the base. One rigid body of their summed mass
  // properties: M = Σ aᵀ Iᵢ a + mᵢ (|cᵢ|² − (a·cᵢ)²) over the arm, the bob and
  // the tip (each in the arm's frame), g(q) balances their weights' moment,
  // and the bob and the tip keep their poses in the arm's frame.
  // A link of `inertial` hung from `parent` by a fixed joint at `origin`.
  const auto fixed_link = [](const std::string& name, const std::string& parent, const std::string& origin,
                             const std::string& inertial) {
    return "<link name=\"" + name + "\"><inertial>" + inertial + "</inertial></link><joint name=\"" + parent + "_to_" +
           name + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + name + "\"/><origin " +
           origin + "/></joint>";
  };
  std::string urdf = test::pendulum_urdf();
  urdf.insert(urdf.find("</robot>"),
              fixed_link("bob", "arm", R"(xyz="0.05 0.1 -0.3" rpy="0.5 0.2 -0.4")",
                         R"(<origin xyz="0.01 -0.03 0.02" rpy="-0.2 0.1 0.7"/><mass value="0.4"/>)"
                         R"(<inertia ixx="0.002" ixy="-0.0002" ixz="0.0001" iyy="0.001" iyz="0.0003" izz="0.0015"/>)") +
                  fixed_link("tip", "bob", R"(xyz="0 0.02 -0.05" rpy="0 0.3 0")",
                             R"(<mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0003"/>)") +
                  fixed_link("mount", "base", R"(xyz="0.2 0 0.1")",
                             R"(<mass value="3"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>)"));
  const RobotModel model = parse_urdf(urdf, "pendulum.urdf");
  ASSERT_EQ(model.num_dofs(), 1);
  const int arm = *model.find_link("arm"), bob = *model.find_link("bob"), tip = *model.find_link("tip");
  const Eigen::Isometry3d T_arm_bob = model.joints[bob - 1].T_parent_child_zero;
  const Eigen::Isometry3d T_arm_tip = T_arm_bob * model.joints[tip - 1].T_parent_child_zero;
  const double gravity = 9.81;
  MultibodyDynamics dynamics(model, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -gravity));
  const Eigen::Vector3d axis(0, 1, 0);
  double expected_M = 0.0;
  for (const auto& [link, T_arm_link] : {std::pair{arm, Eigen::Isometry3d::Identity()}, std::pair{bob, T_arm_bob},
                                         std::pair{tip, T_arm_tip}}) {
    const LinkInertia& part = model.links[link].inertia;
    const Eigen::Vector3d c = T_arm_link * part.com_link_m;
    const Eigen::Matrix3d I = T_arm_link.linear() * part.inertia_link_kg_m2 * T_arm_link.linear().transpose();
    expected_M += axis.dot(I * axis) + part.mass_kg * (c.squaredNorm() - std::pow(axis.dot(c), 2));
  }
  Eigen::VectorXd tau(1);
  Eigen::MatrixXd M(1, 1), M_inv(1, 1);
  for (const double q : {-1.0, 0.0, 0.7, 2.0}) {
    dynamics.set_state(Eigen::VectorXd::Constant(1, q), Eigen::VectorXd::Zero(1));
    const Eigen::Isometry3d T_world_arm = dynamics.link_pose(arm);
    EXPECT_TRUE(dynamics.link_pose(bob).isApprox(T_world_arm * T_arm_bob, 1e-12)) << q;
    EXPECT_TRUE(dynamics.link_pose(tip).isApprox(T_world_arm * T_arm_tip, 1e-12)) << q;
    const Eigen::Vector3d axis_world = T_world_arm.linear() * axis;
    double weight_moment = 0.0;
    for (const int link : {arm, bob, tip}) {
      const LinkInertia& part = model.links[link].inertia;
      const Eigen::Vector3d com_world = dynamics.link_pose(link) * part.com_link_m - T_world_arm.translation();
      weight_moment += axis_world.dot(com_world.cross(Eigen::Vector3d(0, 0, -gravity * part.mass_kg)));
    }
    dynamics.gravity_torques(tau);
    EXPECT_NEAR(tau[0], -weight_moment, 1e-12) << q;
    dynamics.mass_matrix(M);
    EXPECT_NEAR(M(0, 0), expected_M, 1e-12) << q;
    dynamics.inverse_mass_matrix(M_inv);
    EXPECT_NEAR(M_inv(0, 0), 1.0 / expected_M, 1e-9 / expected_M) << q;
  }
}

TEST(MultibodyDynamics, InverseMassIsSymmetricPositiveDefinite) {
  MultibodyDynamics dynamics(test::arm_with_hand(), some_base_pose(), Eigen::Vector3d(0, 0, -9.81));
  std::mt19937_64 rng(11);
  const int n = dynamics.n();
  Eigen::MatrixXd M_inv(n, n);
  Eigen::VectorXd f(n), product(n);
  for (int trial = 0; trial < 5; ++trial) {
    dynamics.set_state(random_posture(dynamics, rng), Eigen::VectorXd::Random(n));
    dynamics.inverse_mass_matrix(M_inv);
    EXPECT_LT((M_inv - M_inv.transpose()).cwiseAbs().maxCoeff(), 1e-10 * M_inv.cwiseAbs().maxCoeff());
    const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (M_inv + M_inv.transpose()));
    EXPECT_EQ(llt.info(), Eigen::Success);
    f.setRandom();
    dynamics.apply_inverse_mass(f, product);
    EXPECT_LT((product - M_inv * f).norm(), 1e-12 * product.norm());
  }
}

TEST(MultibodyDynamics, MassMatrixInvertsBulletsInverseMass) {
  // Two independent algorithms: composite rigid bodies (M) and Bullet's
  // articulated-body pass (M⁻¹ products).
  MultibodyDynamics dynamics(test::arm_with_hand(), some_base_pose(), Eigen::Vector3d(0, 0, -9.81));
  std::mt19937_64 rng(12);
  const int n = dynamics.n();
  Eigen::MatrixXd M(n, n), M_inv(n, n);
  for (int trial = 0; trial < 5; ++trial) {
    dynamics.set_state(random_posture(dynamics, rng), Eigen::VectorXd::Random(n));
    dynamics.mass_matrix(M);
    dynamics.inverse_mass_matrix(M_inv);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
    EXPECT_LT((M * M_inv - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(MultibodyDynamics, InverseMassTimesTorqueIsBulletsAcceleration) {
  // With gravity off and q̇ = 0, one world step gives q̇₁ = dt · M⁻¹ τ.
  const RobotModel robot = test::arm_with_hand();
  const Eigen::Isometry3d T_world_base = some_base_pose();
  WorldOptions options;
  options.gravity_m_s2.setZero();
  MultibodyDynamics dynamics(robot, T_world_base, Eigen::Vector3d::Zero());
  std::mt19937_64 rng(5);
  const int n = dynamics.n();
  Eigen::VectorXd expected(n);
  for (int trial = 0; trial < 3; ++trial) {
    World world(robot, T_world_base, options);
    const Eigen::VectorXd q = random_posture(dynamics, rng);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    world.set_state(q, zero);
    dynamics.set_state(q, zero);
    const Eigen::VectorXd tau = 0.1 * dynamics.effort_limit().cwiseProduct(Eigen::VectorXd::Random(n));
    world.step(tau);
    dynamics.apply_inverse_mass(tau, expected);
    const Eigen::VectorXd acceleration = world.qdot() / options.time_step_s;
    EXPECT_LT((acceleration - expected).norm(), 1e-8 * expected.norm()) << "trial " << trial;
  }
}

TEST(MultibodyDynamics, GravityTorquesMatchFiniteDifferencesOfPotentialEnergy) {
  // g(q) = ∂V/∂q with V = −Σ mᵢ g·c_i(q).
  const RobotModel robot = test::arm_with_hand();
  const Eigen::Vector3d gravity(0.5, -1.0, -9.7);
  MultibodyDynamics dynamics(robot, some_base_pose(), gravity);
  const int n = dynamics.n();
  auto potential = [&](const Eigen::VectorXd& q) {
    dynamics.set_state(q, Eigen::VectorXd::Zero(n));
    double V = 0.0;
    for (int i = 0; i < robot.num_links(); ++i)
      V -= robot.links[i].inertia.mass_kg * gravity.dot(dynamics.link_pose(i) * robot.links[i].inertia.com_link_m);
    return V;
  };
  std::mt19937_64 rng(3);
  const Eigen::VectorXd q = random_posture(dynamics, rng);
  Eigen::VectorXd tau(n);
  dynamics.set_state(q, Eigen::VectorXd::Zero(n));
  dynamics.gravity_torques(tau);
  for (int d = 0; d < n; ++d) {
    const double h = 1e-6;
    Eigen::VectorXd q_step = q;
    q_step[d] += h;
    const double plus = potential(q_step);
    q_step[d] -= 2 * h;
    const double minus = potential(q_step);
    EXPECT_NEAR(tau[d], (plus - minus) / (2 * h), 1e-6) << robot.dof_joint(d).name;
  }
}

TEST(MultibodyDynamics, RejectsWrongSizes) {
  MultibodyDynamics dynamics(test::arm_with_hand(), Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(dynamics.gravity_torques(wrong), std::invalid_argument);
  EXPECT_THROW(dynamics.set_state(wrong, wrong), std::invalid_argument);
  EXPECT_THROW((void)dynamics.link_pose(dynamics.num_links()), std::out_of_range);
}

}  // namespace
}  // namespace palpate::sim
