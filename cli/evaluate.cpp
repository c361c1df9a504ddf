// palpate evaluate: metrics of a tactile cloud (and optionally a reconstructed
// mesh) against a ground-truth object, written to metrics.json.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "option_table.hpp"
#include "evaluate_command.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/evaluate/evaluation.hpp"
#include "palpate/experiment/run_record.hpp"

namespace palpate::cli {

evaluate::MetricsReport run_evaluate(EvaluateArguments& arguments) {
  core::check_output_file(arguments.out);
  arguments.options.samples = static_cast<Eigen::Index>(arguments.samples);
  if (!arguments.reconstruction.empty()) arguments.files.reconstruction = arguments.reconstruction;
  // A cloud in a run directory is in world coordinates: the ground truth goes where the run put its object.
  arguments.files.object_pose = experiment::read_run_object_pose(arguments.files.cloud);
  const evaluate::MetricsReport report = evaluate::evaluate_files(arguments.files, arguments.options);
  core::write_file_atomically(arguments.out, [&](std::ostream& out) { out << report.to_json() << '\n'; });
  std::cout << report.brief() << "wrote " << arguments.out.string() << "\n";
  return report;
}

void add_evaluate_command(CLI::App& app) {
  auto arguments = std::make_shared<EvaluateArguments>();
  CLI::App* command = app.add_subcommand(
      "evaluate",
      "Coverage and accuracy of a tactile cloud, and Chamfer / Hausdorff / normal consistency / F-score of a "
      "reconstructed mesh, against a ground-truth object; writes metrics.json (distances in metres)");
  OptionTable table(command);
  command->add_option("--gt", arguments->files.ground_truth,
                      "Ground truth: object metadata YAML or a bare mesh, in the object's own frame (placed at the "
                      "object pose of the run.json beside the cloud, when there is one)")
      ->required();
  command->add_option("--cloud", arguments->files.cloud, "Tactile cloud (.pcd or .ply)")->required();
  table.add("--region", arguments->options.region, "EvaluationOptions::region",
                      "Region of the object for coverage and mesh comparison (accuracy always uses the whole "
                      "object)")
      ->capture_default_str();
  command->add_option("--mesh", arguments->reconstruction, "Reconstructed mesh to compare with the region");
  table.add("--delta", arguments->options.delta_m, "EvaluationOptions::delta_m",
                      "δ of coverage_over_time, m (coverage is also reported at 0.002, 0.005, 0.010)")
      ->capture_default_str();
  table.add("--tau", arguments->options.tau_m, "EvaluationOptions::tau_m",
                      "Extra τ for the F-score, m (also reported at 0.001, 0.002, 0.005, 0.010, 0.020)")
      ->capture_default_str();
  table.add("--samples", arguments->samples, "EvaluationOptions::samples",
                      "Uniform area samples on the region and on the reconstruction")
      ->capture_default_str();
  command->add_option("--seed", arguments->options.seed, "Seed of the surface samples")
      ->check(whole_number())
      ->capture_default_str();
  command->add_option("--out", arguments->out, "Output metrics.json")->required();
  table.also("--delta", "CoverageOptions::curve_delta_m");
  table.also("--tau", "MeshComparisonOptions::taus_m");
  table.also("--samples", "MeshComparisonOptions::reconstruction_samples");
  table.on_run([arguments] { (void)run_evaluate(*arguments); });
}

}  // namespace palpate::cli
