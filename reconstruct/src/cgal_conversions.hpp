#pragma once
// Between palpate's Eigen arrays and CGAL's point ranges and surface meshes;
// private to reconstruct/, included only by the CGAL method files.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::reconstruct {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

inline std::vector<Kernel::Point_3> to_cgal_points(const Eigen::MatrixX3d& points) {
  std::vector<Kernel::Point_3> out;
  out.reserve(static_cast<std::size_t>(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i) out.emplace_back(points(i, 0), points(i, 1), points(i, 2));
  return out;
}

/// Vertices renumbered 0… in the mesh's vertex order (removed elements skipped).
inline core::TriangleMesh to_triangle_mesh(const SurfaceMesh& mesh) {
  core::TriangleMesh out;
  out.vertices.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  std::vector<int> index(mesh.num_vertices(), -1);
  int next = 0;
  for (const SurfaceMesh::Vertex_index v : mesh.vertices()) {
    const Kernel::Point_3& p = mesh.point(v);
    out.vertices.row(next) << p.x(), p.y(), p.z();
    index[v.idx()] = next++;
  }
  out.faces.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (const SurfaceMesh::Face_index face : mesh.faces()) {
    int corner = 0;
    for (const SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(face), mesh)) {
      if (corner < 3) out.faces(f, corner) = index[v.idx()];
      ++corner;
    }
    if (corner == 3) ++f;
  }
  out.faces.conservativeResize(f, 3);
  return out;
}

}  // namespace palpate::reconstruct
