// White-box: the composite-rigid-body mass matrix of the private kernels
// (the implicit joint damping's M) against Bullet's own M⁻¹ products.

#include <gtest/gtest.h>

#include <random>

#include "bullet_multibody.hpp"
#include "multibody_kernels.hpp"
#include "sim_test_robots.hpp"

namespace palpate::sim {
namespace {

TEST(MultibodyKernels, MassMatrixTimesBulletsInverseIsIdentity) {
  const RobotModel robot = test::arm_with_hand();
  const int n = robot.num_dofs();
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  T_world_base.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T_world_base.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  std::mt19937_64 rng(5);
  Eigen::MatrixXd M(n, n), M_inv(n, n);
  for (int trial = 0; trial < 5; ++trial) {
    // Uniform within the limits, 0.05 rad away from them.
    Eigen::VectorXd q(n);
    for (int d = 0; d < n; ++d) {
      const JointInfo& joint = robot.dof_joint(d);
      q[d] = std::uniform_real_distribution<double>(joint.lower_rad + 0.05, joint.upper_rad - 0.05)(rng);
    }
    BulletMultibody multibody = build_multibody(robot, T_world_base, q);
    MultibodyKernels kernels(multibody);
    kernels.update_kinematics(*multibody.body);
    kernels.refresh_articulated_inertia(*multibody.body);
    kernels.mass_matrix(*multibody.body, M);
    kernels.inverse_mass_matrix(*multibody.body, M_inv);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff()) << "trial " << trial;
    EXPECT_LT((M * M_inv - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    // The light distal links make M ill-conditioned: check the small end too.
    EXPECT_LT((M_inv * M - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace palpate::sim
