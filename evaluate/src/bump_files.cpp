#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/bump.hpp"
#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::evaluate {

BumpReport bump_files(const std::filesystem::path& cloud_file, const std::optional<std::filesystem::path>& truth_file,
                      const BumpOptions& options) {
  options.validate();
  std::optional<BumpTruth> truth;
  std::optional<RunObjectPose> pose;
  if (truth_file) {
    // A run's cloud is in world coordinates, the truth in the object's frame.
    const PlacedGroundTruth placed_truth = load_placed_ground_truth(*truth_file, cloud_file);
    if (!placed_truth.object.bump) throw core::InputError(*truth_file, "the object has no bump: block");
    truth = placed_truth.object.bump;
    pose = placed_truth.pose;
  }
  const core::TactileCloud cloud = core::read_cloud(cloud_file);
  BumpReport report = localize_bump(cloud, options, cloud_file.string());
  if (truth) report.truth = compare_with_truth(report.estimate, *truth);
  report.object_pose = pose;
  return report;
}

}  // namespace palpate::evaluate
