#pragma once
// Uniform, area-weighted random points on a triangle mesh: the common ground of
// coverage, Chamfer distance and F-score, which all integrate over area.

#include <Eigen/Core>
#include <cstdint>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::evaluate {

struct SurfaceSamples {
  /// N×3 points on the surface, metres, in the mesh's frame. Grouped by face in
  /// increasing face order, so neighbouring rows are near each other on meshes
  /// whose faces are stored coherently (nearest-neighbour queries then hit
  /// warm caches).
  Eigen::MatrixX3d points;
  /// N×3 unit normals of the faces the points lie on (outward, from the winding).
  Eigen::MatrixX3d normals;
  /// N indices into mesh.faces: the face each point was drawn on.
  Eigen::VectorXi faces;

  [[nodiscard]] Eigen::Index size() const { return points.rows(); }
};

/// Draws `count` points independently and uniformly over the area of `mesh`:
/// a face with probability area/total, then a uniform point on it. Zero-area
/// faces are never drawn. Deterministic for a given `seed` (std::mt19937_64).
/// Throws std::invalid_argument when count < 0 or the mesh has no area.
[[nodiscard]] SurfaceSamples sample_surface_uniformly(const core::TriangleMesh& mesh, Eigen::Index count,
                                                      std::uint64_t seed);

}  // namespace palpate::evaluate
