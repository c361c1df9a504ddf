#pragma once
// A scene file (YAML) describes one run: robot, initial posture, object,
// tactile skin, controller, reference frames, duration and seed.
//
// Schema (units SI, angles rad; file names relative to the scene file's folder):
//
//   name: cup1-active              # optional; default: the file's stem
//   robot:                         # required
//     hand: ../robots/allegro.urdf # required
//     arm: ../robots/lwr.urdf      # optional; without it the hand's root is the base
//     mount_link: lwr_link_7       # required with arm: the arm link the hand is fixed to
//     mount: {xyz: [0, 0, 0], rpy: [0, 0, 0]}   # optional; the hand root in the mount link
//     base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}    # optional; the robot's root in the world
//   initial_posture:               # optional; joint name → q (rad); others start at 0
//     lwr_a2: 0.6                  #   clamped into their limits
//   object:                        # required
//     mesh: ../objects/cup1.ply    # required; any format core::read_mesh reads
//     pose: {xyz: [0.5, 0, 0]}     # optional; the mesh frame in the world
//     placement_noise: {xy_m: 0.005, yaw_rad: 0.035}
//                                  # optional; default 0: each run places the object
//                                  #   off `pose` by a draw seeded by `seed`
//                                  #   (sim::draw_object_pose), for repeated trials
//   sensor:                        # optional; the defaults of sim::SensorModel
//     tactile_links: [index_tip, middle_tip]  # optional; default: the URDFs' tactile flags
//     force_threshold_N: 0.01
//     position_noise_m: 0.0
//     normal_noise: 0.0
//     force_noise_N: 0.0
//     stiffness_N_m: 1.0e5         # the skin's compliance (WorldOptions::skin_*):
//     damping_N_s_m: 200           #   0 stiffness makes the contacts rigid
//     taxel_pitch_m: 0.004         # optional; default 0 (one merged point per link);
//                                  #   0 or in [0.001, 0.02]: taxel grids, the cloud's samples
//     taxel_faces: palm            # optional; palm (default) or all
//     taxel_compression_m: 0.001   # optional; in [0.0001, 0.01]
//     taxel_min_move_m: 0.001      # optional; in [0, 0.1]
//   controller:                    # required
//     name: active                 # required
//     parameters: {f_d: 0.5}       # optional; free-form scalars, read by the controller
//   references:                    # optional; reference frames tracked in sequence
//     - {xyz: [0.5, 0.1, 0.3], rpy: [3.14159, 0, 0]}
//     - {xyz: [0.5, 0.1, 0.2], until_touching: [index_link_0, middle_link_0]}
//                                  # optional; the reference ends early once a tactile
//                                  #   link below each named link touches; later
//                                  #   references shift by the distance not travelled
//   duration_s: 35.0               # > 0; how long the references are tracked: required
//                                  #   without `exploration` and with strategy fixed
//   exploration:                   # optional; how the touches are chosen
//     strategy: random             # required; fixed (the references), random, or
//                                  #   next-best-touch (experiment/touch_planner.hpp)
//     region: {center: [0, 0, 0.06], size: [0.3, 0.3, 0.15]}
//                                  # required unless fixed; a world box (m) known to
//                                  #   hold the object; sizes > 0
//     budget_s: 120                # required unless fixed; in (0, 1800]; how long a
//                                  #   planner explores (its run's simulated duration)
//     parameters: {arm_speed_m_s: 0.05}
//                                  # optional; controller parameters over
//                                  #   controller.parameters when a planner runs
//     touch: {press_m: 0.03, stroke_m: 0.12}
//                                  # optional; the planners' touch (TouchOptions in
//                                  #   experiment/touch_options.hpp, one key per field:
//                                  #   clearance_m, press_m, stroke_m, max_yaw_rad,
//                                  #   max_tilt_rad, max_draws, candidates,
//                                  #   map_resolution_m, travel_scale_m and the
//                                  #   descent/press/stroke_speed_fraction)
//                                  # with it, `references` may be absent (planners ignore them)
//   seed: 1                        # optional; default 0; seeds the sensor noise and
//                                  #   the object's placement noise
//   friction: 0.4                  # optional; default 1; Coulomb coefficient of every
//                                  #   body (a contact's is the product of its two)
//
// A pose is a map with optional `xyz` (3 numbers, m, default 0) and `rpy`
// (3 numbers, rad, default 0: roll about x, then pitch about y, then yaw
// about z, fixed axes, as in URDF).
//
// Every problem throws core::InputError "FILE:LINE: message" naming the key
// (as a path, e.g. `robot.mount.xyz`): malformed YAML, an unknown key, a value
// of the wrong type, a missing required key, a bad value (duration_s ≤ 0, a
// negative noise, placement noise or skin compliance).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "palpate/core/option_check.hpp"
#include "palpate/experiment/object_placement.hpp"
#include "palpate/experiment/touch_options.hpp"
#include "palpate/sim/robot_model.hpp"
#include "palpate/sim/tactile_skin.hpp"
#include "palpate/sim/world.hpp"

namespace palpate::experiment {

struct Scene {
  /// The file it was read from (or the source name given to parse_scene).
  std::filesystem::path file;
  std::string name;

