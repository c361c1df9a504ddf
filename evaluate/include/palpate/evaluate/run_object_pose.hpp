#pragma once
// Where a run placed its object. palpate explore writes its cloud (and what
// is reconstructed from it) in world coordinates and records the object's
// world pose in run.json; the ground truth is in the object's own frame. The
// scores of a run's files place the ground truth with this pose, which the
// caller reads from the run's record (experiment::read_run_object_pose).

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>

namespace palpate::evaluate {

struct RunObjectPose {
  /// The run.json the pose was read from.
  std::filesystem::path run_json;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
};

/// One line for people: where the ground truth was placed, and from which
/// run.json; none without a pose or for one that leaves the object in its
/// own frame (the usual case, which the reports do not mention).
[[nodiscard]] std::optional<std::string> describe_placement(const std::optional<RunObjectPose>& pose);

}  // namespace palpate::evaluate
