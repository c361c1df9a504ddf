#include "palpate/experiment/exploration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "palpate/control/arm_task.hpp"
#include "palpate/control/controller_factory.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/mesh_io.hpp"
#include "palpate/core/tactile_cloud_recorder.hpp"
#include "palpate/core/time_series_recorder.hpp"
#include "palpate/experiment/link_pose_recorder.hpp"
#include "palpate/experiment/progress_line.hpp"
#include "palpate/experiment/taxel_layout_file.hpp"
#include "palpate/experiment/touch_planner.hpp"
#include "palpate/experiment/touch_strategy.hpp"
#include "palpate/sim/arm_ik.hpp"
#include "palpate/sim/episode.hpp"
#include "palpate/sim/hand_layout.hpp"
#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/tactile_skin.hpp"
#include "palpate/sim/world.hpp"

namespace palpate::experiment {
namespace {

/// Farther than this from the first reference frame, the arm's start pose
/// does not reach it (m, rad).
constexpr double kReachPositionTolerance_m = 1e-3;
constexpr double kReachOrientationTolerance_rad = 1e-2;

/// The scene's reference frames for the arm task, each `until_touching` link
/// name resolved to the tactile links at or below it.
std::vector<control::ArmReference> arm_references(const Scene& scene, const sim::RobotModel& robot,
                                                  const control::HandArmLayout& layout) {
  // Every posture, also one no reference names: a mistake in it is the
  // scene's, whether or not this run uses it.
  for (const auto& [name, posture] : scene.hand_postures_rad)
    (void)hand_posture(scene, robot, name, layout.rest_posture, layout.first_hand_dof);
  std::vector<control::ArmReference> references;
  for (std::size_t i = 0; i < scene.references.size(); ++i) {
    control::ArmReference& reference = references.emplace_back();
    reference.T_world_palm = scene.references[i].T_world_palm;
    reference.wait_s = scene.references[i].wait_s;
    if (!scene.references[i].hand_posture.empty())
      reference.rest_posture = hand_posture(scene, robot, scene.references[i].hand_posture, layout.rest_posture,
                                           layout.first_hand_dof);
    for (const std::string& name : scene.references[i].until_touching) {
      const std::string key = "references[" + std::to_string(i) + "].until_touching";
      const std::optional<int> root = robot.find_link(name);
      if (!root) throw core::InputError(scene.file, key + ": no link '" + name + "' in the robot");
      std::vector<int>& group = reference.until_touching.emplace_back();
      for (const geometry::LinkPrimitive& surface : layout.tactile_surfaces)
        if (sim::in_subtree(robot, surface.link, *root)) group.push_back(surface.link);
      if (group.empty()) throw core::InputError(scene.file, key + ": no tactile link at or below '" + name + "'");
    }
  }
  return references;
}

/// Everything a run needs, read and checked before anything is written.
struct PreparedRun {
  Scene scene;
  sim::WorldOptions world_options;
  sim::RobotModel robot;
  core::TriangleMesh object;
  Eigen::VectorXd q0;
  /// The touch planner of a `random` or `next-best-touch` run (the
  /// controller's arm task asks it for references, and it records every
  /// step; it outlives the controller); null for `fixed`.
  std::unique_ptr<TouchPlanner> planner;
  std::unique_ptr<control::Controller> controller;
};

/// The scene's strategy: its exploration's, or "fixed" without one.
std::string strategy_of(const Scene& scene) { return scene.exploration ? scene.exploration->strategy : "fixed"; }

/// The scene with the settings' overrides; an error about an overridden
/// value names the ExploreSettings field, not the scene's key.
Scene override_scene(const Scene& scene_in, const ExploreSettings& settings) {
  Scene scene = scene_in;
  if (settings.controller) {
    // Named here: the scene file, which the factory's error would name, did not choose it.
    core::require(control::is_controller_name(*settings.controller), "ExploreSettings::controller",
                  "unknown controller '" + *settings.controller + "' (controllers: " + control::controller_name_list() +
                      ")");
    scene.controller = *settings.controller;
  }
  if (settings.seed) scene.seed = *settings.seed;
  if (settings.strategy) {
    const std::string problem = touch_strategy_problem(*settings.strategy);
    core::require(problem.empty(), "ExploreSettings::strategy", problem);
    // Assigned, not emplaced: clang does not see the nested type as
    // default-constructible inside optional<> while Scene is incomplete.
    const bool was_fixed = strategy_of(scene) == "fixed";
    if (!scene.exploration) {
      scene.exploration = Scene::Exploration{};
      scene.exploration->references_duration_s = scene.duration_s;
    }
    Scene::Exploration& exploration = *scene.exploration;
    exploration.strategy = *settings.strategy;
    const bool fixed = exploration.strategy == "fixed";
    core::require(fixed || exploration.region.has_value(), "ExploreSettings::strategy",
                  "strategy '" + *settings.strategy + "' needs the scene's exploration.region");
    // A planner explores for the budget, the references take their duration.
    if (fixed && !was_fixed && exploration.references_duration_s) {
      scene.duration_s = *exploration.references_duration_s;
      scene.written.add("EpisodeOptions::duration_s", "duration_s", scene.file, 0);
    } else if (!fixed && was_fixed && !settings.budget_s && !settings.duration_s) {
      core::require(exploration.budget_s.has_value(), "ExploreSettings::strategy",
                    "strategy '" + *settings.strategy + "' needs a budget (the scene's exploration.budget_s, or --budget)");
      scene.duration_s = *exploration.budget_s;
      scene.written.add("EpisodeOptions::duration_s", "exploration.budget_s", scene.file, exploration.budget_line);
    }
    core::require(!fixed || scene.duration_s > 0.0 || settings.duration_s, "ExploreSettings::strategy",
                  "strategy 'fixed' needs the scene's duration_s");
  }
  if (scene.exploration && scene.exploration->strategy != "fixed")
    for (const auto& [key, parameter] : scene.exploration->planner_parameters) {
      scene.controller_parameters[key] = parameter.value;
      scene.written.add("controller.parameters." + key, "exploration.parameters." + key, scene.file, parameter.line);
    }
  if (settings.budget_s) {
    core::require(!settings.duration_s, "ExploreSettings::budget_s", "give the budget or the duration, not both");
    scene.duration_s = *settings.budget_s;
    scene.written.add("EpisodeOptions::duration_s", "ExploreSettings::budget_s");
  }
  if (settings.duration_s) {
    scene.duration_s = *settings.duration_s;
    scene.written.add("EpisodeOptions::duration_s", "ExploreSettings::duration_s");
  }
  validate_scene_settings(scene);
  return scene;
}

/// The scene's controller; an error about a parameter names its key and line.
std::unique_ptr<control::Controller> make_scene_controller(const Scene& scene, const control::HandArmLayout& layout,
                                                           std::vector<control::ArmReference> references,
                                                           control::ReferenceSource* source) {
  try {
    return control::make_controller(scene.controller, scene.controller_parameters, layout, std::move(references), source);
  } catch (const core::OptionError& error) {
    scene.written.rethrow(core::OptionError("controller.parameters." + error.name(), error.problem()));
  } catch (const core::InputError& error) {
    throw core::InputError(scene.file, std::string("controller: ") + error.what());
  }
}

PreparedRun prepare(const Scene& scene_in, const ExploreSettings& settings) {
  settings.occupancy_options.validate();
  PreparedRun prepared;
  Scene& scene = prepared.scene;
  scene = override_scene(scene_in, settings);
  scene.T_world_object = draw_object_pose(scene.T_world_object, scene.object_placement_noise, scene.seed);

  sim::WorldOptions& world_options = prepared.world_options;
  world_options = scene_world_options(scene);
  prepared.robot = build_scene_robot(scene);
  const sim::RobotModel& robot = prepared.robot;
  prepared.object = core::read_mesh(scene.object_mesh);
  Eigen::VectorXd& q0 = prepared.q0;
  q0 = initial_posture(scene, robot);
  control::HandArmLayout layout = sim::hand_arm_layout(robot, q0, world_options.time_step_s);
  const std::string strategy = strategy_of(scene);
  const bool planned = strategy != "fixed";
  std::vector<control::ArmReference> touches;
  if (planned) {
    if (layout.first_hand_dof == 0 || layout.palm_link < 0)
      throw core::InputError(scene.file, "exploration.strategy: '" + strategy + "' needs an arm and a palm");
    std::vector<int> tactile_links;
    for (const geometry::LinkPrimitive& surface : layout.tactile_surfaces) tactile_links.push_back(surface.link);
    // The planner gets the region, the kinematics, the tactile links and the
    // seed, and records what the skin senses: no mesh, no scene.
    const std::string& plunge_posture = scene.exploration->plunge_posture;
    prepared.planner = std::make_unique<TouchPlanner>(
        strategy == "random" ? TouchChoice::random : TouchChoice::next_best, *scene.exploration->region,
        TouchKinematics{robot, scene.T_world_base, layout.palm_link, layout.first_hand_dof, q0,
                        plunge_posture.empty() ? Eigen::VectorXd()
                                               : hand_posture(scene, robot, plunge_posture, layout.rest_posture,
                                                              layout.first_hand_dof)},
        std::move(tactile_links), scene.seed, scene.exploration->touch);
    touches = prepared.planner->first_references();
    if (touches.empty())
      throw core::InputError(scene.file, "exploration.region: the arm reaches no approach drawn in the region");
  }
  const std::optional<Eigen::Isometry3d> T_world_start =
      planned ? std::optional(touches.front().T_world_palm)
              : scene.references.empty() ? std::nullopt : std::optional(scene.references.front().T_world_palm);
  if (layout.first_hand_dof > 0 && T_world_start) {
    double position_error_m = 0.0, orientation_error_rad = 0.0;
    q0 = sim::solve_arm_ik(robot, scene.T_world_base, layout.palm_link, *T_world_start, q0,
                      layout.first_hand_dof, &position_error_m, &orientation_error_rad);
    if (position_error_m > kReachPositionTolerance_m || orientation_error_rad > kReachOrientationTolerance_rad) {
      std::ostringstream text;
      text << "references: the arm cannot reach the first reference frame (" << position_error_m * 1e3
           << " mm, " << orientation_error_rad << " rad away)";
      throw core::InputError(scene.file, text.str());
    }
    layout.rest_posture = q0;
  }
  std::vector<control::ArmReference> references = planned ? std::move(touches) : arm_references(scene, robot, layout);
  prepared.controller = make_scene_controller(scene, layout, std::move(references), prepared.planner.get());
  return prepared;
}

}  // namespace

void check_explore(const Scene& scene, const ExploreSettings& settings) { static_cast<void>(prepare(scene, settings)); }

ExploreResult explore(const Scene& scene_in, const std::filesystem::path& out_dir, const ExploreSettings& settings) {
  PreparedRun prepared = prepare(scene_in, settings);
  const Scene& scene = prepared.scene;
  const sim::RobotModel& robot = prepared.robot;
  const sim::WorldOptions& world_options = prepared.world_options;
  const Eigen::VectorXd& q0 = prepared.q0;

  sim::World world(robot, scene.T_world_base, world_options);
  world.add_static_mesh(prepared.object, scene.T_world_object);
  world.set_state(q0, Eigen::VectorXd::Zero(robot.num_dofs()));
  sim::MultibodyDynamics dynamics(robot, scene.T_world_base, world_options.gravity_m_s2);
  sim::TactileSkin skin(robot, scene.sensor, world_options.time_step_s, scene.seed);
  skin.set_object(prepared.object, scene.T_world_object);

  RunDirectory run(out_dir);
  if (skin.has_taxels()) write_taxel_layout(run.file("taxels.json"), robot, scene.sensor, skin.taxels());
  core::TactileCloudRecorder cloud({run.file("tactile.pcd"), run.file("tactile.ply")});
  core::TimeSeriesRecorder series(run.file("timeseries.csv"));
  sim::Episode episode(robot, world, dynamics, skin, *prepared.controller);
  episode.add_recorder(cloud);
  episode.add_recorder(series);
  LinkPoseRecorder poses(trajectory_links(robot), scene.T_world_object, world_options.time_step_s,
                         run.file("links.json"), run.file("trajectory.csv"));
  episode.add_recorder(poses);
  std::optional<reconstruct::OccupancyRecorder> occupancy;
  if (settings.occupancy) {
    occupancy.emplace(sim::hand_primitives(robot), run.file("occupancy.bt"), settings.occupancy_options);
    episode.add_recorder(*occupancy);
  }
  if (prepared.planner) episode.add_recorder(*prepared.planner);
  std::optional<ProgressLine> progress;
  if (settings.progress_line) {
    const TouchPlanner* planner = prepared.planner.get();
    progress.emplace(scene.duration_s,
                     planner ? std::function<ProgressLine::Touches()>([planner] {
                       return ProgressLine::Touches{planner->touches(), planner->occupied_m3()};
                     })
                             : std::function<ProgressLine::Touches()>());
    episode.add_recorder(*progress);
  }
  std::vector<std::unique_ptr<core::StepRecorder>> extra;
  for (const RecorderFactory& make : settings.recorders) {
    extra.push_back(make(run, robot));
    episode.add_recorder(*extra.back());
  }

  RunRecord info;
  // Absolute, so that the record is read the same from any directory.
  info.scene = std::filesystem::absolute(scene.file).lexically_normal().string();
  info.controller = scene.controller;
  info.strategy = strategy_of(scene);
  info.seed = scene.seed;
  info.object_mesh = std::filesystem::absolute(scene.object_mesh).lexically_normal().string();
  info.T_world_object = scene.T_world_object;
  const auto start = std::chrono::steady_clock::now();
  try {
    episode.run(sim::EpisodeOptions{.duration_s = scene.duration_s});
  } catch (const sim::SimulationDiverged& diverged) {
    info.status = "diverged";
    info.error = diverged.what();
  }
  info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  info.sim_s = world.time_s();
  info.summary = core::contact_statistics(series.rows());
  for (const control::ArmEvent& event : prepared.controller->arm_events()) {
    const std::string link = event.link >= 0 && event.link < static_cast<int>(robot.links.size())
                                 ? robot.links[static_cast<std::size_t>(event.link)].name
                                 : "";
    info.events.push_back({event.t_s, control::arm_event_name(event.kind), link, event.force_N});
  }
  if (prepared.planner) info.approaches = prepared.planner->approaches();
  run.commit(info);
  return {run.final_path(), info};
}

}  // namespace palpate::experiment
