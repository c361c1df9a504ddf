#include "palpate/core/triangle_mesh.hpp"

#include <Eigen/Geometry>
#include <sstream>
#include <vector>

namespace palpate::core {

std::string find_mesh_defect(const TriangleMesh& mesh) {
  for (Eigen::Index v = 0; v < mesh.num_vertices(); ++v) {
    if (!mesh.vertices.row(v).allFinite()) {
      return "vertex " + std::to_string(v) + " has a non-finite coordinate";
    }
  }
  const Eigen::Index n = mesh.num_vertices();
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int index = mesh.faces(f, k);
      if (index < 0 || index >= n) {
        std::ostringstream message;
        message << "face " << f << " refers to vertex " << index << " of " << n;
        return message.str();
      }
    }
  }
  return {};
}

Eigen::VectorXd face_areas(const TriangleMesh& mesh) {
  Eigen::VectorXd areas(mesh.num_faces());
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    areas[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  return areas;
}

Eigen::MatrixX3d face_normals(const TriangleMesh& mesh) {
  Eigen::MatrixX3d normals(mesh.num_faces(), 3);
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    normals.row(f) = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  }
  return normals;
}

double surface_area(const TriangleMesh& mesh) { return face_areas(mesh).sum(); }

TriangleMesh submesh(const TriangleMesh& mesh, const Eigen::VectorXi& face_indices) {
  std::vector<int> new_index(static_cast<std::size_t>(mesh.num_vertices()), -1);
  std::vector<int> kept_vertices;
  TriangleMesh out;
  out.faces.resize(face_indices.size(), 3);
  for (Eigen::Index i = 0; i < face_indices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const int old_index = mesh.faces(face_indices[i], k);
      int& mapped = new_index[static_cast<std::size_t>(old_index)];
      if (mapped < 0) {
        mapped = static_cast<int>(kept_vertices.size());
        kept_vertices.push_back(old_index);
      }
      out.faces(i, k) = mapped;
    }
  }
  out.vertices.resize(static_cast<Eigen::Index>(kept_vertices.size()), 3);
  for (std::size_t v = 0; v < kept_vertices.size(); ++v) {
    out.vertices.row(static_cast<Eigen::Index>(v)) = mesh.vertices.row(kept_vertices[v]);
  }
  return out;
}

void append(TriangleMesh& a, const TriangleMesh& b) {
  const Eigen::Index v0 = a.num_vertices();
  const Eigen::Index f0 = a.num_faces();
  a.vertices.conservativeResize(v0 + b.num_vertices(), 3);
  a.vertices.bottomRows(b.num_vertices()) = b.vertices;
  a.faces.conservativeResize(f0 + b.num_faces(), 3);
  a.faces.bottomRows(b.num_faces()) = b.faces.array() + static_cast<int>(v0);
}

}  // namespace palpate::core
