// palpate objects: regenerates the ground-truth objects (meshes, region meshes
// and metadata YAML) of data/objects/, and the demo scan of the table made
// from them (data/examples/).

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>

#include "commands.hpp"
#include "palpate/core/cloud_io.hpp"
#include "palpate/core/input_error.hpp"
#include "palpate/geometry/mesh_validity.hpp"
#include "palpate/objects/object_catalog.hpp"
#include "palpate/objects/synthetic_scan.hpp"

namespace palpate::cli {
namespace {

struct ObjectsArguments {
  std::filesystem::path out = std::filesystem::path(PALPATE_DATA_DIR) / "objects";
  std::filesystem::path examples = std::filesystem::path(PALPATE_DATA_DIR) / "examples";
  std::string only;
};

// The stand-in for an Exp 1 run until the simulator lands: four fingertips
// sweeping the table's top (default raster options, seeded).
constexpr const char* kDemoObject = "table-bump";

void write_demo_scan(const objects::GeneratedObject& table, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(std::string("--examples"), "cannot create directory " + dir.string() + ": " + ec.message());
  const core::TactileCloud scan = objects::synthesize_raster_scan(table.truth.mesh);
  core::write_cloud(scan, dir / (std::string(kDemoObject) + "-scan.pcd"));
  std::cout << "wrote the demo scan (" << scan.size() << " samples) to " << dir.string() << "\n";
}

void run_objects(const ObjectsArguments& arguments) {
  std::error_code ec;
  std::filesystem::create_directories(arguments.out, ec);
  if (ec) throw core::InputError(std::string("--out"), "cannot create directory " + arguments.out.string() + ": " + ec.message());

  const std::vector<std::string> names =
      arguments.only.empty() ? objects::object_names() : std::vector<std::string>{arguments.only};
  for (const std::string& name : names) {
    const objects::GeneratedObject object = objects::generate_object(name);
    objects::write_generated_object(object, arguments.out);
    const geometry::MeshValidity validity = geometry::check_mesh_validity(object.truth.mesh);
    std::cout << std::left << std::setw(13) << name << std::right << " faces " << std::setw(6)
              << object.truth.mesh.num_faces() << "  area " << std::fixed << std::setprecision(4)
              << core::surface_area(object.truth.mesh) << " m^2  volume " << std::scientific << std::setprecision(3)
              << validity.volume_m3 << " m^3  watertight " << (validity.watertight() ? "yes" : "no")
              << std::defaultfloat;
    if (!validity.watertight()) std::cout << " (" << validity.first_failure() << ")";
    std::cout << "\n";
    if (name == kDemoObject) write_demo_scan(object, arguments.examples);
  }
  std::cout << "wrote " << names.size() << " object(s) to " << arguments.out.string() << "\n";
}

}  // namespace

void add_objects_command(CLI::App& app) {
  auto arguments = std::make_shared<ObjectsArguments>();
  CLI::App* command = app.add_subcommand(
      "objects",
      "Regenerate the ground-truth objects: for each, NAME.ply, one NAME.REGION.ply per scored region and the "
      "metadata NAME.yaml (deterministic: two runs give identical files)");
  command->add_option("--out", arguments->out, "Output directory (created if missing)")->capture_default_str();
  command->add_option("--examples", arguments->examples, "Output directory of the demo scan of table-bump")
      ->capture_default_str();
  command->add_option("--only", arguments->only, "Generate only this object")
      ->check(CLI::IsMember(objects::object_names()));
  command->callback([arguments] { run_objects(*arguments); });
}

}  // namespace palpate::cli
