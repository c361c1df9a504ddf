// One tick of the active controller on the arm + hand (n = 23) with k = 0, 6
// and 11 contacts, the dynamics queries it makes included (g, M, the contact
// and approach Jacobians, link poses); the state is set once, outside the loop.
// Target (control issue): median ≤ 30 µs at k = 11.
// The second argument: 1 projects over all 23 joints (Exp 1 and 3), 0 holds
// the arm and projects over the hand's 16 (Exp 2).
// BM_HeldContacts: the force guard's judgement of which of those contacts the
// hand cannot relieve (control/held_contacts.hpp), part of every tick above.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only.

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "palpate/control/controller_factory.hpp"
#include "palpate/control/held_contacts.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "sim_bench_robots.hpp"

namespace {

using namespace palpate;

/// The arm + hand at a bent posture, moving slowly.
Eigen::VectorXd bench_posture(int n) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  q << 0.1, -0.6, 0.2, 1.4, 0.1, 0.6, 0.2, 0.0, 0.3, 0.3, 0.3, 0.0, 0.3, 0.3, 0.3, 0.0, 0.3, 0.3, 0.3, 0.5, 0.2, 0.3,
      0.3;
  return q;
}

/// k contacts on the first k tactile hand links past the palm, each at its
/// shape's centre with a normal toward the link.
std::vector<core::Contact> bench_contacts(const sim::MultibodyDynamics& dynamics, const control::HandArmLayout& layout,
                                          int k) {
  std::vector<core::Contact> contacts;
  for (int i = 0; i < k; ++i) {
    const geometry::LinkPrimitive& surface = layout.tactile_surfaces[1 + i];
    core::Contact contact;
    contact.link = surface.link;
    contact.position = dynamics.link_pose(surface.link) * surface.T_link_shape.translation();
    contact.normal = dynamics.link_pose(surface.link).linear().col(0);
    contact.force_N = 0.5;
    contacts.push_back(contact);
  }
  return contacts;
}

void BM_ActiveControllerTick(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const bool full_projection = state.range(1) == 1;
  const sim::RobotModel& robot = bench::arm_with_hand();
  const int n = robot.num_dofs();
  const Eigen::VectorXd q = bench_posture(n);
  sim::MultibodyDynamics dynamics(robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81));
  dynamics.set_state(q, Eigen::VectorXd::Constant(n, 0.01));
  const control::HandArmLayout layout = sim::hand_arm_layout(robot, q, 1e-3);
  const std::map<std::string, std::string> parameters = {{"arm_held", full_projection ? "0" : "1"}};
  const std::unique_ptr<control::Controller> controller =
      control::make_controller("active", parameters, layout, {{dynamics.link_pose(layout.palm_link), {}}});
  const std::vector<core::Contact> contacts = bench_contacts(dynamics, layout, k);
  Eigen::VectorXd tau(n);
  double t_s = 0.0;
  for (auto _ : state) {
    controller->compute(dynamics, contacts, t_s, tau);
    benchmark::DoNotOptimize(tau.data());
    t_s += 1e-3;
  }
  state.counters["contacts"] = k;
}
BENCHMARK(BM_ActiveControllerTick)->ArgsProduct({{0, 6, 11}, {1, 0}})->Unit(benchmark::kMicrosecond);

void BM_HeldContacts(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const sim::RobotModel& robot = bench::arm_with_hand();
  const int n = robot.num_dofs();
  const Eigen::VectorXd q = bench_posture(n);
  sim::MultibodyDynamics dynamics(robot, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, -9.81));
  dynamics.set_state(q, Eigen::VectorXd::Constant(n, 0.01));
  const control::HandArmLayout layout = sim::hand_arm_layout(robot, q, 1e-3);
  const std::vector<core::Contact> contacts = bench_contacts(dynamics, layout, k);
  control::HeldContacts held(layout.first_hand_dof, n, 32);
  for (auto _ : state) {
    held.update(dynamics, contacts);
    benchmark::DoNotOptimize(held.held().data());
  }
  state.counters["contacts"] = k;
}
BENCHMARK(BM_HeldContacts)->Arg(6)->Arg(11)->Unit(benchmark::kMicrosecond);

}  // namespace
