// PCL's Poisson reconstruction, the bench's peer.

#include "palpate/reconstruct/pcl_poisson.hpp"

#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>

#include <memory>
#include <string>

#include "palpate/core/input_error.hpp"
#include "palpate/core/option_check.hpp"
#include "pcl_point_normals.hpp"

namespace palpate::reconstruct {

void PclPoissonOptions::validate() const {
  core::require_count_in_range(depth, 1, 12, "PclPoissonOptions::depth");
  core::require_count_in_range(solver_divide, 1, depth, "PclPoissonOptions::solver_divide");
  core::require_count_in_range(iso_divide, 1, depth, "PclPoissonOptions::iso_divide");
  core::require_non_negative(point_weight, "PclPoissonOptions::point_weight");
}

core::TriangleMesh reconstruct_pcl_poisson(const OrientedPoints& points, const PclPoissonOptions& options) {
  options.validate();
  if (points.size() < 4) throw core::InputError(points.source, "PCL poisson needs at least 4 points");
  if (!points.has_normals()) throw core::InputError(points.source, "PCL poisson needs normals");
  const auto cloud = pcl_point_normals(points);
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth(options.depth);
  poisson.setSolverDivide(options.solver_divide);
  poisson.setIsoDivide(options.iso_divide);
  poisson.setPointWeight(static_cast<float>(options.point_weight));
  poisson.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointNormal> vertices;
  std::vector<pcl::Vertices> polygons;
  poisson.reconstruct(vertices, polygons);

  core::TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    mesh.vertices.row(static_cast<Eigen::Index>(v)) = vertices[v].getVector3fMap().cast<double>().transpose();
  }
  // Marching cubes gives triangles; a polygon of more corners is fanned.
  Eigen::Index triangles = 0;
  for (const pcl::Vertices& polygon : polygons) {
    if (polygon.vertices.size() >= 3) triangles += static_cast<Eigen::Index>(polygon.vertices.size()) - 2;
  }
  mesh.faces.resize(triangles, 3);
  Eigen::Index f = 0;
  for (const pcl::Vertices& polygon : polygons) {
    for (std::size_t c = 2; c < polygon.vertices.size(); ++c) {
      mesh.faces.row(f++) << static_cast<int>(polygon.vertices[0]), static_cast<int>(polygon.vertices[c - 1]),
          static_cast<int>(polygon.vertices[c]);
    }
  }
  if (mesh.faces.rows() == 0) {
    throw core::InputError(points.source, "PCL poisson found no surface through the " +
                                              std::to_string(points.size()) + " points");
  }
  return mesh;
}

}  // namespace palpate::reconstruct
