#pragma once
// One exploration run of a scene, end to end (`palpate explore`): robot,
// world, object, tactile skin, controller, the episode, and the run
// directory with tactile.pcd/.ply, timeseries.csv, trajectory.csv and links.json
// (the link poses at 50 Hz), occupancy.bt and run.json.
//
// Everything the scene names is read and checked before the run directory
// is created, so bad input leaves nothing behind. With an arm and reference
// frames, the arm's initial joint angles are refined by inverse kinematics
// (from the scene's initial posture) so that the palm starts on the first
// reference frame. With the `random` and `next-best-touch` strategies the
// references are the touches of a TouchPlanner, planned as the run goes from
// what the hand has felt; run.json records each approach drawn.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "palpate/core/step_recorder.hpp"
#include "palpate/reconstruct/occupancy.hpp"
#include "palpate/experiment/run_directory.hpp"
#include "palpate/sim/robot_model.hpp"
#include "palpate/experiment/scene.hpp"

namespace palpate::experiment {

/// A recorder made for one run (it may write into the run directory).
using RecorderFactory =
    std::function<std::unique_ptr<core::StepRecorder>(const RunDirectory& run, const sim::RobotModel& robot)>;

struct ExploreSettings {
  /// Override the scene's controller, seed and duration when set.
  std::optional<std::string> controller;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  /// Override the scene's exploration strategy (touch_strategy.hpp) and its
  /// budget, s (the run's duration: not given with duration_s).
  std::optional<std::string> strategy;
  std::optional<double> budget_s;
  /// The OctoMap occupancy of the hand's sweep (occupancy.bt).
  bool occupancy = true;
  reconstruct::OccupancyOptions occupancy_options;
  /// The live progress line on stderr (ProgressLine).
  bool progress_line = false;
  /// Recorders added after those above, in order.
  std::vector<RecorderFactory> recorders;
};

struct ExploreResult {
  std::filesystem::path run_dir;
  RunRecord info;
};

/// Runs `scene` into the new directory out_dir (which must not exist).
/// Throws core::InputError (naming the scene file, and the key and line of a
/// bad setting) for bad input, before anything is written; a bad value of
/// `settings` is a core::OptionError naming its field
/// ("ExploreSettings::duration_s", "OccupancyOptions::resolution_m"). A
/// diverged run is committed with status "diverged".
ExploreResult explore(const Scene& scene, const std::filesystem::path& out_dir, const ExploreSettings& settings);

/// Everything explore() reads and checks before it writes (robot, object,
/// initial posture, the arm's reach of the first reference, the controller
/// and its parameters), without running: throws what explore() would.
void check_explore(const Scene& scene, const ExploreSettings& settings);

}  // namespace palpate::experiment
