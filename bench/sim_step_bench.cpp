// One 1 ms episode step (sense → control → actuate → integrate → record) of
// the LWR-like arm with the Allegro-like hand (n = 23) inside a cup, tactile
// skin and a time-series recorder included: with no contact, and with links
// pressed against the cup's walls by Jacobian-transpose pushes. The
// "contacts" counter is the mean number of links the skin sensed per step.
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only and read the medians.
//
// The cup is an open box generated here (0.14 m inner width), sized to the
// hand: data/objects/cup1 (0.095 m inner diameter) is narrower than the
// Allegro's row of three fingers (0.114 m across), and straight phalanges
// meet a cylinder at one link each. Its faces are triangulated as grids:
// the first argument is the cells per face edge (16: cells of 9–12 mm; 48:
// 3–4 mm, about the edge length of data/objects/cup1.inside.ply, 17k
// faces), since the narrowphase cost of a box link grows with the triangles
// under it. The second is WorldOptions::merge_coplanar_faces: on (the
// default), each flat face collides as two triangles whatever its grid, as
// cup1.inside.ply does (17024 -> 382 faces: its wall is a prism of planar
// facets); off, the grid stands for a curved (scanned) surface of the same
// triangle density.
//
// Measured contact counts (the counter): none 0; six 6 (the distal phalanx,
// pushed at its joint, and the tip of index, middle and ring); ledge 12
// (every phalanx and tip of index, middle and ring). On a flat wall each
// finger settles on two links whatever the pushes (centres, joints, distal
// ends; the wall 0.5–4 mm off): with friction, two contacts balance a
// 3-joint chain. Over a convex cylindrical ridge (radius 0.03–0.1 m across
// the fingers, pushes at the phalanges' middles) it is two per finger as
// well. Twelve needs a wall that fits the straight finger: a face flush
// with the phalanges' pads, stepped back by the 2.2 mm the tip spheres
// stand out, and pushes through the arm's columns of Jᵀ too; pushed through
// the hand's only, the held arm yields to the walls' reactions (about
// 0.5 mm) and the proximal phalanges lift off (6–8 contacts). The thumb
// stays below the rim, outside the cup.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "palpate/core/tactile_cloud_recorder.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/sim/compose.hpp"
#include "palpate/sim/episode.hpp"
#include "palpate/experiment/run_record.hpp"
#include "palpate/sim/urdf_loader.hpp"
#include "sim_bench_robots.hpp"
#include "wall_push.hpp"

namespace {

using namespace palpate;
using namespace palpate::sim;

using palpate::bench::arm_with_hand;
using palpate::bench::Push;
using palpate::bench::WallPush;

/// Appends the surface point(s, t) (s, t ∈ [0, 1]) as a grid of cells_s ×
/// cells_t quads, two triangles each, wound so that its normal is
/// ∂point/∂s × ∂point/∂t.
template <class Point>
void append_grid(core::TriangleMesh& mesh, Point point, int cells_s, int cells_t) {
  const Eigen::Index first_vertex = mesh.vertices.rows(), first_face = mesh.faces.rows();
  mesh.vertices.conservativeResize(first_vertex + (cells_s + 1) * (cells_t + 1), 3);
  mesh.faces.conservativeResize(first_face + 2 * cells_s * cells_t, 3);
  for (int i = 0; i <= cells_s; ++i)
    for (int j = 0; j <= cells_t; ++j)
      mesh.vertices.row(first_vertex + i * (cells_t + 1) + j) =
          point(static_cast<double>(i) / cells_s, static_cast<double>(j) / cells_t).transpose();
  Eigen::Index f = first_face;
  for (int i = 0; i < cells_s; ++i)
    for (int j = 0; j < cells_t; ++j) {
      const int a = static_cast<int>(first_vertex) + i * (cells_t + 1) + j, b = a + cells_t + 1;
      mesh.faces.row(f++) << a, b, b + 1;
      mesh.faces.row(f++) << a, b + 1, a + 1;
    }
}

/// Appends the rectangle corner + s·u + t·v (s, t ∈ [0, 1]) as a grid of
/// cells × cells quads, wound so that its normal is u × v.
void append_rectangle(core::TriangleMesh& mesh, const Eigen::Vector3d& corner, const Eigen::Vector3d& u,
                      const Eigen::Vector3d& v, int cells) {
  append_grid(mesh, [&](double s, double t) -> Eigen::Vector3d { return corner + s * u + t * v; }, cells, cells);
}

/// The inside of an open box: inner extents lo_m..hi_m (box frame, m), open
/// at z = hi_m.z(), normals into the cavity (out of the cup's material);
/// each face a grid of cells × cells quads (10 cells² triangles in all), as a
/// scanned or modelled cup would be triangulated.
core::TriangleMesh open_box_inside(const Eigen::Vector3d& lo_m, const Eigen::Vector3d& hi_m, int cells) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(0, 3);
  mesh.faces.resize(0, 3);
  const Eigen::Vector3d size = hi_m - lo_m;
  const Eigen::Vector3d x(size.x(), 0, 0), y(0, size.y(), 0), z(0, 0, size.z());
  append_rectangle(mesh, lo_m, y, x, cells);                 // bottom, normal +z
  append_rectangle(mesh, lo_m, z, y, cells);                 // wall x = lo, normal +x
  append_rectangle(mesh, lo_m + x, y, z, cells);             // wall x = hi, normal −x
  append_rectangle(mesh, lo_m, x, z, cells);                 // wall y = lo, normal +y
  append_rectangle(mesh, lo_m + y, z, x, cells);             // wall y = hi, normal −y
  return mesh;
}

