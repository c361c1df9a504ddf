#include "palpate/experiment/placed_ground_truth.hpp"

#include <utility>

#include "palpate/experiment/run_record.hpp"

namespace palpate::experiment {

PlacedGroundTruth load_placed_ground_truth(const std::filesystem::path& ground_truth,
                                           const std::filesystem::path& run_file) {
  PlacedGroundTruth truth{core::load_ground_truth(ground_truth), read_run_object_pose(run_file)};
  if (truth.pose) truth.object = core::placed(std::move(truth.object), truth.pose->T_world_object);
  return truth;
}

}  // namespace palpate::experiment
