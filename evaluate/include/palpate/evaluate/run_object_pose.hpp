#pragma once
// Where a run placed its object. palpate explore writes its cloud (and what
// is reconstructed from it) in world coordinates and records the object's
// world pose in run.json; the ground truth is in the object's own frame. The
// commands that score a run's files place the ground truth with this pose.

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>

#include "palpate/evaluate/ground_truth.hpp"

namespace palpate::evaluate {

struct RunObjectPose {
  /// The run.json the pose was read from.
  std::filesystem::path run_json;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
};

/// The `object.pose` of the run.json beside `run_file` (a file of a run
/// directory: tactile.pcd, occupancy.bt, ...). Absent when there is no
/// run.json there, or when it predates the `object` key. Throws
/// core::InputError naming the run.json on malformed JSON or a malformed pose
/// (xyz not 3 finite numbers, quaternion_xyzw not 4 finite numbers of unit
/// norm to 1e-6).
[[nodiscard]] std::optional<RunObjectPose> read_run_object_pose(const std::filesystem::path& run_file);

/// The ground truth as the run that wrote `run_file` had it: loaded, then
/// placed at read_run_object_pose(run_file) when there is one. Throws what
/// load_ground_truth and read_run_object_pose throw.
struct PlacedGroundTruth {
  GroundTruthObject object;
  /// The pose applied; absent when the object was left in its own frame.
  std::optional<RunObjectPose> pose;
};
[[nodiscard]] PlacedGroundTruth load_placed_ground_truth(const std::filesystem::path& ground_truth,
                                                         const std::filesystem::path& run_file);

/// One line for people: where the ground truth was placed, and from which
/// run.json; none without a pose or for one that leaves the object in its
/// own frame (the usual case, which the reports do not mention).
[[nodiscard]] std::optional<std::string> describe_placement(const std::optional<RunObjectPose>& pose);

}  // namespace palpate::evaluate
