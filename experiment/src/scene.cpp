#include "palpate/experiment/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <vector>

#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/sim/episode.hpp"
#include "palpate/sim/compose.hpp"
#include "palpate/sim/urdf_loader.hpp"
#include "palpate/core/text_file.hpp"
#include "palpate/experiment/touch_strategy.hpp"
#include "yaml_reader.hpp"

namespace palpate::experiment {
namespace {

namespace fs = std::filesystem;
using yaml::join;
using yaml::Reader;

/// Reads the number at `node` into `value`, noting that scene key `key` sets
/// options field `field`, so that validate() errors name the key and its line.
void read_setting(const Reader& r, const YAML::Node& node, const std::string& key, const char* field, double& value,
                  Scene& scene) {
  value = r.number(node, key);
  scene.written.add(field, key, r.source(), r.line(node));
}

void read_robot(const Reader& r, const YAML::Node& robot, Scene& scene) {
  r.check_map(robot, "robot", {"hand", "arm", "mount_link", "mount", "base"});
  scene.hand_urdf = r.file(r.required(robot, "robot", "hand"), "robot.hand");
  if (const YAML::Node arm = robot["arm"]) {
    scene.arm_urdf = r.file(arm, "robot.arm");
    scene.mount_link = r.text(r.required(robot, "robot", "mount_link"), "robot.mount_link");
  } else if (const YAML::Node mount_link = robot["mount_link"]) {
    r.fail(mount_link, "key 'robot.mount_link' needs 'robot.arm'");
  }
  if (const YAML::Node mount = robot["mount"]) scene.T_mount_hand = r.pose(mount, "robot.mount");
  if (const YAML::Node base = robot["base"]) scene.T_world_base = r.pose(base, "robot.base");
}

void read_sensor(const Reader& r, const YAML::Node& sensor, Scene& scene) {
  r.check_map(sensor, "sensor",
              {"tactile_links", "force_threshold_N", "position_noise_m", "normal_noise", "force_noise_N", "stiffness_N_m",
               "damping_N_s_m", "taxel_pitch_m", "taxel_faces", "taxel_compression_m", "taxel_min_move_m"});
  if (const YAML::Node links = sensor["tactile_links"]) {
    if (!links.IsSequence()) r.fail(links, "key 'sensor.tactile_links': expected a list of link names");
    for (const YAML::Node& link : links) scene.tactile_links.push_back(r.text(link, "sensor.tactile_links"));
  }
  sim::SensorModel& model = scene.sensor;
  const auto setting = [&](const char* key, const char* field, double& value) {
    if (const YAML::Node v = sensor[key]) read_setting(r, v, std::string("sensor.") + key, field, value, scene);
  };
  setting("force_threshold_N", "SensorModel::force_threshold_N", model.force_threshold_N);
  setting("position_noise_m", "SensorModel::position_noise_m", model.position_noise_m);
  setting("normal_noise", "SensorModel::normal_noise", model.normal_noise);
  setting("force_noise_N", "SensorModel::force_noise_N", model.force_noise_N);
  setting("stiffness_N_m", "WorldOptions::skin_stiffness_N_m", scene.skin_stiffness_N_m);
  setting("damping_N_s_m", "WorldOptions::skin_damping_N_s_m", scene.skin_damping_N_s_m);
  setting("taxel_pitch_m", "SensorModel::taxel_pitch_m", model.taxel_pitch_m);
  setting("taxel_compression_m", "SensorModel::taxel_compression_m", model.taxel_compression_m);
  setting("taxel_min_move_m", "SensorModel::taxel_min_move_m", model.taxel_min_move_m);
  if (const YAML::Node faces = sensor["taxel_faces"]) {
    const std::string name = r.text(faces, "sensor.taxel_faces");
    if (name == sim::taxel_faces_name(sim::TaxelFaces::palm)) {
      model.taxel_faces = sim::TaxelFaces::palm;
    } else if (name == sim::taxel_faces_name(sim::TaxelFaces::all)) {
      model.taxel_faces = sim::TaxelFaces::all;
    } else {
      r.fail(faces, "key 'sensor.taxel_faces': expected palm or all, got '" + name + "'");
    }
  }
}

/// The largest exploration budget, s (half an hour of simulated time).
constexpr double kMaxBudget_s = 1800.0;

/// The keys of `exploration.touch`, each the TouchOptions field of its name.
constexpr std::pair<const char*, double TouchOptions::*> kTouchNumbers[] = {
    {"clearance_m", &TouchOptions::clearance_m},
    {"press_m", &TouchOptions::press_m},
    {"stroke_m", &TouchOptions::stroke_m},
    {"stroke_off_contact_m", &TouchOptions::stroke_off_contact_m},
    {"max_yaw_rad", &TouchOptions::max_yaw_rad},
    {"max_tilt_rad", &TouchOptions::max_tilt_rad},
    {"map_resolution_m", &TouchOptions::map_resolution_m},
    {"travel_scale_m", &TouchOptions::travel_scale_m},
    {"descent_speed_fraction", &TouchOptions::descent_speed_fraction},
    {"press_speed_fraction", &TouchOptions::press_speed_fraction},
    {"stroke_speed_fraction", &TouchOptions::stroke_speed_fraction},
    {"plunge_fraction", &TouchOptions::plunge_fraction},
    {"side_fraction", &TouchOptions::side_fraction},
    {"plunge_open_s", &TouchOptions::plunge_open_s},
    {"plunge_turn_rad", &TouchOptions::plunge_turn_rad},
    {"plunge_turn_speed_fraction", &TouchOptions::plunge_turn_speed_fraction},
};
constexpr std::pair<const char*, int TouchOptions::*> kTouchCounts[] = {
    {"max_draws", &TouchOptions::max_draws},
    {"candidates", &TouchOptions::candidates},
};
/// The largest count a touch key takes (draws per touch).
constexpr std::uint64_t kMaxTouchCount = 100000;

void read_touch(const Reader& r, const YAML::Node& touch, TouchOptions& options, Scene& scene) {
  std::vector<const char*> keys;
  for (const auto& [key, field] : kTouchNumbers) keys.push_back(key);
  for (const auto& [key, field] : kTouchCounts) keys.push_back(key);
  r.check_map(touch, "exploration.touch", keys);
  for (const auto& [key, field] : kTouchNumbers)
    if (const YAML::Node v = touch[key])
      read_setting(r, v, std::string("exploration.touch.") + key, (std::string("TouchOptions::") + key).c_str(),
                   options.*field, scene);
  for (const auto& [key, field] : kTouchCounts)
    if (const YAML::Node v = touch[key]) {
      const std::string path = std::string("exploration.touch.") + key;
      const std::uint64_t count = r.count(v, path);
      if (count > kMaxTouchCount) r.fail(v, "key '" + path + "': at most " + std::to_string(kMaxTouchCount) + ", got " + v.Scalar());
      options.*field = static_cast<int>(count);
      scene.written.add(std::string("TouchOptions::") + key, path, r.source(), r.line(v));
    }
}

void read_exploration(const Reader& r, const YAML::Node& exploration, Scene& scene) {
  r.check_map(exploration, "exploration", {"strategy", "region", "budget_s", "parameters", "touch", "plunge_posture"});
  scene.exploration = Scene::Exploration{};  // not emplace(): see the region below
  Scene::Exploration& read = *scene.exploration;
  const YAML::Node strategy = r.required(exploration, "exploration", "strategy");
  read.strategy = r.text(strategy, "exploration.strategy");
  if (const std::string problem = touch_strategy_problem(read.strategy); !problem.empty())
    r.fail(strategy, "key 'exploration.strategy': " + problem);
  if (const YAML::Node region = exploration["region"]) {
    r.check_map(region, "exploration.region", {"center", "size"});
    // Assigned, not emplaced: clang does not see the nested Region as
    // default-constructible inside optional<> while Scene is incomplete.
    read.region = Scene::Region{};
    Scene::Region& box = *read.region;
    box.center_m = r.vector3(r.required(region, "exploration.region", "center"), "exploration.region.center");
    const YAML::Node size = r.required(region, "exploration.region", "size");
    box.size_m = r.vector3(size, "exploration.region.size");
    if (!(box.size_m.array() > 0.0).all())
      r.fail(size, "key 'exploration.region.size': every edge must be > 0 m, got [" + core::format_number(box.size_m.x()) +
                       ", " + core::format_number(box.size_m.y()) + ", " + core::format_number(box.size_m.z()) + "]");
  } else if (read.strategy != "fixed") {
    r.fail(exploration, "missing key 'exploration.region' (strategy '" + read.strategy + "' draws its touches there)");
  }
  if (const YAML::Node parameters = exploration["parameters"]) {
    if (!parameters.IsMap()) r.fail(parameters, "key 'exploration.parameters': expected a map");
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
      const std::string key = r.text(it->first, "exploration.parameters");
      read.planner_parameters[key] = {r.text(it->second, "exploration.parameters." + key), r.line(it->first)};
    }
  }
  if (const YAML::Node touch = exploration["touch"]) read_touch(r, touch, read.touch, scene);
  if (const YAML::Node posture = exploration["plunge_posture"]) {
    read.plunge_posture = r.text(posture, "exploration.plunge_posture");
    if (!scene.hand_postures_rad.contains(read.plunge_posture))
      r.fail(posture, "key 'exploration.plunge_posture': no posture '" + read.plunge_posture + "' in hand_postures");
  }
  const YAML::Node budget = exploration["budget_s"];
  if (!budget) {
    if (read.strategy != "fixed")
      r.fail(exploration, "missing key 'exploration.budget_s' (strategy '" + read.strategy + "' explores for it)");
    return;
  }
  const double budget_s = r.number(budget, "exploration.budget_s");
  if (!(budget_s > 0.0 && budget_s <= kMaxBudget_s))
    r.fail(budget, "key 'exploration.budget_s': must be in (0, 1800] s, got " + core::format_number(budget_s));
  read.budget_s = budget_s;
  read.budget_line = r.line(budget);
}

/// A map of joint name to angle (rad) at `path`.
std::map<std::string, double> read_joint_angles(const Reader& r, const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) r.fail(node, "key '" + path + "': expected a map of joint name to angle");
  std::map<std::string, double> angles_rad;
  for (auto it = node.begin(); it != node.end(); ++it)
    angles_rad[it->first.Scalar()] = r.number(it->second, path + "." + it->first.Scalar());
  return angles_rad;
}

