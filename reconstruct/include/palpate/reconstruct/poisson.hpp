#pragma once
// Poisson surface reconstruction (Kazhdan et al. 2006) as CGAL
// implements it: an implicit function solved on a Delaunay refinement of the
// oriented points, contoured by the CGAL surface mesher, then trimmed to the
// points. The level set is closed by construction: where the points leave a
// hole (the open top of a cup's inside, a patch of touches) it closes it far
// from any point, and trimming cuts that part away.

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

struct PoissonOptions {
  /// Neighbours over which the average point spacing s is measured; ≥ 1.
  int spacing_neighbours = 6;
  /// Lower bound on the angles of the output triangles, degrees, in (0, 30].
  double min_triangle_angle_deg = 20.0;
  /// Upper bound on the radius of the surface Delaunay balls, in units of s; > 0.
  double max_triangle_radius_spacings = 30.0;
  /// Upper bound on the distance between a triangle's circumcentre and its
  /// Delaunay ball's centre (how far triangles stray from the implicit
  /// surface), in units of s; > 0.
  double max_surface_distance_spacings = 0.375;
  /// Clouds flatter than this (smallest over largest principal standard
  /// deviation) are rejected, in [0, 1]: CGAL refines the Delaunay
  /// triangulation of a nearly flat cloud towards its cap of 10 million
  /// vertices, minutes and gigabytes (the 0.3 m table scan of data/examples,
  /// ratio 0.005, ran out of 5 minutes and 4 GB); a band around a cup is 0.2–0.3.
  double min_thickness_ratio = 0.02;
  /// Faces farther than this from every point (any corner or the centroid)
  /// are cut away, in units of s; ≥ 0. 0 keeps the closed level set. The
  /// default, 3, keeps every face over the points and a rim of at most 3 s
  /// beyond the last of them.
  double trim_distance_spacings = 3.0;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

/// At least this many points: the spacing needs spacing_neighbours + 1 (7 by
/// default) and the implicit function a 3-D Delaunay triangulation.
[[nodiscard]] Eigen::Index poisson_minimum_points(const PoissonOptions& options);

/// Requires points.has_normals(). Closed and consistently oriented when
/// trim_distance_spacings is 0; otherwise open where the points end. Throws
/// core::InputError naming points.source for fewer than poisson_minimum_points,
/// for points that do not span a volume (see min_thickness_ratio), or when CGAL
/// finds no implicit function or no surface (none left after trimming).
[[nodiscard]] core::TriangleMesh reconstruct_poisson(const OrientedPoints& points, const PoissonOptions& options);

}  // namespace palpate::reconstruct
