#include <utility>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/bump.hpp"
#include "palpate/evaluate/ground_truth.hpp"

namespace palpate::evaluate {

BumpReport bump_files(const std::filesystem::path& cloud_file, const std::optional<std::filesystem::path>& truth_file,
                      const BumpOptions& options) {
  options.validate();
  std::optional<BumpTruth> truth;
  std::optional<RunObjectPose> pose;
  if (truth_file) {
    GroundTruthObject object = load_ground_truth(*truth_file);
    if (!object.bump) throw core::InputError(*truth_file, "the object has no bump: block");
    // A run's cloud is in world coordinates, the truth in the object's frame.
    pose = read_run_object_pose(cloud_file);
    if (pose) object = placed(std::move(object), pose->T_world_object);
    truth = object.bump;
  }
  const core::TactileCloud cloud = core::read_cloud(cloud_file);
  BumpReport report = localize_bump(cloud, options, cloud_file.string());
  if (truth) report.truth = compare_with_truth(report.estimate, *truth);
  report.object_pose = pose;
  return report;
}

}  // namespace palpate::evaluate
