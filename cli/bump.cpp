// palpate bump: locate the bump on the supporting surface of a tactile cloud,
// optionally score it against the object's ground truth; writes bump.json.

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "option_table.hpp"
#include "palpate/core/atomic_file.hpp"
#include "palpate/evaluate/bump.hpp"
#include "palpate/experiment/run_record.hpp"

namespace palpate::cli {
namespace {

struct BumpArguments {
  std::filesystem::path cloud;
  std::filesystem::path truth;
  std::filesystem::path out;
  evaluate::BumpOptions options;
};

void run_bump(const BumpArguments& arguments) {
  // Everything is checked before the first byte is written.
  // A cloud in a run directory is in world coordinates: the truth goes where the run put its object.
  const std::optional<evaluate::RunObjectPose> pose =
      arguments.truth.empty() ? std::nullopt : experiment::read_run_object_pose(arguments.cloud);
  const evaluate::BumpReport report = evaluate::bump_files(
      arguments.cloud, arguments.truth.empty() ? std::nullopt : std::optional(arguments.truth), pose,
      arguments.options);
  core::write_file_atomically(arguments.out, [&](std::ostream& out) { out << report.to_json() << '\n'; });
  std::cout << report.brief() << "wrote " << arguments.out.string() << "\n";
}

}  // namespace

void add_bump_command(CLI::App& app) {
  auto arguments = std::make_shared<BumpArguments>();
  evaluate::BumpOptions& o = arguments->options;
  CLI::App* command = app.add_subcommand(
      "bump",
      "Locate the bump on the supporting plane of a tactile cloud (RANSAC plane, raised clusters, fitted cap) and "
      "when it was found; writes bump.json (metres, seconds)");
  OptionTable table(command);
  command->add_option("CLOUD", arguments->cloud, "Tactile cloud (.pcd or .ply)")->required();
  command->add_option("--truth", arguments->truth,
                      "Object metadata YAML with a bump: block, to report center_error, height_error and hit");
  command->add_option("--out", arguments->out, "Output bump.json")->required();
  table.add("--plane-threshold", o.plane_distance_threshold_m, "BumpOptions::plane_distance_threshold_m",
            "Narrowest inlier band of the plane (RANSAC's), m; a noisier cloud widens it")
      ->capture_default_str();
  table.add("--plane-band-per-noise", o.plane_band_per_noise, "BumpOptions::plane_band_per_noise",
            "Inlier band in units of the noise estimated from the plane's residuals")
      ->capture_default_str();
  table.add("--ransac-iterations", o.ransac_max_iterations, "BumpOptions::ransac_max_iterations", "Maximum RANSAC hypotheses")
      ->capture_default_str();
  table.add("--min-rise", o.min_rise_m, "BumpOptions::min_rise_m",
            "Height above the plane a sample needs to be raised, whatever the noise, m")
      ->capture_default_str();
  table.add("--rise-per-noise", o.rise_per_noise, "BumpOptions::rise_per_noise",
            "A raised sample's cell must also rise this many standard errors (noise / sqrt(samples in the cell))")
      ->capture_default_str();
  table.add("--rise-cell", o.rise_cell_m, "BumpOptions::rise_cell_m",
            "Side of the in-plane cells whose mean height is tested against the noise, m")
      ->capture_default_str();
  table.add("--cluster-tolerance", o.cluster_tolerance_m, "BumpOptions::cluster_tolerance_m",
                   "Raised samples this close in the plane form one cluster, m")
      ->capture_default_str();
  table.add("--min-cluster-size", o.min_cluster_size, "BumpOptions::min_cluster_size", "Fewest raised samples that make a bump")
      ->capture_default_str();
  table.add("--max-footprint", o.max_footprint_m, "BumpOptions::max_footprint_m", "Widest raised cluster that is a bump, m")
      ->capture_default_str();
  table.add("--fit-margin", o.fit_margin_m, "BumpOptions::fit_margin_m", "Unraised samples this far around the cluster enter the cap fit, m")
      ->capture_default_str();
  table.add("--time-step", o.time_step_s, "BumpOptions::time_step_s", "Time grid of the prefixes for first_detected_t, s")
      ->capture_default_str();
  table.add("--settle-center", o.settle_center_tolerance_m, "BumpOptions::settle_center_tolerance_m",
                   "first_detected_t: center within this of the final center, m")
      ->capture_default_str();
  table.add("--settle-height", o.settle_height_tolerance_m, "BumpOptions::settle_height_tolerance_m",
                   "first_detected_t: height within this of the final height, m")
      ->capture_default_str();
  table.on_run([arguments] { run_bump(*arguments); });
}

}  // namespace palpate::cli
