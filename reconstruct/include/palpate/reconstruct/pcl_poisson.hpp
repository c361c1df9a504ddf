#pragma once
// PCL's Poisson surface reconstruction (pcl::Poisson: Kazhdan's PoissonRecon
// on an adaptive octree, marching cubes of the indicator function) with the
// defaults of PCL's own pcl_poisson_reconstruction tool. It is the peer that
// bench/reconstruct_bench.cpp runs beside palpate's Poisson on the same points.

#include "palpate/core/triangle_mesh.hpp"
#include "palpate/reconstruct/preprocessing.hpp"

namespace palpate::reconstruct {

struct PclPoissonOptions {
  /// Maximum depth of the octree: the finest cell is the bounding cube / 2^depth; in [1, 12].
  int depth = 8;
  /// Depths from which the solver and the iso-surface extraction work block by
  /// block (less memory, more time); each in [1, depth].
  int solver_divide = 8;
  int iso_divide = 8;
  /// Weight of interpolating the points against the smoothness of the indicator; ≥ 0.
  double point_weight = 4.0;

  /// Throws core::OptionError naming the bad field ("Struct::field").
  void validate() const;
};

/// Requires points.has_normals() and at least 4 points. Throws
/// core::InputError naming points.source when PCL finds no surface.
[[nodiscard]] core::TriangleMesh reconstruct_pcl_poisson(const OrientedPoints& points,
                                                         const PclPoissonOptions& options);

}  // namespace palpate::reconstruct
