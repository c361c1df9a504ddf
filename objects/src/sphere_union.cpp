#include "palpate/objects/sphere_union.hpp"

#include <sstream>
#include <stdexcept>

#include "palpate/geometry/mesh_boolean.hpp"
#include "palpate/geometry/mesh_remeshing.hpp"
#include "primitive_meshes.hpp"

namespace palpate::objects {
namespace {

std::string describe(const SphereUnionParams& params) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  text << "Exp 1 shape: the union of " << params.spheres.size()
       << " overlapping spheres of different radii, one non-convex surface. Spheres (centre x, y, z; radius), m:";
  for (std::size_t i = 0; i < params.spheres.size(); ++i) {
    const Sphere& s = params.spheres[i];
    text << (i == 0 ? " " : "; ") << "(" << s.center_m.x() << ", " << s.center_m.y() << ", " << s.center_m.z()
         << "; " << s.radius_m << ")";
  }
  text.precision(1);
  text << ". Triangles of about " << params.edge_m * 1000.0 << " mm.";
  return text.str();
}

}  // namespace

void SphereUnionParams::validate() const {
  if (spheres.empty()) throw std::invalid_argument("SphereUnionParams.spheres must not be empty");
  double lowest = spheres.front().center_m.z() - spheres.front().radius_m;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const std::string field = "SphereUnionParams.spheres[" + std::to_string(i) + "]";
    if (!spheres[i].center_m.allFinite()) throw std::invalid_argument(field + ".center_m must be finite");
    if (!(spheres[i].radius_m > 0.0)) throw std::invalid_argument(field + ".radius_m must be > 0");
    lowest = std::min(lowest, spheres[i].center_m.z() - spheres[i].radius_m);
  }
  if (lowest != 0.0) throw std::invalid_argument("SphereUnionParams.spheres must have their lowest point at z = 0");
  if (!(edge_m > 0.0)) throw std::invalid_argument("SphereUnionParams.edge_m must be > 0");
}

GeneratedObject build_sphere_union(const SphereUnionParams& params) {
  params.validate();
  std::vector<core::TriangleMesh> spheres;
  for (const Sphere& sphere : params.spheres) {
    spheres.push_back(geodesic_sphere(sphere.center_m, sphere.radius_m, params.edge_m));
  }
  GeneratedObject object;
  object.truth.name = "spheres";
  geometry::RemeshOptions remesh;
  remesh.target_edge_m = params.edge_m;
  core::TriangleMesh& mesh = object.truth.mesh;
  mesh = geometry::remesh_isotropic(geometry::mesh_union(spheres), remesh);
  // Remeshing may lift the lowest vertex off the ground by a hair (1e-10 m);
  // the object frame wants z = 0 exactly there.
  mesh.vertices.col(2).array() -= mesh.vertices.col(2).minCoeff();
  round_to_float(mesh);
  object.description = describe(params);
  add_exposed_region(object);
  return object;
}

}  // namespace palpate::objects