/// A ledge on the palm-side wall (palm frame, m): the face x = face_x over
/// rim_z ≤ z ≤ step_z, facing −x, and the riser z = step_z over face_x ≤ x ≤
/// wall_x, facing +z; |y| ≤ 0.07; each a grid of cells × cells.
core::TriangleMesh ledge(double face_x, double wall_x, double rim_z, double step_z, int cells) {
  core::TriangleMesh mesh;
  mesh.vertices.resize(0, 3);
  mesh.faces.resize(0, 3);
  append_rectangle(mesh, Eigen::Vector3d(face_x, -0.07, rim_z), Eigen::Vector3d(0, 0.14, 0),
                   Eigen::Vector3d(0, 0, step_z - rim_z), cells);
  append_rectangle(mesh, Eigen::Vector3d(face_x, -0.07, step_z), Eigen::Vector3d(wall_x - face_x, 0, 0),
                   Eigen::Vector3d(0, 0.14, 0), cells);
  return mesh;
}

/// How hard the hand is pressed into the cup.
enum class Press {
  none,  // the hand in the middle of the cup
  six,   // distal phalanx and tip of index, middle and ring on the palm-side wall
  ledge,  // every phalanx and tip of index, middle and ring on a stepped wall
};

/// The arm upright (q = 0), the fingers straight, the thumb turned in (it
/// stays below the rim, outside the cup); an open box over the fingers with
/// its bottom 15 mm beyond the fingertips and its rim across the palm, its
/// palm-side wall 2 mm (none: 20 mm; ledge: 0 mm) off the tips; for ledge,
/// the ledge on that wall.
/// With taxel_pitch_m > 0 the skin has taxels (SensorModel::taxel_pitch_m)
/// sensing the cup (not the ledge).
struct CupScene {
  CupScene(Press press, int cells, bool merge_coplanar_faces = true, double taxel_pitch_m = 0.0)
      : robot(arm_with_hand()),
        world(robot, Eigen::Isometry3d::Identity(), WorldOptions{.merge_coplanar_faces = merge_coplanar_faces}),
        dynamics(robot, Eigen::Isometry3d::Identity(), WorldOptions{}.gravity_m_s2),
        skin(robot, SensorModel{.taxel_pitch_m = taxel_pitch_m}, WorldOptions{}.time_step_s, 1) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_dofs());
    q[7 + 12] = 0.9;  // thumb rotated in
    world.set_state(q, Eigen::VectorXd::Zero(robot.num_dofs()));
    dynamics.set_state(world.q(), world.qdot());
    // Palm frame: x toward the finger pads (the flexion side), z along the
    // fingers; the tips (12 mm spheres) reach z = 0.1475.
    const Eigen::Isometry3d T_world_palm = dynamics.link_pose(*robot.find_link("palm"));
    const Eigen::Vector3d pad_side = T_world_palm.linear().col(0);
    const double wall_x = 0.012 + (press == Press::six ? 0.002 : press == Press::ledge ? 0.0 : 0.020);
    // Box frame: the palm frame turned half a turn about x, so that its z
    // (out of the cup's bottom) points back along the fingers.
    const double rim_m = 0.03, bottom_m = 0.1475 + 0.015;  // palm z of the rim and the bottom
    const core::TriangleMesh cup =
        open_box_inside(Eigen::Vector3d(wall_x - 0.14, -0.07, -bottom_m), Eigen::Vector3d(wall_x, 0.07, rim_m), cells);
    const Eigen::Isometry3d T_world_cup = T_world_palm * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
    world.add_static_mesh(cup, T_world_cup);
    skin.set_object(cup, T_world_cup);
    std::vector<Push> pushes;
    if (press == Press::ledge) {
      // Face flush with the phalanges' pads, stepped back to the tips' pads
      // where the tip spheres (wider than the phalanges) begin.
      world.add_static_mesh(ledge(0.0098, wall_x, rim_m, 0.126, cells), T_world_palm);
      for (const char* finger : {"index", "middle", "ring"}) {
        const auto link = [&](const char* part) { return *robot.find_link(std::string(finger) + part); };
        // Phalanges at their middles, the tip at its centre.
        pushes.push_back({link("_link_1"), pad_side, Eigen::Vector3d(0, 0, 0.027)});
        pushes.push_back({link("_link_2"), pad_side, Eigen::Vector3d(0, 0, 0.0192)});
        pushes.push_back({link("_link_3"), pad_side, Eigen::Vector3d(0, 0, 0.01335)});
        pushes.push_back({link("_tip"), pad_side});
      }
    }
    if (press == Press::six)
      for (const char* finger : {"index", "middle", "ring"})
        for (const char* part : {"_link_3", "_tip"})
          // The distal phalanx at its joint: pushed at its middle, it turns
          // about the joint and only the tip touches.
          pushes.push_back({*robot.find_link(std::string(finger) + part), pad_side});
    controller = std::make_unique<WallPush>(pushes, world.q(), 7, press == Press::ledge);
    episode = std::make_unique<Episode>(robot, world, dynamics, skin, *controller);
    episode->add_recorder(series);
    for (int k = 0; k < 1500; ++k) episode->step();  // settle onto the wall
  }
  const RobotModel& robot;
  World world;
  MultibodyDynamics dynamics;
  TactileSkin skin;
  std::unique_ptr<WallPush> controller;
  std::unique_ptr<Episode> episode;
  core::TimeSeriesRecorder series;
};

