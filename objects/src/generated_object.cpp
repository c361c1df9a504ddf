#include "palpate/objects/generated_object.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "palpate/core/mesh_io.hpp"
#include "palpate/core/triangle_mesh.hpp"

namespace palpate::objects {

void add_exposed_region(GeneratedObject& object) {
  const core::TriangleMesh& mesh = object.truth.mesh;
  // A face of no area has a zero normal, which does not point down: it is kept.
  const Eigen::MatrixX3d normals = core::face_normals(mesh);
  std::vector<int> kept;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    const bool on_ground = std::abs(a.z()) <= kGroundTolerance_m && std::abs(b.z()) <= kGroundTolerance_m &&
                           std::abs(c.z()) <= kGroundTolerance_m;
    const bool facing_down = normals(f, 2) < 0.0;
    if (!(on_ground && facing_down)) kept.push_back(static_cast<int>(f));
  }
  const Eigen::Index removed = mesh.num_faces() - static_cast<Eigen::Index>(kept.size());
  object.truth.regions[core::kExposedRegion] =
      core::submesh(mesh, Eigen::Map<const Eigen::VectorXi>(kept.data(), static_cast<Eigen::Index>(kept.size())));
  std::ostringstream description;
  if (removed == 0) {
    description << "the whole surface: no face lies on the ground (the object stands on a point or an edge)";
  } else {
    description << "the surface without the " << removed << " faces it stands on (every corner within "
                << kGroundTolerance_m * 1e6 << " micrometre of z = 0, normal pointing down)";
  }
  object.region_descriptions[core::kExposedRegion] = description.str();
}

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