Scene read_scene(const YAML::Node& root, const Reader& r) {
  Scene scene;
  scene.file = r.source();
  scene.name = r.source().stem().string();
  r.check_map(root, "", {"name", "robot", "initial_posture", "hand_postures", "object", "sensor", "controller",
                         "references", "exploration", "duration_s", "seed", "friction"});
  if (const YAML::Node name = root["name"]) scene.name = r.text(name, "name");
  read_robot(r, r.required(root, "", "robot"), scene);
  if (const YAML::Node posture = root["initial_posture"])
    scene.initial_posture_rad = read_joint_angles(r, posture, "initial_posture");
  if (const YAML::Node postures = root["hand_postures"]) {
    if (!postures.IsMap()) r.fail(postures, "key 'hand_postures': expected a map of posture name to joint angles");
    for (auto it = postures.begin(); it != postures.end(); ++it)
      scene.hand_postures_rad[it->first.Scalar()] =
          read_joint_angles(r, it->second, "hand_postures." + it->first.Scalar());
  }
  const YAML::Node object = r.required(root, "", "object");
  r.check_map(object, "object", {"mesh", "pose", "placement_noise"});
  scene.object_mesh = r.file(r.required(object, "object", "mesh"), "object.mesh");
  if (const YAML::Node pose = object["pose"]) scene.T_world_object = r.pose(pose, "object.pose");
  if (const YAML::Node noise = object["placement_noise"]) {
    r.check_map(noise, "object.placement_noise", {"xy_m", "yaw_rad"});
    PlacementNoise& placement = scene.object_placement_noise;
    if (const YAML::Node v = noise["xy_m"])
      read_setting(r, v, "object.placement_noise.xy_m", "PlacementNoise::xy_m", placement.xy_m, scene);
    if (const YAML::Node v = noise["yaw_rad"])
      read_setting(r, v, "object.placement_noise.yaw_rad", "PlacementNoise::yaw_rad", placement.yaw_rad, scene);
  }
  if (const YAML::Node sensor = root["sensor"]) read_sensor(r, sensor, scene);
  const YAML::Node controller = r.required(root, "", "controller");
  r.check_map(controller, "controller", {"name", "parameters"});
  scene.controller = r.text(r.required(controller, "controller", "name"), "controller.name");
  if (const YAML::Node parameters = controller["parameters"]) {
    if (!parameters.IsMap()) r.fail(parameters, "key 'controller.parameters': expected a map");
    for (auto it = parameters.begin(); it != parameters.end(); ++it) {
      const std::string key = it->first.Scalar();
      scene.controller_parameters[key] = r.text(it->second, "controller.parameters." + key);
      scene.written.add("controller.parameters." + key, "controller.parameters." + key, r.source(), r.line(it->first));
    }
  }
  if (const YAML::Node references = root["references"]) {
    if (!references.IsSequence()) r.fail(references, "key 'references': expected a list of poses");
    for (std::size_t i = 0; i < references.size(); ++i) {
      const std::string path = "references[" + std::to_string(i) + "]";
      Scene::Reference& reference = scene.references.emplace_back();
      reference.T_world_palm = r.pose(references[i], path, {"xyz", "rpy", "until_touching", "wait_s", "hand_posture"});
      if (const YAML::Node wait = references[i]["wait_s"]) {
        reference.wait_s = r.number(wait, path + ".wait_s");
        if (!(reference.wait_s >= 0.0 && reference.wait_s <= 1800.0))
          r.fail(wait, "key '" + path + ".wait_s': must be in [0, 1800] s, got " + core::format_number(reference.wait_s));
      }
      if (const YAML::Node posture = references[i]["hand_posture"]) {
        reference.hand_posture = r.text(posture, path + ".hand_posture");
        if (!scene.hand_postures_rad.contains(reference.hand_posture))
          r.fail(posture, "key '" + path + ".hand_posture': no posture '" + reference.hand_posture +
                              "' in hand_postures");
      }
      std::vector<std::string>& links = reference.until_touching;
      if (const YAML::Node touching = references[i]["until_touching"]) {
        if (!touching.IsSequence() || touching.size() == 0)
          r.fail(touching, "key '" + path + ".until_touching': expected a list of link names");
        for (const YAML::Node& link : touching) links.push_back(r.text(link, path + ".until_touching"));
      }
    }
  }
  const YAML::Node duration = root["duration_s"];
  if (const YAML::Node exploration = root["exploration"]) {
    read_exploration(r, exploration, scene);
    Scene::Exploration& read = *scene.exploration;
    if (duration) {
      const double duration_s = r.number(duration, "duration_s");
      if (!(duration_s > 0.0 && duration_s <= kMaxBudget_s))
        r.fail(duration, "key 'duration_s': must be in (0, 1800], got " + core::format_number(duration_s));
      read.references_duration_s = duration_s;
    } else if (read.strategy == "fixed") {
      r.fail(exploration, "missing key 'duration_s' (strategy 'fixed' tracks the references for it)");
    }
    // The run lasts the budget when a planner chooses the touches, the
    // references' duration when they are the scene's.
    if (read.strategy == "fixed")
      read_setting(r, duration, "duration_s", "EpisodeOptions::duration_s", scene.duration_s, scene);
    else
      read_setting(r, exploration["budget_s"], "exploration.budget_s", "EpisodeOptions::duration_s", scene.duration_s,
                   scene);
  } else {
    read_setting(r, r.required(root, "", "duration_s"), "duration_s", "EpisodeOptions::duration_s", scene.duration_s,
                 scene);
  }
  if (const YAML::Node seed = root["seed"]) scene.seed = r.count(seed, "seed");
  if (const YAML::Node friction = root["friction"])
    read_setting(r, friction, "friction", "WorldOptions::friction_coefficient", scene.friction_coefficient, scene);
  validate_scene_settings(scene);
  return scene;
}

}  // namespace

