#pragma once
// A triangle mesh as two Eigen arrays, in the style of libigl and Open3D:
// the algorithms that use it are free functions, not methods.

#include <Eigen/Core>
#include <string>

namespace palpate::core {

struct TriangleMesh {
  /// V×3, one vertex per row, metres, in the mesh's own frame.
  Eigen::MatrixX3d vertices;
  /// F×3, counter-clockwise seen from outside (outward normals), 0-based rows of `vertices`.
  Eigen::MatrixX3i faces;

  [[nodiscard]] Eigen::Index num_vertices() const { return vertices.rows(); }
  [[nodiscard]] Eigen::Index num_faces() const { return faces.rows(); }
};

/// Returns an empty string when every coordinate is finite and every face index
/// is in range, otherwise a one-line description of the first problem.
[[nodiscard]] std::string find_mesh_defect(const TriangleMesh& mesh);

/// F areas in m².
[[nodiscard]] Eigen::VectorXd face_areas(const TriangleMesh& mesh);
/// F×3 unit normals from the winding (zero rows for degenerate faces).
[[nodiscard]] Eigen::MatrixX3d face_normals(const TriangleMesh& mesh);
[[nodiscard]] double surface_area(const TriangleMesh& mesh);

/// The mesh made of the listed faces of `mesh`, with unused vertices dropped.
[[nodiscard]] TriangleMesh submesh(const TriangleMesh& mesh, const Eigen::VectorXi& face_indices);

/// Appends b to a (vertices renumbered); no welding.
void append(TriangleMesh& a, const TriangleMesh& b);

}  // namespace palpate::core