/// Steps the scene (`cells` and coplanar merging from the arguments, or
/// taxels at `taxel_pitch_m` with merging on); with taxels the "pressed"
/// counter is the mean number of pressed taxels per step.
void run_steps(benchmark::State& state, Press press, double taxel_pitch_m = 0.0) {
  const bool taxels = taxel_pitch_m > 0.0;
  CupScene scene(press, static_cast<int>(state.range(0)), taxels || state.range(1) != 0, taxel_pitch_m);
  scene.series.reserve(2000 + 20'000'000);
  long long contacts = 0, pressed = 0, steps = 0;
  for (auto _ : state) {
    scene.episode->step();
    contacts += static_cast<long long>(scene.episode->contacts().size());
    for (const double force_N : scene.skin.taxel_forces()) pressed += force_N > 0.0;
    ++steps;
  }
  state.counters["contacts"] = static_cast<double>(contacts) / static_cast<double>(steps);
  // The solver's rows follow the manifold points (a normal and two friction
  // rows each), counted at the last step.
  std::vector<LinkContactPoint> points;
  scene.world.contact_points(points);
  const double threshold_m = scene.world.options().contact_processing_threshold_m;
  state.counters["points"] = static_cast<double>(std::ranges::count_if(
      points, [&](const LinkContactPoint& p) { return p.distance_m <= threshold_m; }));
  if (taxels) state.counters["pressed"] = static_cast<double>(pressed) / static_cast<double>(steps);
}

