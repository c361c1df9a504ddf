#include "palpate/sim/exploration.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "palpate/control/arm_task.hpp"
#include "palpate/control/controller_factory.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/mesh_io.hpp"
#include "palpate/core/tactile_cloud_recorder.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/sim/episode.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/tactile_skin.hpp"
#include "palpate/sim/world.hpp"

namespace palpate::sim {
namespace {

/// Within this, the IK's start pose counts as the first reference (m, rad).
constexpr double kIkPositionTolerance_m = 1e-4;
constexpr double kIkOrientationTolerance_rad = 1e-3;

std::optional<control::LinkSurface> link_surface(const RobotModel& robot, int link) {
  for (const CollisionShape& shape : robot.links[link].collisions) {
    control::LinkSurface surface;
    surface.link = link;
    surface.T_link_shape = shape.T_link_shape;
    if (const auto* box = std::get_if<BoxGeometry>(&shape.geometry)) {
      surface.kind = control::LinkSurface::Kind::box;
      surface.half_extents_m = 0.5 * box->size_m;
    } else if (const auto* sphere = std::get_if<SphereGeometry>(&shape.geometry)) {
      surface.kind = control::LinkSurface::Kind::sphere;
      surface.half_extents_m = Eigen::Vector3d::Constant(sphere->radius_m);
    } else if (const auto* cylinder = std::get_if<CylinderGeometry>(&shape.geometry)) {
      surface.kind = control::LinkSurface::Kind::cylinder;
      surface.half_extents_m = {cylinder->radius_m, cylinder->radius_m, 0.5 * cylinder->length_m};
    } else {
      continue;  // meshes: the controller has no surface model for them
    }
    return surface;
  }
  return std::nullopt;
}

}  // namespace

bool in_subtree(const RobotModel& robot, int link, int root) {
  for (int i = link; i >= 0; i = robot.links[i].parent)
    if (i == root) return true;
  return false;
}

control::HandArmLayout hand_arm_layout(const RobotModel& robot, const Eigen::VectorXd& rest_posture,
                                       double time_step_s) {
  const std::optional<int> palm = robot.find_link(kPalmLink);
  if (!palm) throw core::InputError(robot.source, std::string("the hand has no link '") + kPalmLink + "'");
  control::HandArmLayout layout;
  layout.n = robot.num_dofs();
  layout.palm_link = *palm;
  layout.rest_posture = rest_posture;
  layout.time_step_s = time_step_s;
  layout.first_hand_dof = layout.n;
  for (int d = 0; d < layout.n; ++d)
    if (in_subtree(robot, robot.dof_joint(d).child_link, *palm)) {
      layout.first_hand_dof = d;
      break;
    }
  for (int d = layout.first_hand_dof; d < layout.n; ++d)
    if (!in_subtree(robot, robot.dof_joint(d).child_link, *palm))
      throw core::InputError(robot.source, "joint " + robot.dof_joint(d).name + " of the arm comes after the hand's");
  if (layout.first_hand_dof == layout.n) throw core::InputError(robot.source, "the hand has no joints");
  for (int link = 0; link < robot.num_links(); ++link)
    if (robot.links[link].tactile)
      if (auto surface = link_surface(robot, link)) layout.tactile_surfaces.push_back(*surface);
  return layout;
}

Eigen::VectorXd solve_arm_ik(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, int link,
                             const Eigen::Isometry3d& T_world_target, const Eigen::VectorXd& q_seed, int num_arm_dofs,
                             double* position_error_m, double* orientation_error_rad) {
  constexpr int kIterations = 500;
  constexpr double kDamping = 0.02, kMaxStep_rad = 0.1, kSeedPull = 0.1;
  // Metres and radians weighted alike: 1 rad ~ 0.1 m at the hand.
  constexpr double kRotationWeight = 0.1;
  MultibodyDynamics dynamics(robot, T_world_base, Eigen::Vector3d::Zero());
  const int n = robot.num_dofs();
  Eigen::VectorXd q = q_seed;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::Matrix3Xd J_v(3, n), J_w(3, n), J_p(3, n), J_d(3, n);
  Eigen::MatrixXd J(6, num_arm_dofs);
  Eigen::Matrix<double, 6, 1> error;
  for (int iteration = 0; iteration <= kIterations; ++iteration) {
    dynamics.set_state(q, zero);
    const Eigen::Isometry3d T = dynamics.link_pose(link);
    error.head<3>() = T_world_target.translation() - T.translation();
    error.tail<3>() = kRotationWeight * control::rotation_error(T_world_target.linear(), T.linear());
    if (error.head<3>().norm() < kIkPositionTolerance_m &&
        error.tail<3>().norm() < kRotationWeight * kIkOrientationTolerance_rad)
      break;
    if (iteration == kIterations) break;
    dynamics.point_jacobian(link, T.translation(), J_v);
    control::angular_jacobian(dynamics, link, J_w, J_p, J_d);
    J.topRows<3>() = J_v.leftCols(num_arm_dofs);
    J.bottomRows<3>() = kRotationWeight * J_w.leftCols(num_arm_dofs);
    const Eigen::Matrix<double, 6, 6> JJt =
        J * J.transpose() + kDamping * kDamping * Eigen::Matrix<double, 6, 6>::Identity();
    // The task step, plus (in the first half) a pull toward the seed in the
    // task's null space, so that the solution stays on the seed's branch
    // (elbow, wrist); the damped inverse lets some of the pull leak into the
    // task, so the second half converges without it.
    const Eigen::MatrixXd J_pinv = J.transpose() * JJt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
    Eigen::VectorXd step = J_pinv * error;
    if (iteration < kIterations / 2)
      step += kSeedPull * (Eigen::MatrixXd::Identity(num_arm_dofs, num_arm_dofs) - J_pinv * J) *
              (q_seed.head(num_arm_dofs) - q.head(num_arm_dofs));
    if (const double largest = step.cwiseAbs().maxCoeff(); largest > kMaxStep_rad) step *= kMaxStep_rad / largest;
    for (int d = 0; d < num_arm_dofs; ++d)
      q[d] = std::clamp(q[d] + step[d], robot.dof_joint(d).lower_rad, robot.dof_joint(d).upper_rad);
  }
  dynamics.set_state(q, zero);
  const Eigen::Isometry3d T = dynamics.link_pose(link);
  if (position_error_m) *position_error_m = (T_world_target.translation() - T.translation()).norm();
  if (orientation_error_rad)
    *orientation_error_rad = control::rotation_error(T_world_target.linear(), T.linear()).norm();
  return q;
}

namespace {

/// The scene's reference frames for the arm task, each `until_touching` link
/// name resolved to the tactile links at or below it.
std::vector<control::ArmReference> arm_references(const Scene& scene, const RobotModel& robot,
                                                  const control::HandArmLayout& layout) {
  std::vector<control::ArmReference> references;
  for (std::size_t i = 0; i < scene.references.size(); ++i) {
    control::ArmReference& reference = references.emplace_back();
    reference.T_world_palm = scene.references[i].T_world_palm;
    for (const std::string& name : scene.references[i].until_touching) {
      const std::string key = "references[" + std::to_string(i) + "].until_touching";
      const std::optional<int> root = robot.find_link(name);
      if (!root) throw core::InputError(scene.file, key + ": no link '" + name + "' in the robot");
      std::vector<int>& group = reference.until_touching.emplace_back();
      for (const control::LinkSurface& surface : layout.tactile_surfaces)
        if (in_subtree(robot, surface.link, *root)) group.push_back(surface.link);
      if (group.empty()) throw core::InputError(scene.file, key + ": no tactile link at or below '" + name + "'");
    }
  }
  return references;
}

/// Everything a run needs, read and checked before anything is written.
struct PreparedRun {
  Scene scene;
  WorldOptions world_options;
  RobotModel robot;
  core::TriangleMesh object;
  Eigen::VectorXd q0;
  std::unique_ptr<control::Controller> controller;
};

PreparedRun prepare(const Scene& scene_in, const ExploreSettings& settings) {
  PreparedRun prepared;
  Scene& scene = prepared.scene;
  scene = scene_in;
  if (settings.controller) {
    // Named here: the scene file, which the factory's error would name, did not choose it.
    if (!control::is_controller_name(*settings.controller))
      throw core::InputError(std::string("--controller"), "unknown controller '" + *settings.controller +
                                                              "' (controllers: " + control::controller_name_list() + ")");
    scene.controller = *settings.controller;
  }
  if (settings.seed) scene.seed = *settings.seed;
  scene.T_world_object = draw_object_pose(scene.T_world_object, scene.object_placement_noise, scene.seed);
  if (settings.duration_s) {
    if (!(*settings.duration_s > 0.0)) throw core::InputError(std::string("--duration"), "must be > 0 s");
    scene.duration_s = *settings.duration_s;
  }

  WorldOptions& world_options = prepared.world_options;
  world_options.friction_coefficient = scene.friction_coefficient;
  world_options.skin_stiffness_N_m = scene.skin_stiffness_N_m;
  world_options.skin_damping_N_s_m = scene.skin_damping_N_s_m;
  prepared.robot = build_scene_robot(scene);
  const RobotModel& robot = prepared.robot;
  prepared.object = core::read_mesh(scene.object_mesh);
  Eigen::VectorXd& q0 = prepared.q0;
  q0 = initial_posture(scene, robot);
  control::HandArmLayout layout = hand_arm_layout(robot, q0, world_options.time_step_s);
  if (layout.first_hand_dof > 0 && !scene.references.empty()) {
    double position_error_m = 0.0, orientation_error_rad = 0.0;
    q0 = solve_arm_ik(robot, scene.T_world_base, layout.palm_link, scene.references.front().T_world_palm, q0,
                      layout.first_hand_dof, &position_error_m, &orientation_error_rad);
    if (position_error_m > 1e-3 || orientation_error_rad > 1e-2) {
      std::ostringstream text;
      text << "references: the arm cannot reach the first reference frame (" << position_error_m * 1e3
           << " mm, " << orientation_error_rad << " rad away)";
      throw core::InputError(scene.file, text.str());
    }
    layout.rest_posture = q0;
  }
  std::vector<control::ArmReference> references = arm_references(scene, robot, layout);
  try {
    prepared.controller = control::make_controller(scene.controller, scene.controller_parameters, layout, std::move(references));
  } catch (const core::InputError& error) {
    throw core::InputError(scene.file, std::string("controller: ") + error.what());
  }
  return prepared;
}

}  // namespace

void check_explore(const Scene& scene, const ExploreSettings& settings) { static_cast<void>(prepare(scene, settings)); }

ExploreResult explore(const Scene& scene_in, const std::filesystem::path& out_dir, const ExploreSettings& settings) {
  PreparedRun prepared = prepare(scene_in, settings);
  const Scene& scene = prepared.scene;
  const RobotModel& robot = prepared.robot;
  const WorldOptions& world_options = prepared.world_options;
  const Eigen::VectorXd& q0 = prepared.q0;

  World world(robot, scene.T_world_base, world_options);
  world.add_static_mesh(prepared.object, scene.T_world_object);
  world.set_state(q0, Eigen::VectorXd::Zero(robot.num_dofs()));
  MultibodyDynamics dynamics(robot, scene.T_world_base, world_options.gravity_m_s2);
  TactileSkin skin(robot, scene.sensor, world_options.time_step_s, scene.seed);

  RunDirectory run(out_dir);
  core::TactileCloudRecorder cloud({run.file("tactile.pcd"), run.file("tactile.ply")});
  core::TimeSeriesRecorder series(run.file("timeseries.csv"));
  Episode episode(robot, world, dynamics, skin, *prepared.controller);
  episode.add_recorder(cloud);
  episode.add_recorder(series);
  std::vector<std::unique_ptr<core::StepRecorder>> extra;
  for (const RecorderFactory& make : settings.recorders) {
    extra.push_back(make(run, robot));
    episode.add_recorder(*extra.back());
  }

  RunInfo info;
  // Absolute, so that the record is read the same from any directory.
  info.scene = std::filesystem::absolute(scene.file).lexically_normal().string();
  info.controller = scene.controller;
  info.seed = scene.seed;
  info.object_mesh = std::filesystem::absolute(scene.object_mesh).lexically_normal().string();
  info.T_world_object = scene.T_world_object;
  const auto start = std::chrono::steady_clock::now();
  try {
    episode.run(EpisodeOptions{.duration_s = scene.duration_s});
  } catch (const SimulationDiverged& diverged) {
    info.status = "diverged";
    info.error = diverged.what();
  }
  info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.sim_s = world.time_s();
  info.summary = core::contact_statistics(series.rows());
  run.commit(info);
  return {run.final_path(), info};
}

}  // namespace palpate::sim
