// The dynamics a controller asks for each 1 ms step, and one physics step, on
// the LWR-like arm with the Allegro-like hand (n = 23). Run with
// --benchmark_repetitions and read the medians.

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <filesystem>

#include "palpate/sim/compose.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/urdf_loader.hpp"
#include "palpate/sim/world.hpp"
#include "sim_bench_robots.hpp"

namespace {

using namespace palpate::sim;

using palpate::bench::arm_with_hand;

/// A bent posture inside every limit.
Eigen::VectorXd posture(const RobotModel& robot) {
  Eigen::VectorXd q(robot.num_dofs());
  for (int d = 0; d < robot.num_dofs(); ++d) {
    const JointInfo& joint = robot.dof_joint(d);
    q[d] = joint.lower_rad + 0.4 * (joint.upper_rad - joint.lower_rad);
  }
  return q;
}

struct DynamicsAtPosture {
  DynamicsAtPosture() : dynamics(arm_with_hand(), Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81)) {
    dynamics.set_state(posture(arm_with_hand()), Eigen::VectorXd::Zero(dynamics.n()));
  }
  MultibodyDynamics dynamics;
};

void BM_SetState(benchmark::State& state) {
  DynamicsAtPosture fixture;
  const Eigen::VectorXd q = posture(arm_with_hand());
  const Eigen::VectorXd qdot = Eigen::VectorXd::Constant(q.size(), 0.1);
  for (auto _ : state) fixture.dynamics.set_state(q, qdot);
}

void BM_GravityTorques(benchmark::State& state) {
  DynamicsAtPosture fixture;
  Eigen::VectorXd tau(fixture.dynamics.n());
  for (auto _ : state) {
    fixture.dynamics.gravity_torques(tau);
    benchmark::DoNotOptimize(tau.data());
  }
}

void BM_InverseMassProduct(benchmark::State& state) {
  DynamicsAtPosture fixture;
  const Eigen::VectorXd f = Eigen::VectorXd::LinSpaced(fixture.dynamics.n(), -1.0, 1.0);
  Eigen::VectorXd out(fixture.dynamics.n());
  for (auto _ : state) {
    fixture.dynamics.apply_inverse_mass(f, out);
    benchmark::DoNotOptimize(out.data());
  }
}

void BM_InverseMassMatrix(benchmark::State& state) {
  DynamicsAtPosture fixture;
  Eigen::MatrixXd M_inv(fixture.dynamics.n(), fixture.dynamics.n());
  for (auto _ : state) {
    fixture.dynamics.inverse_mass_matrix(M_inv);
    benchmark::DoNotOptimize(M_inv.data());
  }
}

void BM_PointJacobian(benchmark::State& state) {
  DynamicsAtPosture fixture;
  const int tip = *fixture.dynamics.find_link("index_tip");
  const Eigen::Vector3d p_world = fixture.dynamics.link_pose(tip).translation();
  Eigen::Matrix3Xd J(3, fixture.dynamics.n());
  for (auto _ : state) {
    fixture.dynamics.point_jacobian(tip, p_world, J);
    benchmark::DoNotOptimize(J.data());
  }
}

/// The Jacobian rows of a contact solver with `points` contact points: the
/// normal and two tangents of a point at the tip and at the distal phalanx of
/// each finger in turn, as k × 3 rows of the point Jacobians.
Eigen::MatrixXd contact_rows(const MultibodyDynamics& dynamics, int points) {
  const int n = dynamics.n();
  Eigen::MatrixXd J(3 * points, n);
  Eigen::Matrix3Xd J_point(3, n);
  const char* links[] = {"index_tip", "middle_tip", "ring_tip", "thumb_tip", "index_link_3", "middle_link_3",
                         "ring_link_3", "thumb_link_3", "index_link_2", "middle_link_2", "ring_link_2", "thumb_link_2"};
  for (int k = 0; k < points; ++k) {
    const int link = *dynamics.find_link(links[k % 12]);
    dynamics.point_jacobian(link, dynamics.link_pose(link).translation(), J_point);
    J.middleRows(3 * k, 3) = J_point;
  }
  return J;
}

/// Each row's response M⁻¹ Jᵢᵀ as Bullet's multibody solver makes it: one
/// articulated-body pass over every link per row (the argument: points).
void BM_ContactRowResponsesPerRow(benchmark::State& state) {
  DynamicsAtPosture fixture;
  const Eigen::MatrixXd J = contact_rows(fixture.dynamics, static_cast<int>(state.range(0)));
  Eigen::MatrixXd responses(J.cols(), J.rows());
  Eigen::VectorXd out(J.cols());
  for (auto _ : state) {
    for (Eigen::Index r = 0; r < J.rows(); ++r) {
      fixture.dynamics.apply_inverse_mass(J.row(r).transpose(), out);
      responses.col(r) = out;
    }
    benchmark::DoNotOptimize(responses.data());
  }
  state.counters["rows"] = static_cast<double>(J.rows());
}

/// The same responses from one factorization per step: M by composite rigid
/// bodies, its Cholesky factor, then every row by two triangular solves.
void BM_ContactRowResponsesFactored(benchmark::State& state) {
  DynamicsAtPosture fixture;
  const Eigen::MatrixXd J = contact_rows(fixture.dynamics, static_cast<int>(state.range(0)));
  const Eigen::Index n = J.cols();
  Eigen::MatrixXd M(n, n), responses(n, J.rows());
  const Eigen::MatrixXd J_transpose = J.transpose();
  Eigen::LLT<Eigen::MatrixXd> cholesky(n);
  for (auto _ : state) {
    fixture.dynamics.mass_matrix(M);
    cholesky.compute(M);
    responses = cholesky.solve(J_transpose);
    benchmark::DoNotOptimize(responses.data());
  }
  state.counters["rows"] = static_cast<double>(J.rows());
}

void BM_WorldStepNoContact(benchmark::State& state) {
  // Held by gravity compensation, so the posture (and the cost) stays put.
  const RobotModel& robot = arm_with_hand();
  World world(robot, Eigen::Isometry3d::Identity(), WorldOptions{});
  DynamicsAtPosture fixture;
  world.set_state(posture(robot), Eigen::VectorXd::Zero(robot.num_dofs()));
  Eigen::VectorXd tau(robot.num_dofs());
  fixture.dynamics.gravity_torques(tau);
  for (auto _ : state) world.step(tau);
}

BENCHMARK(BM_SetState);
BENCHMARK(BM_GravityTorques);
BENCHMARK(BM_InverseMassProduct);
BENCHMARK(BM_InverseMassMatrix);
BENCHMARK(BM_PointJacobian);
BENCHMARK(BM_ContactRowResponsesPerRow)->Arg(7)->Arg(11)->Arg(32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ContactRowResponsesFactored)->Arg(7)->Arg(11)->Arg(32)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WorldStepNoContact);

}  // namespace
