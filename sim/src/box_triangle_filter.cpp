#include "box_triangle_filter.hpp"

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btEmptyCollisionAlgorithm.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <algorithm>
#include <array>

namespace palpate::sim {
namespace {

/// The gap between the box's and the triangle's projections on the unit
/// `axis`, m (negative where they overlap): a lower bound of their distance.
btScalar gap_along(const btVector3& axis, const btVector3& centre, const btMatrix3x3& box_axes,
                   const btVector3& half_extents, const std::array<btVector3, 3>& vertices) {
  const btScalar box_radius = half_extents.x() * btFabs(box_axes.getColumn(0).dot(axis)) +
                              half_extents.y() * btFabs(box_axes.getColumn(1).dot(axis)) +
                              half_extents.z() * btFabs(box_axes.getColumn(2).dot(axis));
  const btScalar c = centre.dot(axis);
  const btScalar t0 = vertices[0].dot(axis), t1 = vertices[1].dot(axis), t2 = vertices[2].dot(axis);
  const btScalar t_min = std::min({t0, t1, t2}), t_max = std::max({t0, t1, t2});
  return std::max(t_min - (c + box_radius), (c - box_radius) - t_max);
}

}  // namespace

btCollisionAlgorithm* BoxTriangleFilter::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                                  const btCollisionObjectWrapper* box,
                                                                  const btCollisionObjectWrapper* triangle) {
  // Only the contact query (with the manifold of the pair) is filtered; the
  // threshold is where Bullet's manifold result drops a point. The shapes'
  // margins lie inside them (the box's corners are rounded by its margin,
  // mesh triangles have none), so the full box's distance is a lower bound.
  if (info.m_manifold != nullptr) {
    const auto& box_shape = *static_cast<const btBoxShape*>(box->getCollisionShape());
    const auto& triangle_shape = *static_cast<const btTriangleShape*>(triangle->getCollisionShape());
    const btTransform& T_world_box = box->getWorldTransform();
    const btTransform& T_world_triangle = triangle->getWorldTransform();
    const std::array<btVector3, 3> vertices = {T_world_triangle * triangle_shape.m_vertices1[0],
                                               T_world_triangle * triangle_shape.m_vertices1[1],
                                               T_world_triangle * triangle_shape.m_vertices1[2]};
    const btVector3 half_extents = box_shape.getHalfExtentsWithMargin();
    const btVector3& centre = T_world_box.getOrigin();
    const btMatrix3x3& axes = T_world_box.getBasis();
    // Rounding slack, so that only clear separations skip Bullet's test.
    const btScalar threshold = info.m_manifold->getContactBreakingThreshold() + btScalar(1e-7);
    const btVector3 normal = (vertices[1] - vertices[0]).cross(vertices[2] - vertices[0]);
    const btScalar normal_length = normal.length();
    bool separated = normal_length > SIMD_EPSILON &&
                     gap_along(normal / normal_length, centre, axes, half_extents, vertices) > threshold;
    for (int a = 0; a < 3 && !separated; ++a)
      separated = gap_along(axes.getColumn(a), centre, axes, half_extents, vertices) > threshold;
    if (separated) {
      void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(btEmptyAlgorithm));
      return new (memory) btEmptyAlgorithm(info);
    }
  }
  return bullet_.CreateCollisionAlgorithm(info, box, triangle);
}

}  // namespace palpate::sim
