#pragma once
// Advancing-front surface reconstruction (Cohen-Steiner and Da 2004, CGAL):
// grows an orientable surface of Delaunay triangles of the points themselves,
// adding the most plausible triangle along the front first. No normals needed;
// holes stay open where the sampling is too sparse.

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

struct AdvancingFrontOptions {
  /// Candidate triangles whose radius exceeds this many times the length of
  /// the shortest edge of the front they touch are rejected; ≥ 1 (CGAL's default 5).
  double radius_ratio_bound = 5.0;
  /// How sharp a dihedral angle between neighbouring triangles may be, radians,
  /// in (0, π/2) (CGAL's default 0.52, about 30°).
  double beta_rad = 0.52;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

/// A 3-D Delaunay triangulation needs 4 points.
inline constexpr Eigen::Index kAdvancingFrontMinimumPoints = 4;

/// Vertices are the input points (unused ones dropped). When the points have
/// normals the winding is flipped, as a whole, to agree with most of them.
/// Throws core::InputError naming points.source for fewer than
/// kAdvancingFrontMinimumPoints or when no triangle is found.
[[nodiscard]] core::TriangleMesh reconstruct_advancing_front(const OrientedPoints& points,
                                                             const AdvancingFrontOptions& options);

}  // namespace palpate::reconstruct
