#pragma once
// Exact point-to-surface distance: the distance from a point to the closest
// point of a triangle mesh (CGAL AABB tree, kept out of this header).

#include <Eigen/Core>
#include <memory>

#include "palpate/core/triangle_mesh.hpp"

namespace palpate::geometry {

struct ClosestSurfacePoints {
  /// M distances from each query to the surface, metres, ≥ 0.
  Eigen::VectorXd distances;
  /// M indices into mesh.faces: the face holding the closest point.
  Eigen::VectorXi faces;
};

/// The closest point of the surface to one query.
struct SurfacePoint {
  /// The closest point, the mesh's frame, m.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// Index into mesh.faces of the face holding it.
  int face = -1;
};

class SurfaceDistanceTree {
 public:
  /// Builds the tree over the faces of `mesh` (vertices in metres; copied).
  /// Zero-area faces are left out: they add no surface. Throws
  /// std::invalid_argument when no face has area.
  explicit SurfaceDistanceTree(const core::TriangleMesh& mesh);
  ~SurfaceDistanceTree();
  SurfaceDistanceTree(SurfaceDistanceTree&&) noexcept;
  SurfaceDistanceTree& operator=(SurfaceDistanceTree&&) noexcept;
  SurfaceDistanceTree(const SurfaceDistanceTree&) = delete;
  SurfaceDistanceTree& operator=(const SurfaceDistanceTree&) = delete;

  /// For each row of `points` (M×3, metres, the mesh's frame, finite) the
  /// exact distance to the closest point on any triangle. The points are queried in
  /// Morton order, each search seeded with the previous one's triangle, so
  /// the caller's order does not matter.
  [[nodiscard]] Eigen::VectorXd distances(const Eigen::MatrixX3d& points) const;

  /// Same, with the face each closest point lies on.
  [[nodiscard]] ClosestSurfacePoints closest(const Eigen::MatrixX3d& points) const;

  /// The closest point to `point` (finite, the mesh's frame, m). `hint_face`
  /// (a face index a previous answer returned, or −1 for none) seeds the
  /// search: a face near the answer makes it fast, any face leaves it exact.
  /// Allocates nothing, so a control loop may call it.
  [[nodiscard]] SurfacePoint closest_point(const Eigen::Vector3d& point, int hint_face = -1) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace palpate::geometry
