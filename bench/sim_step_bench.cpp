// One 1 ms episode step (sense → control → actuate → integrate → record) of
// the LWR-like arm with the Allegro-like hand (n = 23) inside a cup, tactile
// skin included: with no contact, and with links pushed against the wall by
// Jacobian-transpose pushes. The counters report the contacts actually sensed.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only and read the medians.
//
// The cup is a cylinder generated here, sized to the hand: data/objects/cup1
// (0.095 m inner diameter) is narrower than the Allegro's row of three
// fingers (0.114 m across), which could not enter it without touching.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <vector>

#include "palpate/core/time_series_recorder.hpp"
#include "palpate/sim/compose.hpp"
#include "palpate/sim/episode.hpp"
#include "palpate/sim/urdf_loader.hpp"

namespace {

using namespace palpate;
using namespace palpate::sim;

const RobotModel& arm_with_hand() {
  static const RobotModel robot = [] {
    const std::filesystem::path robots = std::filesystem::path(PALPATE_DATA_DIR) / "robots";
    return compose_robot(load_urdf(robots / "lwr.urdf"), "lwr_link_7", load_urdf(robots / "allegro.urdf"),
                         Eigen::Isometry3d::Identity());
  }();
  return robot;
}

/// The inside of a cup: an inner wall of radius_m and height_m and its
/// bottom, frame at the bottom's centre, z toward the opening; faces wound so
/// that normals point into the cavity (out of the cup's material).
core::TriangleMesh cup_inside(double radius_m, double height_m, int segments = 96, int rings = 12) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(segments * (rings + 1) + 1, 3);
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double a = 2.0 * std::numbers::pi * s / segments;
      mesh.vertices.row(r * segments + s) << radius_m * std::cos(a), radius_m * std::sin(a), height_m * r / rings;
    }
  const int centre = segments * (rings + 1);
  mesh.vertices.row(centre) << 0.0, 0.0, 0.0;
  mesh.faces.resize(2 * segments * rings + segments, 3);
  int f = 0;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments, c = a + segments, d = b + segments;
      mesh.faces.row(f++) << a, c, b;  // normal toward the axis
      mesh.faces.row(f++) << b, c, d;
    }
  for (int s = 0; s < segments; ++s) mesh.faces.row(f++) << centre, s, (s + 1) % segments;  // normal +z
  return mesh;
}

/// Gravity compensation plus 0.5 N pushes on `pushed` links, radially away
/// from the cup's axis at each link's origin.
class WallPush final : public control::Controller {
 public:
  WallPush(std::vector<int> pushed, const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis, int n)
      : pushed_(std::move(pushed)), axis_point_(axis_point), axis_(axis.normalized()), J_(3, n) {}
  void compute(const control::Dynamics& dynamics, std::span<const core::Contact>, double,
               Eigen::Ref<Eigen::VectorXd> tau_N_m) override {
    dynamics.gravity_torques(tau_N_m);
    for (const int link : pushed_) {
      const Eigen::Vector3d p = dynamics.link_pose(link).translation();
      Eigen::Vector3d radial = p - axis_point_;
      radial -= radial.dot(axis_) * axis_;
      dynamics.point_jacobian(link, p, J_);
      tau_N_m.noalias() += J_.transpose() * (0.5 * radial.normalized());
    }
  }

 private:
  std::vector<int> pushed_;
  Eigen::Vector3d axis_point_, axis_;
  Eigen::Matrix3Xd J_;
};

