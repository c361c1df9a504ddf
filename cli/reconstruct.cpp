// palpate reconstruct: a surface mesh from a tactile cloud (PCL preprocessing,
// then Poisson, alpha wrapping, advancing front or greedy projection), or the
// occupied / free / unknown volumes of a run's occupancy map.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "option_table.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/core/mesh_io.hpp"
#include "palpate/geometry/mesh_validity.hpp"
#include "palpate/experiment/placed_ground_truth.hpp"
#include "palpate/reconstruct/occupancy.hpp"
#include "palpate/reconstruct/surface_reconstruction.hpp"

namespace palpate::cli {
namespace {

struct ReconstructArguments {
  std::filesystem::path cloud;
  std::string method;
  std::filesystem::path out;
  bool no_estimate_normals = false;
  reconstruct::SurfaceReconstructionOptions options;
  std::filesystem::path occupancy;
  std::filesystem::path truth;
};

const char* yes_no(bool value) { return value ? "yes" : "no"; }

void run_surface(ReconstructArguments& arguments) {
  // Everything is checked before the work starts and before anything is written.
  if (arguments.method.empty()) throw core::InputError(std::string("--method"), "required with a CLOUD");
  if (arguments.out.empty()) throw core::InputError(std::string("--out"), "required with a CLOUD");
  arguments.options.method = reconstruct::parse_method(arguments.method);
  arguments.options.preprocess.estimate_normals = !arguments.no_estimate_normals;
  arguments.options.validate();
  core::check_mesh_output_path(arguments.out);
  const core::TactileCloud cloud = core::read_cloud(arguments.cloud);

  const reconstruct::SurfaceReconstruction result =
      reconstruct::reconstruct_surface(cloud, arguments.options, arguments.cloud.string());
  const geometry::MeshValidity validity = geometry::check_mesh_validity(result.mesh);
  core::write_mesh(result.mesh, arguments.out);

  const char* normals = !result.had_normals ? "none" : result.estimated_normals ? "estimated" : "from the cloud";
  std::printf("%s: %lld of %lld points after preprocessing (normals: %s)\n", arguments.method.c_str(),
              static_cast<long long>(result.points_used), static_cast<long long>(result.input_points), normals);
  std::printf("mesh: %lld vertices, %lld faces, closed %s, manifold %s, watertight %s\n",
              static_cast<long long>(result.mesh.num_vertices()), static_cast<long long>(result.mesh.num_faces()),
              yes_no(validity.closed), yes_no(validity.oriented_manifold), yes_no(validity.watertight()));
  std::printf("wall time: preprocessing %.3f s, %s %.3f s\n", result.preprocess_s, arguments.method.c_str(),
              result.method_s);
  std::printf("wrote %s\n", arguments.out.string().c_str());
}

void run_occupancy(const ReconstructArguments& arguments) {
  std::optional<Eigen::AlignedBox3d> box;
  if (!arguments.truth.empty()) {
    // The map is in world coordinates, the truth in the object's frame.
    const std::filesystem::path map = std::filesystem::is_directory(arguments.occupancy)
                                          ? arguments.occupancy / "occupancy.bt"
                                          : arguments.occupancy;
    const experiment::PlacedGroundTruth truth = experiment::load_placed_ground_truth(arguments.truth, map);
    if (const auto placement = evaluate::describe_placement(truth.pose)) std::printf("%s\n", placement->c_str());
    const core::GroundTruthObject& object = truth.object;
    box = Eigen::AlignedBox3d(object.mesh.vertices.colwise().minCoeff().transpose(),
                              object.mesh.vertices.colwise().maxCoeff().transpose());
  }
  const reconstruct::OccupancyVolumes volumes = reconstruct::measure_occupancy(arguments.occupancy, box);
  const double total_m3 = volumes.box.volume();
  constexpr double kCm3PerM3 = 1e6;
  std::printf("occupancy: resolution %.4g m, box %s [%.4f %.4f %.4f] to [%.4f %.4f %.4f] m (%.2f cm3)\n",
              volumes.resolution_m, box ? "of the ground truth" : "of the occupied voxels", volumes.box.min().x(),
              volumes.box.min().y(), volumes.box.min().z(), volumes.box.max().x(), volumes.box.max().y(),
              volumes.box.max().z(), total_m3 * kCm3PerM3);
  const auto line = [&](const char* name, double volume_m3) {
    std::printf("%-9s %10.3f cm3 (%5.1f %%)\n", name, volume_m3 * kCm3PerM3,
                total_m3 > 0.0 ? 100.0 * volume_m3 / total_m3 : 0.0);
  };
  line("occupied", volumes.occupied_m3);
  line("free", volumes.free_m3);
  line("unknown", volumes.unknown_m3);
}

void run_reconstruct(ReconstructArguments& arguments) {
  if (!arguments.occupancy.empty()) {
    run_occupancy(arguments);
  } else if (!arguments.truth.empty()) {
    throw core::InputError(std::string("--gt"), "only with --occupancy (score meshes with palpate evaluate)");
  } else if (!arguments.cloud.empty()) {
    run_surface(arguments);
  } else {
    throw core::InputError(std::string("reconstruct"), "give a CLOUD (with --method and --out) or --occupancy RUN_DIR");
  }
}

}  // namespace

void add_reconstruct_command(CLI::App& app) {
  auto arguments = std::make_shared<ReconstructArguments>();
  reconstruct::SurfaceReconstructionOptions& o = arguments->options;
  CLI::App* command = app.add_subcommand(
      "reconstruct",
      "Surface mesh from a tactile cloud (poisson, alpha-wrap, afsr, gp3), written by extension (.ply .obj .stl); "
      "or, with --occupancy, the occupied / free / unknown volumes of a run's occupancy.bt");
  OptionTable table(command);
  CLI::Option* cloud = command->add_option("CLOUD", arguments->cloud, "Tactile cloud (.pcd or .ply)");
  command->add_option("--method", arguments->method, "poisson, alpha-wrap, afsr or gp3");
  command->add_option("--out", arguments->out, "Output mesh (.ply, .obj or .stl)");
  CLI::Option* occupancy = command->add_option(
      "--occupancy", arguments->occupancy, "Run directory holding occupancy.bt (or the .bt file): print its volumes");
  command->add_option("--gt", arguments->truth,
                      "With --occupancy: measure inside the bounding box of this object (YAML or mesh) instead "
                      "of that of the occupied voxels");
  occupancy->excludes(cloud);

  // Preprocessing.
  table.add("--voxel", o.preprocess.voxel_size_m, "PreprocessOptions::voxel_size_m", "Voxel grid edge, m (0: off)")->capture_default_str();
  table.add("--outlier-neighbours", o.preprocess.outlier_neighbours, "PreprocessOptions::outlier_neighbours",
                      "Neighbours of statistical outlier removal (0: off)")
      ->capture_default_str();
  table.add("--outlier-std", o.preprocess.outlier_std_ratio, "PreprocessOptions::outlier_std_ratio",
                      "Outlier: mean neighbour distance above the cloud's mean by this many standard deviations")
      ->capture_default_str();
  table.add("--mls-radius", o.preprocess.mls_radius_m, "PreprocessOptions::mls_radius_m", "Moving least squares smoothing radius, m (0: off)")
      ->capture_default_str();
  command->add_flag("--no-estimate-normals", arguments->no_estimate_normals,
                    "Reject clouds without normals for poisson and gp3 instead of estimating them");
  table.add("--normal-neighbours", o.preprocess.normal_neighbours, "PreprocessOptions::normal_neighbours",
                      "Neighbours of normal estimation and orientation")
      ->capture_default_str();
  // Poisson.
  table.add("--poisson-spacing-neighbours", o.poisson.spacing_neighbours, "PoissonOptions::spacing_neighbours",
                      "Poisson: neighbours of the average spacing s")
      ->capture_default_str();
  table.add("--poisson-angle", o.poisson.min_triangle_angle_deg, "PoissonOptions::min_triangle_angle_deg", "Poisson: minimum triangle angle, degrees")
      ->capture_default_str();
  table.add("--poisson-radius", o.poisson.max_triangle_radius_spacings, "PoissonOptions::max_triangle_radius_spacings",
                      "Poisson: maximum triangle size, in units of s")
      ->capture_default_str();
  table.add("--poisson-distance", o.poisson.max_surface_distance_spacings, "PoissonOptions::max_surface_distance_spacings",
                      "Poisson: maximum distance of triangles to the implicit surface, in units of s")
      ->capture_default_str();
  table.add("--poisson-min-thickness", o.poisson.min_thickness_ratio, "PoissonOptions::min_thickness_ratio",
                      "Poisson: reject clouds flatter than this (smallest / largest principal spread)")
      ->capture_default_str();
  table.add("--poisson-trim", o.poisson.trim_distance_spacings, "PoissonOptions::trim_distance_spacings",
                      "Poisson: cut away faces farther than this from every point, in units of s (0: the closed surface)")
      ->capture_default_str();
  // Alpha wrapping.
  table.add("--relative-alpha", o.alpha_wrap.relative_alpha, "AlphaWrapOptions::relative_alpha", "alpha-wrap: alpha = bbox diagonal / this")
      ->capture_default_str();
  table.add("--relative-offset", o.alpha_wrap.relative_offset, "AlphaWrapOptions::relative_offset",
                      "alpha-wrap: offset = bbox diagonal / this")
      ->capture_default_str();
  table.add("--alpha", o.alpha_wrap.alpha_m, "AlphaWrapOptions::alpha_m", "alpha-wrap: absolute alpha, m (0: relative)")
      ->capture_default_str();
  table.add("--offset", o.alpha_wrap.offset_m, "AlphaWrapOptions::offset_m", "alpha-wrap: absolute offset, m (0: relative)")
      ->capture_default_str();
  // Advancing front.
  table.add("--afsr-radius-ratio", o.advancing_front.radius_ratio_bound, "AdvancingFrontOptions::radius_ratio_bound",
                      "afsr: radius ratio bound of candidate triangles")
      ->capture_default_str();
  table.add("--afsr-beta", o.advancing_front.beta_rad, "AdvancingFrontOptions::beta_rad", "afsr: sharpest dihedral angle, radians")
      ->capture_default_str();
  // Greedy projection.
  table.add("--gp3-radius", o.greedy_projection.search_radius_m, "GreedyProjectionOptions::search_radius_m",
                      "gp3: neighbourhood radius, m (0: 4 x average spacing)")
      ->capture_default_str();
  table.add("--gp3-mu", o.greedy_projection.mu, "GreedyProjectionOptions::mu", "gp3: longest edge / nearest-neighbour distance")
      ->capture_default_str();
  table.add("--gp3-neighbours", o.greedy_projection.max_neighbours, "GreedyProjectionOptions::max_neighbours", "gp3: neighbours searched per point")
      ->capture_default_str();
  table.add("--gp3-surface-angle", o.greedy_projection.max_surface_angle_rad,
            "GreedyProjectionOptions::max_surface_angle_rad",
            "gp3: largest angle between neighbouring normals joined by a triangle, radians")
      ->capture_default_str();
  table.add("--gp3-min-angle", o.greedy_projection.min_triangle_angle_rad,
            "GreedyProjectionOptions::min_triangle_angle_rad", "gp3: smallest triangle angle, radians")
      ->capture_default_str();
  table.add("--gp3-max-angle", o.greedy_projection.max_triangle_angle_rad,
            "GreedyProjectionOptions::max_triangle_angle_rad", "gp3: largest triangle angle, radians")
      ->capture_default_str();
  table.on_run([arguments] { run_reconstruct(*arguments); });
}

}  // namespace palpate::cli
