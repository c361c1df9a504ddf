#include "palpate/experiment/run_scoring.hpp"

#include "palpate/core/atomic_file.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/ground_truth.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/evaluate/evaluation.hpp"
#include "palpate/experiment/run_record.hpp"

namespace palpate::experiment {

std::string scored_region(const core::GroundTruthObject& truth) {
  for (const auto& [name, region] : truth.regions)
    if (name != core::kExposedRegion) return name;
  return truth.regions.count(core::kExposedRegion) ? std::string(core::kExposedRegion) : std::string(core::kWholeMeshRegion);
}

std::optional<RunScores> score_run(const std::filesystem::path& run_dir, std::string* why_not) {
  const auto decline = [why_not](const std::string& reason) -> std::optional<RunScores> {
    if (why_not) *why_not = reason;
    return std::nullopt;
  };
  const std::filesystem::path run_json = run_dir / "run.json";
  const RunRecord record = read_run_record(run_json);
  if (record.object_mesh.empty()) return decline("run.json names no object");
  const std::filesystem::path mesh = record.object_mesh;
  std::filesystem::path yaml = mesh;
  yaml.replace_extension(".yaml");
  if (!std::filesystem::is_regular_file(yaml)) return decline("no ground-truth YAML beside " + mesh.string());
  const std::filesystem::path cloud_file = run_dir / "tactile.pcd";
  const core::TactileCloud cloud = core::read_cloud(cloud_file);
  if (cloud.empty()) return decline("no contact was sensed");
  if (const std::string defect = core::find_cloud_defect(cloud); !defect.empty())
    throw core::InputError(cloud_file, defect);

  // The object and the cloud are read once for both scores.
  const std::optional<evaluate::RunObjectPose> pose = evaluate::RunObjectPose{run_json, record.T_world_object};
  const core::GroundTruthObject truth = core::placed(core::load_ground_truth(yaml), record.T_world_object);
  RunScores scores;
  scores.ground_truth = yaml;
  scores.region = scored_region(truth);
  evaluate::EvaluationOptions options;
  options.region = scores.region;
  scores.metrics = evaluate::evaluate_metrics(truth, cloud, nullptr, options);
  scores.metrics.inputs.cloud_file = cloud_file;
  scores.metrics.inputs.object_pose = pose;
  if (truth.bump) {
    evaluate::BumpReport& bump = scores.bump.emplace(evaluate::localize_bump(cloud, evaluate::BumpOptions{}, cloud_file.string()));
    bump.truth = evaluate::compare_with_truth(bump.estimate, *truth.bump);
    bump.object_pose = pose;
  }
  core::write_file_atomically(run_dir / "metrics.json",
                              [&](std::ostream& out) { out << scores.metrics.to_json() << '\n'; });
  if (scores.bump) {
    core::write_file_atomically(run_dir / "bump.json", [&](std::ostream& out) { out << scores.bump->to_json() << '\n'; });
  }
  return scores;
}

}  // namespace palpate::experiment