/// The arm upright (q = 0), the fingers slightly bent, a cup of inner radius
/// radius_m and 0.14 m deep upside down over the three fingers (the thumb
/// stays outside, beyond the rim), its axis along the palm's finger direction
/// through the middle finger, its bottom 15 mm beyond the fingertips.
struct CupScene {
  explicit CupScene(double radius_m, bool push)
      : robot(arm_with_hand()),
        world(robot, Eigen::Isometry3d::Identity(), WorldOptions{}),
        dynamics(robot, Eigen::Isometry3d::Identity(), WorldOptions{}.gravity_m_s2),
        skin(robot, SensorModel{}, WorldOptions{}.time_step_s, 1) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_dofs());
    for (int finger = 0; finger < 4; ++finger) q.segment<3>(7 + 4 * finger + 1).setConstant(0.3);
    q[7 + 12] = 0.9;  // thumb rotated in, opposed to the fingers
    world.set_state(q, Eigen::VectorXd::Zero(robot.num_dofs()));
    dynamics.set_state(world.q(), world.qdot());
    const Eigen::Vector3d along = dynamics.link_pose(*robot.find_link("palm")).linear().col(2);
    // The axis runs through the middle finger, halfway between its knuckle and its tip.
    const Eigen::Vector3d centroid = 0.5 * (dynamics.link_pose(*robot.find_link("middle_link_1")).translation() +
                                            dynamics.link_pose(*robot.find_link("middle_tip")).translation());
    double reach = -1e9;
    for (const char* tip : {"index_tip", "middle_tip", "ring_tip"})
      reach = std::max(reach, dynamics.link_pose(*robot.find_link(tip)).translation().dot(along));
    Eigen::Isometry3d T_world_cup = Eigen::Isometry3d::Identity();
    T_world_cup.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -along).toRotationMatrix();
    T_world_cup.translation() = centroid + (reach + 0.012 + 0.015 - centroid.dot(along)) * along;
    world.add_static_mesh(cup_inside(radius_m, 0.14), T_world_cup);
    std::vector<int> pushed;
    if (push)
      for (const char* link : {"index_tip", "index_link_3", "ring_tip", "ring_link_3", "middle_tip", "middle_link_3"})
        pushed.push_back(*robot.find_link(link));
    controller = std::make_unique<WallPush>(pushed, centroid, along, robot.num_dofs());
    episode = std::make_unique<Episode>(robot, world, dynamics, skin, *controller);
    episode->add_recorder(series);
    for (int k = 0; k < 1000; ++k) episode->step();  // settle onto the wall
  }
  const RobotModel& robot;
  World world;
  MultibodyDynamics dynamics;
  TactileSkin skin;
  std::unique_ptr<WallPush> controller;
  std::unique_ptr<Episode> episode;
  core::TimeSeriesRecorder series;
};

void run_steps(benchmark::State& state, double radius_m, bool push) {
  CupScene scene(radius_m, push);
  scene.series.reserve(1000 + 20'000'000);
  long long contacts = 0, steps = 0;
  for (auto _ : state) {
    scene.episode->step();
    contacts += static_cast<long long>(scene.episode->contacts().size());
    ++steps;
  }
  state.counters["contacts"] = static_cast<double>(contacts) / static_cast<double>(steps);
}

/// The skin stage alone (manifold read-out and merge) on the pressed scene.
void BM_SkinSenseInCupPressed(benchmark::State& state) {
  CupScene scene(0.08, true);
  std::size_t contacts = 0;
  for (auto _ : state) contacts = scene.skin.sense(scene.world).size();
  state.counters["contacts"] = static_cast<double>(contacts);
}

// Wide cup: nothing touches.
void BM_EpisodeStepInCupNoContact(benchmark::State& state) { run_steps(state, 0.09, false); }
// Cup radius (mm) from the argument; six links (the distal phalanx and tip
// of each finger) pushed against the wall. Measured: three touch (index and
// ring distal phalanges, middle tip), whatever the radius (76–84 mm) or the
// finger flexion (0.12–0.3 rad): the straight Allegro fingers meet a
// cylinder at one link each, and the thumb stays outside.
void BM_EpisodeStepInCupPressed(benchmark::State& state) { run_steps(state, state.range(0) * 1e-3, true); }

BENCHMARK(BM_EpisodeStepInCupNoContact)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpisodeStepInCupPressed)->Arg(76)->Arg(80)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinSenseInCupPressed)->Unit(benchmark::kMicrosecond);

}  // namespace
