// The dynamically consistent contact null space on the arm + hand (n = 23):
// what it projects produces no acceleration along the contact rows, and what
// already produces none passes unchanged.

#include "palpate/control/contact_null_space.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_test_robots.hpp"

namespace {

using namespace palpate;

struct Fixture {
  sim::RobotModel robot = sim::test::arm_with_hand();
  sim::MultibodyDynamics dynamics{robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81)};
  std::mt19937_64 rng{7};

  void random_state() {
    Eigen::VectorXd q(dynamics.n());
    for (int d = 0; d < dynamics.n(); ++d)
      q[d] = std::uniform_real_distribution<double>(dynamics.q_lower()[d] + 0.05, dynamics.q_upper()[d] - 0.05)(rng);
    dynamics.set_state(q, Eigen::VectorXd::Random(dynamics.n()));
  }

  /// k contact rows nᵀJ at random points near random hand links, with
  /// tangential rows too when `tangential`.
  Eigen::MatrixXd random_rows(int k, bool tangential) {
    const int first_hand_link = *robot.find_link("palm");
    std::uniform_int_distribution<int> link(first_hand_link, robot.num_links() - 1);
    Eigen::MatrixXd rows(tangential ? 3 * k : k, dynamics.n());
    Eigen::Matrix3Xd J(3, dynamics.n());
    for (int i = 0; i < k; ++i) {
      const int l = link(rng);
      const Eigen::Vector3d p = dynamics.link_pose(l) * Eigen::Vector3d(0.01 * Eigen::Vector3d::Random());
      dynamics.point_jacobian(l, p, J);
      const Eigen::Vector3d n = Eigen::Vector3d::Random().normalized();
      if (!tangential) {
        rows.row(i) = n.transpose() * J;
      } else {
        const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
        rows.row(3 * i) = n.transpose() * J;
        rows.row(3 * i + 1) = t1.transpose() * J;
        rows.row(3 * i + 2) = t2.transpose() * J;
      }
    }
    return rows;
  }
};

TEST(ContactNullSpace, ProjectedTorquesGiveNoContactAcceleration) {
  Fixture f;
  const int n = f.dynamics.n();
  Eigen::MatrixXd M(n, n), M_inv(n, n);
  Eigen::VectorXd x(n), projected(n);
  for (const bool tangential : {false, true}) {
    control::ContactNullSpace null_space(n, 3 * 11, 0.0);
    for (int trial = 0; trial < 20; ++trial) {
      f.random_state();
      f.dynamics.mass_matrix(M);
      f.dynamics.inverse_mass_matrix(M_inv);
      const int k = std::uniform_int_distribution<int>(1, 11)(f.rng);
      const Eigen::MatrixXd J_C = f.random_rows(k, tangential);
      null_space.update(M, J_C);
      x.setRandom();
      null_space.project(x, projected);
      const double scale = (J_C * M_inv * x).norm();
      EXPECT_LE((J_C * M_inv * projected).norm(), 1e-9 * scale)
          << "k = " << k << (tangential ? " with tangential rows" : "") << ", rank " << null_space.rank();
      EXPECT_LE(null_space.rank(), std::min<int>(J_C.rows(), n));
    }
  }
}

TEST(ContactNullSpace, LeavesTorquesWithoutContactAccelerationUnchanged) {
  Fixture f;
  const int n = f.dynamics.n();
  Eigen::MatrixXd M(n, n);
  control::ContactNullSpace null_space(n, 11);
  Eigen::VectorXd z(n), x(n), twice(n);
  for (int trial = 0; trial < 10; ++trial) {
    f.random_state();
    f.dynamics.mass_matrix(M);
    null_space.update(M, f.random_rows(6, false));
    z.setRandom();
    null_space.project(z, x);  // x produces no normal acceleration
    null_space.project(x, twice);
    EXPECT_LE((twice - x).norm(), 1e-9 * x.norm());
  }
}

TEST(ContactNullSpace, NoRowsIsTheIdentityAndDependentRowsKeepTheRank) {
  Fixture f;
  const int n = f.dynamics.n();
  Eigen::MatrixXd M(n, n);
  f.random_state();
  f.dynamics.mass_matrix(M);
  control::ContactNullSpace null_space(n, 4);
  null_space.update(M, Eigen::MatrixXd(0, n));
  const Eigen::VectorXd x = Eigen::VectorXd::Random(n);
  Eigen::VectorXd out(n);
  null_space.project(x, out);
  EXPECT_EQ(out, x);

  // The same row twice: one independent row.
  const Eigen::MatrixXd row = f.random_rows(1, false);
  Eigen::MatrixXd twice(2, n);
  twice << row, row;
  null_space.update(M, twice);
  EXPECT_EQ(null_space.rank(), 1);
  null_space.project(x, out);
  Eigen::MatrixXd M_inv(n, n);
  f.dynamics.inverse_mass_matrix(M_inv);
  EXPECT_LE((row * M_inv * out).norm(), 1e-9 * (row * M_inv * x).norm());
}

}  // namespace
