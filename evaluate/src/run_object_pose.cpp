#include "palpate/evaluate/run_object_pose.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "json_file.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::evaluate {
namespace {

constexpr double kUnitQuaternionTolerance = 1e-6;

std::vector<double> finite_numbers(const nlohmann::json& pose, const char* key, std::size_t count,
                                   const std::filesystem::path& file) {
  const std::string where = std::string("object.pose.") + key;
  if (!pose.contains(key) || !pose[key].is_array() || pose[key].size() != count) {
    throw core::InputError(file, where + ": expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (const nlohmann::json& value : pose[key]) {
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      throw core::InputError(file, where + ": expected finite numbers");
    }
    values.push_back(value.get<double>());
  }
  return values;
}

}  // namespace

std::optional<RunObjectPose> read_run_object_pose(const std::filesystem::path& run_file) {
  const std::filesystem::path file = run_file.parent_path() / "run.json";
  if (!std::filesystem::exists(file)) return std::nullopt;
  const nlohmann::json run = read_json_file(file);
  if (!run.is_object() || !run.contains("object")) return std::nullopt;
  const nlohmann::json& object = run["object"];
  if (!object.is_object() || !object.contains("pose") || !object["pose"].is_object()) {
    throw core::InputError(file, "object.pose: expected a mapping with xyz and quaternion_xyzw");
  }
  const std::vector<double> xyz = finite_numbers(object["pose"], "xyz", 3, file);
  const std::vector<double> q = finite_numbers(object["pose"], "quaternion_xyzw", 4, file);
  const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
  if (std::abs(rotation.norm() - 1.0) > kUnitQuaternionTolerance) {
    throw core::InputError(file, "object.pose.quaternion_xyzw: not a unit quaternion");
  }
  RunObjectPose pose;
  pose.run_json = file;
  pose.T_world_object = Eigen::Translation3d(xyz[0], xyz[1], xyz[2]) * rotation;
  return pose;
}

PlacedGroundTruth load_placed_ground_truth(const std::filesystem::path& ground_truth,
                                           const std::filesystem::path& run_file) {
  PlacedGroundTruth truth{load_ground_truth(ground_truth), read_run_object_pose(run_file)};
  if (truth.pose) truth.object = placed(std::move(truth.object), truth.pose->T_world_object);
  return truth;
}

std::optional<std::string> describe_placement(const std::optional<RunObjectPose>& pose) {
  if (!pose || pose->T_world_object.isApprox(Eigen::Isometry3d::Identity())) return std::nullopt;
  const Eigen::Vector3d p = pose->T_world_object.translation();
  const double turned_deg = Eigen::AngleAxisd(pose->T_world_object.linear()).angle() * 180.0 / std::numbers::pi;
  char text[160];
  std::snprintf(text, sizeof text, "xyz (%.4f, %.4f, %.4f) m, turned %.1f deg", p.x(), p.y(), p.z(), turned_deg);
  return "ground truth placed where the run put its object (" + pose->run_json.string() + "): " + text;
}

}  // namespace palpate::evaluate
