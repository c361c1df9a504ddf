#pragma once
// Greedy projection triangulation (Marton et al. 2009, PCL): triangulates each
// point's neighbourhood projected on its tangent plane, keeping the points as
// vertices. Fast and local; needs oriented normals; leaves holes where the
// sampling is sparse.

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

struct GreedyProjectionOptions {
  /// Neighbourhood radius, m; 0 (default) uses 4 × the average spacing of the
  /// points over 6 neighbours.
  double search_radius_m = 0.0;
  /// Edges may reach mu × the distance from a point to its nearest neighbour; > 1.
  double mu = 2.5;
  /// Neighbours searched per point; ≥ 3.
  int max_neighbours = 100;
  /// Neighbours whose normal deviates more than this are not connected, radians, in (0, π).
  double max_surface_angle_rad = 0.7853981633974483;
  /// Triangle angle bounds, radians: 0 < min < π/3 < max < π.
  double min_triangle_angle_rad = 0.17453292519943295;
  double max_triangle_angle_rad = 2.0943951023931953;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

/// The automatic radius needs 6 neighbours, a triangle 3 points: 7.
inline constexpr Eigen::Index kGreedyProjectionMinimumPoints = 7;

/// Requires points.has_normals(); vertices are the points (unused ones
/// dropped), wound counter-clockwise around the normals. Throws
/// core::InputError naming points.source for fewer than
/// kGreedyProjectionMinimumPoints or when no triangle is found.
[[nodiscard]] core::TriangleMesh reconstruct_greedy_projection(const OrientedPoints& points,
                                                               const GreedyProjectionOptions& options);

}  // namespace palpate::reconstruct