sim::WorldOptions scene_world_options(const Scene& scene) {
  sim::WorldOptions options;
  options.friction_coefficient = scene.friction_coefficient;
  options.skin_stiffness_N_m = scene.skin_stiffness_N_m;
  options.skin_damping_N_s_m = scene.skin_damping_N_s_m;
  return options;
}

void validate_scene_settings(const Scene& scene) {
  scene.written.translate([&] {
    scene.sensor.validate();
    scene.object_placement_noise.validate();
    scene_world_options(scene).validate();
    sim::EpisodeOptions{.duration_s = scene.duration_s}.validate();
    if (scene.exploration) scene.exploration->touch.validate();
  });
}

Scene parse_scene(const std::string& yaml, const std::filesystem::path& source) {
  const Reader reader(source);
  const YAML::Node root = yaml::parse(yaml, source);
  if (!root || root.IsNull()) throw core::InputError(source, "empty scene");
  return read_scene(root, reader);
}

Scene load_scene(const std::filesystem::path& file) {
  return parse_scene(core::read_text_file(file, "scene"), file);
}

sim::RobotModel build_scene_robot(const Scene& scene) {
  sim::RobotModel hand = sim::load_urdf(scene.hand_urdf);
  sim::RobotModel robot = scene.arm_urdf.empty()
                         ? std::move(hand)
                         : sim::compose_robot(sim::load_urdf(scene.arm_urdf), scene.mount_link, hand, scene.T_mount_hand);
  if (!scene.tactile_links.empty()) {
    for (sim::LinkInfo& link : robot.links) link.tactile = false;
    for (const std::string& name : scene.tactile_links) {
      const std::optional<int> link = robot.find_link(name);
      if (!link) throw core::InputError(scene.file, "sensor.tactile_links: '" + name + "' is not a link of " + robot.source);
      robot.links[*link].tactile = true;
    }
  }
  return robot;
}

