#pragma once
// The ground truth as a run had it: a run's files (cloud, occupancy map,
// reconstruction) are in world coordinates, the ground truth in the object's
// own frame; the run's record says where the object was.

#include <filesystem>
#include <optional>

#include "palpate/core/ground_truth.hpp"
#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::experiment {

struct PlacedGroundTruth {
  core::GroundTruthObject object;
  /// The pose applied; absent when the object was left in its own frame.
  std::optional<evaluate::RunObjectPose> pose;
};

/// Loads `ground_truth`, then places it at the object pose of the run.json
/// beside `run_file` when there is one (read_run_object_pose). Throws what
/// core::load_ground_truth and read_run_object_pose throw.
[[nodiscard]] PlacedGroundTruth load_placed_ground_truth(const std::filesystem::path& ground_truth,
                                                         const std::filesystem::path& run_file);

}  // namespace palpate::experiment
