#pragma once
// core::TriangleMesh <-> CGAL::Surface_mesh, for the .cpp files of evaluate
// that run CGAL algorithms (private header: CGAL stays out of public ones).

#include <CGAL/Surface_mesh.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::geometry {

/// Throws std::invalid_argument naming the first face that CGAL refuses
/// (it would make the surface non-manifold).
template <typename Point>
CGAL::Surface_mesh<Point> to_surface_mesh(const core::TriangleMesh& mesh) {
  using SurfaceMesh = CGAL::Surface_mesh<Point>;
  SurfaceMesh out;
  std::vector<typename SurfaceMesh::Vertex_index> vertices;
  vertices.reserve(static_cast<std::size_t>(mesh.num_vertices()));
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    vertices.push_back(out.add_vertex(Point(mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2))));
  }
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    if (out.add_face(vertices[mesh.faces(f, 0)], vertices[mesh.faces(f, 1)], vertices[mesh.faces(f, 2)]) ==
        SurfaceMesh::null_face()) {
      throw std::invalid_argument("face " + std::to_string(f) + " makes the surface non-manifold");
    }
  }
  return out;
}

/// Collects `mesh`'s garbage (the elements algorithms removed), so that its
/// vertex indices are 0…V−1, then copies it with coordinates rounded to double.
template <typename Point>
core::TriangleMesh to_triangle_mesh(CGAL::Surface_mesh<Point>& mesh) {
  using SurfaceMesh = CGAL::Surface_mesh<Point>;
  mesh.collect_garbage();
  core::TriangleMesh out;
  out.vertices.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  for (const typename SurfaceMesh::Vertex_index v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    out.vertices.row(static_cast<Eigen::Index>(v.idx())) << CGAL::to_double(p.x()), CGAL::to_double(p.y()),
        CGAL::to_double(p.z());
  }
  out.faces.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  Eigen::Index row = 0;
  for (const typename SurfaceMesh::Face_index f : mesh.faces()) {
    int k = 0;
    for (const typename SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      out.faces(row, k++) = static_cast<int>(v.idx());
    }
    ++row;
  }
  return out;
}

}  // namespace palpate::geometry
