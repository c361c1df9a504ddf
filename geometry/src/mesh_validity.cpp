#include "palpate/geometry/mesh_validity.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <vector>

namespace palpate::geometry {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
// Exact predicates decide intersections and orientation exactly on the
// double coordinates; nothing here constructs new points.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

}  // namespace

bool MeshValidity::watertight() const {
  return oriented_manifold && closed && self_intersection_free && outward_oriented && volume_m3 > 0.0;
}

std::string MeshValidity::first_failure() const {
  if (!oriented_manifold) {
    return "not an oriented manifold (a face repeats a vertex, an edge has more than two faces or two faces "
           "traversing it the same way, or a vertex is pinched)";
  }
  if (!closed) return "not closed (border edges)";
  if (!self_intersection_free) return "faces intersect (or a face has zero area)";
  if (!outward_oriented) return "normals point inward";
  if (!(volume_m3 > 0.0)) return "encloses no volume";
  return {};
}

MeshValidity check_mesh_validity(const core::TriangleMesh& mesh) {
  MeshValidity validity;
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(mesh.num_vertices()));
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    points.emplace_back(mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
  }
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(static_cast<std::size_t>(mesh.num_faces()));
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    triangles.push_back({static_cast<std::size_t>(mesh.faces(f, 0)), static_cast<std::size_t>(mesh.faces(f, 1)),
                         static_cast<std::size_t>(mesh.faces(f, 2))});
  }
  if (triangles.empty() || !PMP::is_polygon_soup_a_polygon_mesh(triangles)) return validity;
  validity.oriented_manifold = true;

  SurfaceMesh surface;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, surface);
  auto component = surface.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:component", 0).first;
  validity.connected_components = PMP::connected_components(surface, component);
  validity.self_intersection_free = !PMP::does_self_intersect(surface);
  validity.closed = CGAL::is_closed(surface);
  if (!validity.closed) return validity;
  validity.outward_oriented = PMP::is_outward_oriented(surface);
  validity.volume_m3 = CGAL::to_double(PMP::volume(surface));
  return validity;
}

}  // namespace palpate::geometry