void BM_EpisodeStepInCupNoContact(benchmark::State& state) { run_steps(state, Press::none); }
void BM_EpisodeStepInCupSixLinks(benchmark::State& state) { run_steps(state, Press::six); }
void BM_EpisodeStepInCupLedge(benchmark::State& state) { run_steps(state, Press::ledge); }
/// Taxels at the second argument's pitch (mm).
void BM_EpisodeStepInCupSixLinksTaxels(benchmark::State& state) {
  run_steps(state, Press::six, 1e-3 * static_cast<double>(state.range(1)));
}

/// The skin stage alone (manifold read-out and merge) on the pressed scene.
void BM_SkinSenseInCupSixLinks(benchmark::State& state) {
  CupScene scene(Press::six, static_cast<int>(state.range(0)));
  std::size_t contacts = 0;
  for (auto _ : state) contacts = scene.skin.sense(scene.world).size();
  state.counters["contacts"] = static_cast<double>(contacts);
}

/// The taxel stage alone (TactileSkin::sense_taxels) on the pressed scene,
/// taxels at the first argument's pitch (mm). Second argument 0: the links
/// at rest, so each taxel reuses its surface query (as on a step, where a
/// pressed link moves a few µm); 1: the links shifted 0.2 mm back and forth
/// every call, beyond the reuse distance, so every facing taxel queries the
/// surface anew (the worst case).
void BM_TaxelSenseInCupSixLinks(benchmark::State& state) {
  CupScene scene(Press::six, 16, true, 1e-3 * static_cast<double>(state.range(0)));
  std::vector<Eigen::Isometry3d> T_world_link(scene.robot.links.size());
  for (int link = 0; link < scene.robot.num_links(); ++link) T_world_link[link] = scene.dynamics.link_pose(link);
  std::vector<Eigen::Isometry3d> T_world_link_shifted = T_world_link;
  for (Eigen::Isometry3d& T : T_world_link_shifted) T.translation().x() += 2e-4;
  scene.skin.sense(scene.world);
  const bool moving = state.range(1) != 0;
  long long pressed = 0, calls = 0;
  for (auto _ : state) {
    const bool shifted = moving && (calls++ % 2 == 1);
    benchmark::DoNotOptimize(scene.skin.sense_taxels(shifted ? T_world_link_shifted : T_world_link, 0.0).data());
  }
  for (const double force_N : scene.skin.taxel_forces()) pressed += force_N > 0.0;
  state.counters["contacts"] = static_cast<double>(scene.skin.contacts().size());
  state.counters["pressed"] = static_cast<double>(pressed);
  state.counters["taxels"] = static_cast<double>(scene.skin.taxels().size());
}

/// A 60 s episode of the scene with the most contacts (ledge, 48 cells) with
/// the time-series and tactile-cloud recorders (in memory), run once:
/// peak_rss_mb is this process's peak resident set at its end (the target is
/// below 200 MB; the samples dominate it). Run it alone
/// (--benchmark_filter=60s) so that no earlier scene counts. Measured 89 MB
/// (668k samples); 88 MB (714k) with the grid unmerged, a 4-minute run.
void BM_Episode60sPeakMemory(benchmark::State& state) {
  for (auto _ : state) {
    CupScene scene(Press::ledge, 48);
    core::TactileCloudRecorder cloud;
    scene.episode->add_recorder(cloud);
    const long long steps = scene.episode->run(EpisodeOptions{.duration_s = 60.0});
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["samples"] = static_cast<double>(cloud.cloud().samples.size());
  }
  state.counters["peak_rss_mb"] = experiment::peak_rss_mb();
}

BENCHMARK(BM_EpisodeStepInCupNoContact)->Args({16, 1})->Args({48, 1})->Args({48, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpisodeStepInCupSixLinks)->Args({16, 1})->Args({48, 1})->Args({48, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpisodeStepInCupLedge)->Args({16, 1})->Args({48, 1})->Args({48, 0})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinSenseInCupSixLinks)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EpisodeStepInCupSixLinksTaxels)->Args({16, 4})->Args({48, 4})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TaxelSenseInCupSixLinks)->Args({4, 0})->Args({4, 1})->Args({2, 0})->Args({2, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Episode60sPeakMemory)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
