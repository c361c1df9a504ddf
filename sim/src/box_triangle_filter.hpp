#pragma once
// A cheaper front end for Bullet's box-versus-mesh-triangle narrowphase,
// private to sim/. Bullet runs GJK on every triangle whose AABB overlaps a
// box link's; on a finely triangulated mesh most of them are farther than
// the contact breaking threshold, where GJK reports nothing. This create
// function proves such separations first by the separating-axis test on the
// triangle's normal and the box's three face normals, and gives those
// triangles Bullet's empty algorithm; the others get Bullet's own algorithm.
// Contacts are therefore exactly Bullet's.

#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

namespace palpate::sim {

class BoxTriangleFilter final : public btCollisionAlgorithmCreateFunc {
 public:
  /// `bullet` creates the algorithm for the pairs that are not proved
  /// separated (BOX_SHAPE_PROXYTYPE first, TRIANGLE_SHAPE_PROXYTYPE second);
  /// it must outlive this filter.
  explicit BoxTriangleFilter(btCollisionAlgorithmCreateFunc& bullet) : bullet_(bullet) {}

  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* box,
                                                 const btCollisionObjectWrapper* triangle) override;

 private:
  btCollisionAlgorithmCreateFunc& bullet_;
};

}  // namespace palpate::sim
