#include "palpate/evaluate/run_object_pose.hpp"

#include <cstdio>
#include <numbers>

namespace palpate::evaluate {

std::optional<std::string> describe_placement(const std::optional<RunObjectPose>& pose) {
  if (!pose || pose->T_world_object.isApprox(Eigen::Isometry3d::Identity())) return std::nullopt;
  const Eigen::Vector3d p = pose->T_world_object.translation();
  const double turned_deg = Eigen::AngleAxisd(pose->T_world_object.linear()).angle() * 180.0 / std::numbers::pi;
  char text[160];
  std::snprintf(text, sizeof text, "xyz (%.4f, %.4f, %.4f) m, turned %.1f deg", p.x(), p.y(), p.z(), turned_deg);
  return "ground truth placed where the run put its object (" + pose->run_json.string() + "): " + text;
}

}  // namespace palpate::evaluate
