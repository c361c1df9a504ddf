#pragma once
// One exploration run of a scene, end to end (`palpate explore`): robot,
// world, object, tactile skin, controller, the episode, and the run
// directory with tactile.pcd/.ply, timeseries.csv and run.json.
//
// Everything the scene names is read and checked before the run directory
// is created, so bad input leaves nothing behind. With an arm and reference
// frames, the arm's initial joint angles are refined by inverse kinematics
// (from the scene's initial posture) so that the palm starts on the first
// reference frame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "palpate/control/hand_arm_layout.hpp"
#include "palpate/core/step_recorder.hpp"
#include "palpate/sim/run_directory.hpp"
#include "palpate/sim/robot_model.hpp"
#include "palpate/sim/scene.hpp"

namespace palpate::sim {

/// The link whose frame the arm task moves along the references.
inline constexpr const char* kPalmLink = "palm";

/// A recorder made for one run (it may write into the run directory).
using RecorderFactory =
    std::function<std::unique_ptr<core::StepRecorder>(const RunDirectory& run, const RobotModel& robot)>;

struct ExploreSettings {
  /// Override the scene's controller, seed and duration when set.
  std::optional<std::string> controller;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  /// Recorders added after the cloud and time-series recorders, in order
  /// (progress display, occupancy, …).
  std::vector<RecorderFactory> recorders;
};

struct ExploreResult {
  std::filesystem::path run_dir;
  RunInfo info;
};

/// Runs `scene` into the new directory out_dir (which must not exist).
/// Throws core::InputError (naming the scene file) for bad input, before
/// anything is written. A diverged run is committed with status "diverged".
ExploreResult explore(const Scene& scene, const std::filesystem::path& out_dir, const ExploreSettings& settings);

/// Everything explore() reads and checks before it writes (robot, object,
/// initial posture, the arm's reach of the first reference, the controller
/// and its parameters), without running: throws what explore() would.
void check_explore(const Scene& scene, const ExploreSettings& settings);

/// The controllers' view of `robot`: arm joints before the hand's (the hand
/// being the subtree of kPalmLink), the tactile links' first collision
/// shapes, the rest posture. Throws core::InputError (naming robot.source)
/// when there is no palm link or the arm's joints do not all come first.
[[nodiscard]] control::HandArmLayout hand_arm_layout(const RobotModel& robot, const Eigen::VectorXd& rest_posture,
                                                     double time_step_s);

/// Whether `link` is `root` or hangs from it (model link indices).
[[nodiscard]] bool in_subtree(const RobotModel& robot, int link, int root);

/// Arm joint angles (joints [0, num_arm_dofs) of q_seed changed, within their
/// limits) that put `link` at T_world_target, by damped least squares from
/// q_seed. Returns q; the residual is reported through the pointers if given.
[[nodiscard]] Eigen::VectorXd solve_arm_ik(const RobotModel& robot, const Eigen::Isometry3d& T_world_base, int link,
                                           const Eigen::Isometry3d& T_world_target, const Eigen::VectorXd& q_seed,
                                           int num_arm_dofs, double* position_error_m = nullptr,
                                           double* orientation_error_rad = nullptr);

}  // namespace palpate::sim
