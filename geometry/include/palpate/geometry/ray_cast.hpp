#pragma once
// Where a ray first meets a triangle mesh (CGAL AABB tree with exact
// predicates, kept out of this header). Distances to a surface are
// SurfaceDistanceTree's (surface_distance.hpp): that tree uses plain double
// arithmetic, which is fast for distances but may let a ray slip through the
// shared edge of two triangles; this one never does.

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::geometry {

struct RayHit {
  /// The first point of the surface along the ray, m.
  Eigen::Vector3d point;
  /// Index into mesh.faces of the face holding it.
  int face = -1;
};

class RayCastTree {
 public:
  /// Builds the tree over the faces of `mesh` (copied); zero-area faces are
  /// left out. Throws std::invalid_argument when no face has area.
  explicit RayCastTree(const core::TriangleMesh& mesh);
  ~RayCastTree();
  RayCastTree(RayCastTree&&) noexcept;
  RayCastTree& operator=(RayCastTree&&) noexcept;
  RayCastTree(const RayCastTree&) = delete;
  RayCastTree& operator=(const RayCastTree&) = delete;

  /// The first hit of the ray from `origin` along `direction` (nonzero), or
  /// nothing. A ray running inside a face meets it at the end of the overlap
  /// nearest the origin.
  [[nodiscard]] std::optional<RayHit> first_hit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace palpate::geometry
