#pragma once
// 3-D alpha wrapping (Portaneri et al. 2022, CGAL): shrink-wraps the points
// from outside with a Delaunay refinement, never entering cavities narrower
// than alpha and staying `offset` away from the points. The result is always
// watertight, manifold and self-intersection free, whatever the sampling: what
// sparse, uneven touch data needs. Normals are not used. Thin parts (a point
// band, a cup wall seen from one side) come out as a closed sheet of
// thickness about 2·offset.

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

struct AlphaWrapOptions {
  /// alpha = (diagonal of the points' bounding box) / relative_alpha, unless
  /// alpha_m is set; > 0. Alpha must exceed the gaps between samples, or the
  /// wrap falls through them; 1/30 of the diagonal is 5–15 mm on the
  /// experiment objects: the spacing of touches along a finger's sweep,
  /// while keeping concavities of about a finger's width.
  double relative_alpha = 30.0;
  /// offset = diagonal / relative_offset, unless offset_m is set; > 0. 1/600
  /// of the diagonal (0.3–0.8 mm) keeps the surface well within the 5 mm
  /// F-score tolerance and is CGAL's own example value.
  double relative_offset = 600.0;
  /// Absolute alpha, m; 0 (default) uses relative_alpha.
  double alpha_m = 0.0;
  /// Absolute offset, m; 0 (default) uses relative_offset.
  double offset_m = 0.0;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

/// At least this many points, and they must not all coincide (the bounding
/// box sets alpha and offset).
inline constexpr Eigen::Index kAlphaWrapMinimumPoints = 2;

/// Throws core::InputError naming points.source for fewer than
/// kAlphaWrapMinimumPoints or coincident points.
[[nodiscard]] core::TriangleMesh reconstruct_alpha_wrap(const OrientedPoints& points,
                                                        const AlphaWrapOptions& options);

}  // namespace palpate::reconstruct
