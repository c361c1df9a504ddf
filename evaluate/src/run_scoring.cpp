#include "palpate/evaluate/run_scoring.hpp"

#include <nlohmann/json.hpp>

#include "json_file.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/evaluation.hpp"
#include "palpate/evaluate/run_object_pose.hpp"

namespace palpate::evaluate {
namespace {

/// run.json's object.mesh; absent for a record without one.
std::optional<std::filesystem::path> object_mesh_of(const std::filesystem::path& run_json) {
  const nlohmann::json run = read_json_file(run_json);
  if (!run.is_object() || !run.contains("object") || !run["object"].is_object() || !run["object"].contains("mesh"))
    return std::nullopt;
  if (!run["object"]["mesh"].is_string()) throw core::InputError(run_json, "object.mesh: expected a file name");
  return std::filesystem::path(run["object"]["mesh"].get<std::string>());
}

}  // namespace

std::optional<RunScores> score_run(const std::filesystem::path& run_dir, std::string* why_not) {
  const auto decline = [why_not](const std::string& reason) -> std::optional<RunScores> {
    if (why_not) *why_not = reason;
    return std::nullopt;
  };
  const std::optional<std::filesystem::path> mesh = object_mesh_of(run_dir / "run.json");
  if (!mesh) return decline("run.json names no object");
  std::filesystem::path yaml = *mesh;
  yaml.replace_extension(".yaml");
  if (!std::filesystem::is_regular_file(yaml)) return decline("no ground-truth YAML beside " + mesh->string());
  const std::filesystem::path cloud_file = run_dir / "tactile.pcd";
  const core::TactileCloud cloud = core::read_cloud(cloud_file);
  if (cloud.empty()) return decline("no contact was sensed");
  if (const std::string defect = core::find_cloud_defect(cloud); !defect.empty())
    throw core::InputError(cloud_file, defect);

  // The object and the cloud are read once for both scores.
  const PlacedGroundTruth truth = load_placed_ground_truth(yaml, cloud_file);
  RunScores scores;
  scores.ground_truth = yaml;
  scores.region = truth.object.regions.empty() ? std::string("all") : truth.object.regions.begin()->first;
  EvaluationOptions options;
  options.region = scores.region;
  scores.metrics = evaluate_metrics(truth.object, cloud, nullptr, options);
  scores.metrics.inputs.cloud_file = cloud_file;
  scores.metrics.inputs.object_pose = truth.pose;
  if (truth.object.bump) {
    BumpReport& bump = scores.bump.emplace(localize_bump(cloud, BumpOptions{}, cloud_file.string()));
    bump.truth = compare_with_truth(bump.estimate, *truth.object.bump);
    bump.object_pose = truth.pose;
  }
  core::write_file_atomically(run_dir / "metrics.json",
                              [&](std::ostream& out) { out << scores.metrics.to_json() << '\n'; });
  if (scores.bump) {
    core::write_file_atomically(run_dir / "bump.json", [&](std::ostream& out) { out << scores.bump->to_json() << '\n'; });
  }
  return scores;
}

}  // namespace palpate::evaluate
