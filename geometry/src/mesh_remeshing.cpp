#include "palpate/geometry/mesh_remeshing.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>

#include "surface_mesh_conversion.hpp"

namespace palpate::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
// Remeshing constructs points (projections, midpoints) in double precision:
// CGAL does not support exact constructions here.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

}  // namespace

void RemeshOptions::validate() const {
  if (!(target_edge_m > 0.0)) throw std::invalid_argument("RemeshOptions.target_edge_m must be > 0");
  if (!(feature_angle_deg > 0.0 && feature_angle_deg < 180.0)) {
    throw std::invalid_argument("RemeshOptions.feature_angle_deg must be in (0, 180)");
  }
  if (iterations < 1) throw std::invalid_argument("RemeshOptions.iterations must be >= 1");
}

core::TriangleMesh remesh_isotropic(const core::TriangleMesh& mesh, const RemeshOptions& options) {
  options.validate();
  SurfaceMesh surface = to_surface_mesh<Kernel::Point_3>(mesh);
  auto crease = surface.add_property_map<SurfaceMesh::Edge_index, bool>("e:crease", false).first;
  PMP::detect_sharp_edges(surface, options.feature_angle_deg, crease);
  PMP::isotropic_remeshing(faces(surface), options.target_edge_m, surface,
                           PMP::parameters::number_of_iterations(static_cast<unsigned>(options.iterations))
                               .edge_is_constrained_map(crease));
  surface.remove_property_map(crease);
  return to_triangle_mesh(surface);
}

}  // namespace palpate::geometry