namespace {

/// Sets q's joints named in `posture`, each checked against its range; `key` names the map in errors.
void set_named_joints(const Scene& scene, const sim::RobotModel& robot, const std::map<std::string, double>& posture,
                      const std::string& key, Eigen::VectorXd& q, int first_allowed_dof = 0) {
  for (const auto& [name, value] : posture) {
    int dof = -1;
    for (int d = 0; d < robot.num_dofs(); ++d)
      if (robot.dof_joint(d).name == name) dof = d;
    if (dof < 0) throw core::InputError(scene.file, key + ": '" + name + "' is not a revolute joint of " + robot.source);
    if (dof < first_allowed_dof)
      throw core::InputError(scene.file, key + ": '" + name + "' is a joint of the arm; a hand posture sets the hand's joints");
    const sim::JointInfo& joint = robot.dof_joint(dof);
    if (!(value >= joint.lower_rad && value <= joint.upper_rad))
      throw core::InputError(scene.file, key + "." + name + ": " + core::format_number(value) +
                                             " rad is outside the joint's range [" + core::format_number(joint.lower_rad) +
                                             ", " + core::format_number(joint.upper_rad) + "]");
    q[dof] = value;
  }
}

}  // namespace

Eigen::VectorXd hand_posture(const Scene& scene, const sim::RobotModel& robot, const std::string& name,
                             const Eigen::VectorXd& q_rest, int first_hand_dof) {
  const auto posture = scene.hand_postures_rad.find(name);
  if (posture == scene.hand_postures_rad.end())
    throw core::InputError(scene.file, "hand_postures: no posture '" + name + "'");
  Eigen::VectorXd q = q_rest;
  set_named_joints(scene, robot, posture->second, "hand_postures." + name, q, first_hand_dof);
  return q;
}

Eigen::VectorXd initial_posture(const Scene& scene, const sim::RobotModel& robot) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.num_dofs());
  set_named_joints(scene, robot, scene.initial_posture_rad, "initial_posture", q);
  // Joints the scene leaves out start at 0, or at the limit nearest to it.
  for (int d = 0; d < robot.num_dofs(); ++d)
    q[d] = std::clamp(q[d], robot.dof_joint(d).lower_rad, robot.dof_joint(d).upper_rad);
  return q;
}

}  // namespace palpate::experiment
