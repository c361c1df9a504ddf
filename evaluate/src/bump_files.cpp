#include "palpate/core/cloud_io.hpp"
#include "palpate/core/ground_truth.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/bump.hpp"
#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::evaluate {

BumpReport bump_files(const std::filesystem::path& cloud_file, const std::optional<std::filesystem::path>& truth_file,
                      const std::optional<RunObjectPose>& object_pose, const BumpOptions& options) {
  options.validate();
  std::optional<core::BumpTruth> truth;
  if (truth_file) {
    // A run's cloud is in world coordinates, the truth in the object's frame.
    core::GroundTruthObject object = core::load_ground_truth(*truth_file);
    if (object_pose) object = core::placed(std::move(object), object_pose->T_world_object);
    if (!object.bump) throw core::InputError(*truth_file, "the object has no bump: block");
    truth = object.bump;
  }
  const core::TactileCloud cloud = core::read_cloud(cloud_file);
  BumpReport report = localize_bump(cloud, options, cloud_file.string());
  if (truth) report.truth = compare_with_truth(report.estimate, *truth);
  if (truth) report.object_pose = object_pose;
  return report;
}

}  // namespace palpate::evaluate
