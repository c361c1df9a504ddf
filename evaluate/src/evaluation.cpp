#include "palpate/evaluate/evaluation.hpp"

#include <cmath>
#include <optional>

#include "palpate/core/option_check.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/mesh_io.hpp"
#include "palpate/evaluate/accuracy.hpp"
#include "palpate/evaluate/run_object_pose.hpp"
#include "palpate/evaluate/surface_sampling.hpp"

namespace palpate::evaluate {
namespace {

using core::InputError;

void check_cloud(const core::TactileCloud& cloud, const std::string& source) {
  if (cloud.empty()) throw InputError(source, "the cloud has no samples");
  if (const std::string defect = core::find_cloud_defect(cloud); !defect.empty()) throw InputError(source, defect);
}

}  // namespace

void EvaluationOptions::validate() const {
  core::require(!region.empty(), "EvaluationOptions::region", "must name a region (\"all\" for the whole mesh)");
  core::require_positive(delta_m, "EvaluationOptions::delta_m");
  core::require_positive(tau_m, "EvaluationOptions::tau_m");
  core::require_count_in_range(samples, 1, 10'000'000, "EvaluationOptions::samples");
}

MetricsReport evaluate_metrics(const core::GroundTruthObject& object, const core::TactileCloud& cloud,
                               const core::TriangleMesh* reconstruction, const EvaluationOptions& options) {
  options.validate();
  check_cloud(cloud, "cloud");
  const core::TriangleMesh& region = core::region_mesh(object, options.region);
  const double region_area_m2 = core::surface_area(region);
  if (!(region_area_m2 > 0.0)) throw InputError(object.source, "region '" + options.region + "' has no area");
  const double object_area_m2 = core::surface_area(object.mesh);
  if (!(object_area_m2 > 0.0)) throw InputError(object.source, "the object mesh has no area");
  if (reconstruction != nullptr && !(core::surface_area(*reconstruction) > 0.0)) {
    throw InputError(std::string("--mesh"), "the reconstructed mesh has no area");
  }

  MetricsReport report;
  report.inputs.ground_truth_file = object.source;
  report.inputs.object_name = object.name;
  report.inputs.region = options.region;
  report.inputs.region_area_m2 = region_area_m2;
  report.inputs.region_faces = region.num_faces();
  report.inputs.object_area_m2 = object_area_m2;
  report.inputs.cloud_samples = static_cast<Eigen::Index>(cloud.size());
  report.inputs.surface_samples = options.samples;
  report.inputs.seed = options.seed;
  report.inputs.delta_m = options.delta_m;
  report.inputs.tau_m = options.tau_m;

  const SurfaceSamples region_samples = sample_surface_uniformly(region, options.samples, options.seed);
  CoverageOptions coverage_options;
  coverage_options.curve_delta_m = options.delta_m;
  report.coverage = compute_coverage(region_samples.points, cloud, coverage_options);
  report.accuracy = compute_accuracy(core::positions(cloud), object.mesh);

  if (reconstruction != nullptr) {
    MeshComparisonOptions comparison_options;
    comparison_options.taus_m.push_back(options.tau_m);
    comparison_options.reconstruction_samples = options.samples;
    comparison_options.seed = options.seed + 1;
    report.mesh_comparison = compare_meshes(*reconstruction, region, region_samples, comparison_options);
  }
  return report;
}

MetricsReport evaluate_files(const EvaluationFiles& files, const EvaluationOptions& options) {
  options.validate();
  core::GroundTruthObject truth = core::load_ground_truth(files.ground_truth);
  if (files.object_pose) truth = core::placed(std::move(truth), files.object_pose->T_world_object);
  // An unknown region fails before the slow loads.
  static_cast<void>(core::region_mesh(truth, options.region));
  const core::TactileCloud cloud = core::read_cloud(files.cloud);
  check_cloud(cloud, files.cloud.string());
  std::optional<core::TriangleMesh> reconstruction;
  if (files.reconstruction) reconstruction = core::read_mesh(*files.reconstruction);
  if (reconstruction && !(core::surface_area(*reconstruction) > 0.0)) {
    throw InputError(*files.reconstruction, "the mesh has no area");
  }

  MetricsReport report =
      evaluate_metrics(truth, cloud, reconstruction ? &*reconstruction : nullptr, options);
  report.inputs.cloud_file = files.cloud;
  report.inputs.object_pose = files.object_pose;
  if (files.reconstruction) report.inputs.reconstruction_file = *files.reconstruction;
  return report;
}

}  // namespace palpate::evaluate
