// Greedy projection triangulation with PCL.

#include "palpate/reconstruct/greedy_projection.hpp"

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>

#include <numbers>
#include <vector>

#include "palpate/core/option_check.hpp"
#include "palpate/core/input_error.hpp"
#include "pcl_point_normals.hpp"

namespace palpate::reconstruct {
namespace {

constexpr int kSpacingNeighbours = 6;
constexpr double kRadiusSpacings = 4.0;

}  // namespace

void GreedyProjectionOptions::validate() const {
  core::require_non_negative(search_radius_m, "GreedyProjectionOptions::search_radius_m");
  core::require(mu > 1.0 && std::isfinite(mu), "GreedyProjectionOptions::mu", "must be > 1, got " + core::format_number(mu));
  core::require_at_least(max_neighbours, 3, "GreedyProjectionOptions::max_neighbours");
  constexpr double pi = std::numbers::pi;
  core::require_in_range(max_surface_angle_rad, 1e-9, pi - 1e-9, "GreedyProjectionOptions::max_surface_angle_rad");
  core::require_in_range(min_triangle_angle_rad, 1e-9, pi / 3.0, "GreedyProjectionOptions::min_triangle_angle_rad");
  core::require_in_range(max_triangle_angle_rad, pi / 3.0, pi - 1e-9, "GreedyProjectionOptions::max_triangle_angle_rad");
}

core::TriangleMesh reconstruct_greedy_projection(const OrientedPoints& points,
                                                 const GreedyProjectionOptions& options) {
  options.validate();
  if (points.size() < kGreedyProjectionMinimumPoints) {
    throw core::InputError(points.source, "gp3 needs at least " + std::to_string(kGreedyProjectionMinimumPoints) +
                                              " points after preprocessing, got " + std::to_string(points.size()));
  }
  if (!points.has_normals()) throw core::InputError(points.source, "gp3 needs normals");
  const auto cloud = pcl_point_normals(points);
  const double radius_m = options.search_radius_m > 0.0
                              ? options.search_radius_m
                              : kRadiusSpacings * average_spacing_m(points.points, kSpacingNeighbours);

  if (!(radius_m > 0.0)) {
    throw core::InputError(points.source, "gp3: the " + std::to_string(points.size()) +
                                              " points coincide, no neighbourhood to triangulate");
  }
  pcl::GreedyProjectionTriangulation<pcl::PointNormal> triangulation;
  triangulation.setInputCloud(cloud);
  triangulation.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  triangulation.setSearchRadius(radius_m);
  triangulation.setMu(options.mu);
  triangulation.setMaximumNearestNeighbors(options.max_neighbours);
  triangulation.setMaximumSurfaceAngle(options.max_surface_angle_rad);
  triangulation.setMinimumAngle(options.min_triangle_angle_rad);
  triangulation.setMaximumAngle(options.max_triangle_angle_rad);
  // The normals are oriented (skin or MST): wind the triangles around them.
  triangulation.setNormalConsistency(true);
  triangulation.setConsistentVertexOrdering(true);
  std::vector<pcl::Vertices> polygons;
  triangulation.reconstruct(polygons);

  core::TriangleMesh all;
  all.vertices = points.points;
  all.faces.resize(static_cast<Eigen::Index>(polygons.size()), 3);
  Eigen::Index f = 0;
  for (const pcl::Vertices& polygon : polygons) {
    if (polygon.vertices.size() != 3) continue;
    for (int c = 0; c < 3; ++c) all.faces(f, c) = static_cast<int>(polygon.vertices[static_cast<std::size_t>(c)]);
    ++f;
  }
  all.faces.conservativeResize(f, 3);
  if (f == 0) {
    throw core::InputError(points.source, "gp3 found no triangle through the " + std::to_string(points.size()) +
                                              " points (search radius " + core::format_number(radius_m) + " m)");
  }
  return core::submesh(all, Eigen::VectorXi::LinSpaced(f, 0, static_cast<int>(f) - 1));
}

}  // namespace palpate::reconstruct
