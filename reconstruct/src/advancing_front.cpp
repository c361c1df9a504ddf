// Advancing-front surface reconstruction with CGAL.

#include "palpate/reconstruct/advancing_front.hpp"

#include <CGAL/Advancing_front_surface_reconstruction.h>

#include <array>
#include <numbers>
#include <vector>

#include "cgal_conversions.hpp"
#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"
#include "spans_volume.hpp"

namespace palpate::reconstruct {
namespace {

// The method orients each surface consistently but with an arbitrary sign;
// the normals (when known) decide it by majority over the faces.
void orient_along_normals(core::TriangleMesh& mesh, const Eigen::MatrixX3d& vertex_normals) {
  const Eigen::MatrixX3d face_normals = core::face_normals(mesh);
  Eigen::Index agree = 0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::RowVector3d mean = vertex_normals.row(mesh.faces(f, 0)) + vertex_normals.row(mesh.faces(f, 1)) +
                                    vertex_normals.row(mesh.faces(f, 2));
    agree += face_normals.row(f).dot(mean) >= 0.0 ? 1 : -1;
  }
  if (agree < 0) mesh.faces.col(1).swap(mesh.faces.col(2));
}

}  // namespace

void AdvancingFrontOptions::validate() const {
  core::require_in_range(radius_ratio_bound, 1.0, 1e9, "AdvancingFrontOptions::radius_ratio_bound");
  core::require(beta_rad > 0.0 && beta_rad < std::numbers::pi / 2.0, "AdvancingFrontOptions::beta_rad",
                "must be in (0, pi/2) radians, got " + core::format_number(beta_rad));
}

core::TriangleMesh reconstruct_advancing_front(const OrientedPoints& points, const AdvancingFrontOptions& options) {
  options.validate();
  if (points.size() < kAdvancingFrontMinimumPoints) {
    throw core::InputError(points.source, "afsr needs at least " + std::to_string(kAdvancingFrontMinimumPoints) +
                                              " points after preprocessing, got " + std::to_string(points.size()));
  }
  require_spanning_volume(points, "afsr");
  const std::vector<Kernel::Point_3> input = to_cgal_points(points.points);
  std::vector<std::array<std::size_t, 3>> triangles;
  CGAL::advancing_front_surface_reconstruction(input.begin(), input.end(), std::back_inserter(triangles),
                                               options.radius_ratio_bound, options.beta_rad);
  if (triangles.empty()) {
    throw core::InputError(points.source, "afsr found no surface through the " + std::to_string(points.size()) +
                                              " points");
  }
  core::TriangleMesh all;
  all.vertices = points.points;
  all.faces.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int c = 0; c < 3; ++c) all.faces(static_cast<Eigen::Index>(f), c) = static_cast<int>(triangles[f][c]);
  }
  if (points.has_normals()) orient_along_normals(all, points.normals);
  return core::submesh(all, Eigen::VectorXi::LinSpaced(all.num_faces(), 0, static_cast<int>(all.num_faces()) - 1));
}

}  // namespace palpate::reconstruct