  /// URDF files, resolved against the scene's folder; arm_urdf empty for a hand alone.
  std::filesystem::path hand_urdf;
  std::filesystem::path arm_urdf;
  std::string mount_link;
  Eigen::Isometry3d T_mount_hand = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  /// Joint name → initial position, rad.
  std::map<std::string, double> initial_posture_rad;
  /// Named hand postures a reference may rest in: name → (joint name →
  /// position, rad); a joint left out keeps its initial position.
  std::map<std::string, std::map<std::string, double>> hand_postures_rad;

  std::filesystem::path object_mesh;
  /// As written; a run places the object at draw_object_pose(T_world_object,
  /// object_placement_noise, seed).
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
  PlacementNoise object_placement_noise;

  /// Empty: the URDFs' tactile flags.
  std::vector<std::string> tactile_links;
  sim::SensorModel sensor;

  std::string controller;
  /// Free-form scalar parameters of the controller, as written.
  std::map<std::string, std::string> controller_parameters;

  /// The palm's reference frames, each with the links of its
  /// `until_touching` (empty: none).
  struct Reference {
    Eigen::Isometry3d T_world_palm = Eigen::Isometry3d::Identity();
    std::vector<std::string> until_touching;
    /// control::ArmReference::wait_s, s.
    double wait_s = 0.0;
    /// A key of hand_postures_rad; empty: the initial posture.
    std::string hand_posture;
  };
  std::vector<Reference> references;
  /// The world box known to hold the object: its center and edge lengths, m.
  struct Region {
    Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
    Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  };
  /// The `exploration` block; absent: the references, for duration_s.
  struct Exploration {
    /// A name of touch_strategy_names().
    std::string strategy;
    /// Required unless the strategy is "fixed".
    std::optional<Region> region;
    /// How long a planner explores, s (`budget_s`); required unless the
    /// strategy is "fixed". Its line in the scene file, for errors.
    std::optional<double> budget_s;
    int budget_line = 0;
    /// How long the references are tracked, s (the top-level `duration_s`);
    /// required when the strategy is "fixed".
    std::optional<double> references_duration_s;
    /// Controller parameters that replace or add to `controller.parameters`
    /// when a planner chooses the touches (its arm speed, say), with their
    /// lines in the scene file.
    struct Parameter {
      std::string value;
      int line = 0;
    };
    std::map<std::string, Parameter> planner_parameters;
    /// The planners' touch (`touch`).
    TouchOptions touch;
    /// A key of hand_postures_rad (`plunge_posture`): the hand posture in
    /// which a planner's plunge enters an opening (touch_planner.hpp); empty:
    /// the planners make no plunges.
    std::string plunge_posture;
  };
  std::optional<Exploration> exploration;
  /// The run's simulated duration, s: `duration_s`, or the exploration's `budget_s`.
  double duration_s = 0.0;
  std::uint64_t seed = 0;
  /// WorldOptions::friction_coefficient, skin_stiffness_N_m and skin_damping_N_s_m of the run.
  double friction_coefficient = sim::WorldOptions{}.friction_coefficient;
  double skin_stiffness_N_m = sim::WorldOptions{}.skin_stiffness_N_m;
  double skin_damping_N_s_m = sim::WorldOptions{}.skin_damping_N_s_m;

  /// Options field → the key (and line) of the scene file that set it; the
  /// controller's parameters are entered as "controller.parameters.NAME".
  core::OptionNames written;
};

/// The world options a run of the scene uses (its friction and skin).
[[nodiscard]] sim::WorldOptions scene_world_options(const Scene& scene);

/// Validates the scene's sensor model, placement noise, world options and
/// duration; an error names the scene key and line that set the bad value.
void validate_scene_settings(const Scene& scene);

/// Reads and checks a scene file (the files it names are not read here).
[[nodiscard]] Scene load_scene(const std::filesystem::path& file);

/// Parses scene YAML; `source` names it in messages and its folder is where
/// relative file names resolve.
[[nodiscard]] Scene parse_scene(const std::string& yaml, const std::filesystem::path& source);

/// The scene's robot: the hand alone, or the hand mounted on the arm, with
/// tactile flags set from scene.tactile_links when given. Throws
/// core::InputError (naming the scene file) for an unknown tactile link, and
/// what load_urdf and compose_robot throw.
[[nodiscard]] sim::RobotModel build_scene_robot(const Scene& scene);

/// q, size robot.num_dofs(): scene.initial_posture_rad by joint name, 0 for
/// the others, each clamped into its limits. Throws core::InputError for a
/// name that is not a revolute joint of `robot`.
[[nodiscard]] Eigen::VectorXd initial_posture(const Scene& scene, const sim::RobotModel& robot);

/// `q_rest` (size robot.num_dofs()) with the joints of the scene's hand
/// posture `name` set. Throws core::InputError for an unknown posture, a
/// joint that is not a revolute joint of `robot` or is one of the arm's
/// (DOFs below `first_hand_dof`), or an angle outside its range.
[[nodiscard]] Eigen::VectorXd hand_posture(const Scene& scene, const sim::RobotModel& robot, const std::string& name,
                                           const Eigen::VectorXd& q_rest, int first_hand_dof);

}  // namespace palpate::experiment
