#pragma once
// The object pose a report applied, as metrics.json and bump.json write it.

#include <nlohmann/json.hpp>
#include <optional>

#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::evaluate {

/// null when the ground truth was used as it is (no run pose). Json is
/// nlohmann::json or nlohmann::ordered_json, as the report writes.
template <class Json>
Json object_pose_json(const std::optional<RunObjectPose>& pose) {
  if (!pose) return nullptr;
  const Eigen::Vector3d p = pose->T_world_object.translation();
  const Eigen::Quaterniond q(pose->T_world_object.linear());
  return Json{{"from", pose->run_json.string()},
              {"xyz", {p.x(), p.y(), p.z()}},
              {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

}  // namespace palpate::evaluate
