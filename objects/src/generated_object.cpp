#include "palpate/objects/generated_object.hpp"

#include "palpate/core/mesh_io.hpp"

namespace palpate::objects {

void round_to_float(core::TriangleMesh& mesh) {
  mesh.vertices = mesh.vertices.cast<float>().cast<double>();
}

void write_generated_object(const GeneratedObject& object, const std::filesystem::path& dir) {
  const std::string& name = object.truth.name;
  std::map<std::string, std::string> files{{"", name + ".ply"}};
  for (const auto& [region, mesh] : object.truth.regions) files[region] = name + "." + region + ".ply";
  core::write_mesh(object.truth.mesh, dir / files.at(""));
  for (const auto& [region, mesh] : object.truth.regions) core::write_mesh(mesh, dir / files.at(region));
  // The YAML last: once it exists, every mesh it names is complete.
  core::write_ground_truth_metadata(object.truth, files, object.description, kObjectFrame, object.region_descriptions,
                              dir / (name + ".yaml"));
}

}  // namespace palpate::objects
