#include "bullet_colliders.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

namespace palpate::sim {
namespace {

std::unique_ptr<btCollisionShape> primitive(const Geometry& link_geometry, double margin_m) {
  struct Visitor {
    double margin_m;
    std::unique_ptr<btCollisionShape> operator()(const geometry::Box& box) const {
      // Boxes and cylinders keep their outer size when the margin changes.
      auto shape = std::make_unique<btBoxShape>(to_bullet(Eigen::Vector3d(0.5 * box.size_m)));
      shape->setMargin(margin_m);
      return shape;
    }
    std::unique_ptr<btCollisionShape> operator()(const geometry::Cylinder& cylinder) const {
      auto shape = std::make_unique<btCylinderShapeZ>(btVector3(cylinder.radius_m, cylinder.radius_m, 0.5 * cylinder.length_m));
      shape->setMargin(margin_m);
      return shape;
    }
    std::unique_ptr<btCollisionShape> operator()(const geometry::Sphere& sphere) const {
      // A sphere's margin is its radius.
      return std::make_unique<btSphereShape>(sphere.radius_m);
    }
    std::unique_ptr<btCollisionShape> operator()(const MeshGeometry& mesh) const {
      // Moving bodies collide as convex shapes: the mesh's hull.
      auto shape = std::make_unique<btConvexHullShape>();
      for (Eigen::Index v = 0; v < mesh.mesh.vertices.rows(); ++v)
        shape->addPoint(to_bullet(Eigen::Vector3d(mesh.mesh.vertices.row(v).transpose())), false);
      shape->recalcLocalAabb();
      shape->setMargin(margin_m);
      return shape;
    }
  };
  return std::visit(Visitor{margin_m}, link_geometry);
}

}  // namespace

LinkColliders build_colliders(const RobotModel& model, BulletMultibody& multibody, const ColliderOptions& options) {
  LinkColliders out;
  btMultiBody& body = *multibody.body;
  for (int link = 0; link < model.num_links(); ++link) {
    const LinkInfo& info = model.links[link];
    if (info.collisions.empty()) continue;
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false,
                                                      static_cast<int>(info.collisions.size()));
    const Eigen::Isometry3d T_body_link = multibody.T_link_body[link].inverse();
    for (const CollisionShape& shape : info.collisions) {
      out.shapes.push_back(primitive(shape.geometry, options.margin_m));
      compound->addChildShape(to_bullet(T_body_link * shape.T_link_shape), out.shapes.back().get());
    }
    const int bullet_link = multibody.bullet_link[link];
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&body, bullet_link);
    collider->setCollisionShape(compound.get());
    collider->setUserIndex(link);
    collider->setFriction(options.friction_coefficient);
    collider->setContactProcessingThreshold(options.contact_processing_threshold_m);
    if (options.stiffness_N_m > 0.0) collider->setContactStiffnessAndDamping(options.stiffness_N_m, options.damping_N_s_m);
    const btMultiBodyLinkCollider* moved =
        bullet_link < 0 ? body.getBaseCollider() : body.getLink(bullet_link).m_collider;
    if (moved != nullptr)
      out.carried.emplace_back(collider.get(), moved);
    else if (bullet_link < 0)
      body.setBaseCollider(collider.get());
    else
      body.getLink(bullet_link).m_collider = collider.get();
    out.shapes.push_back(std::move(compound));
    out.colliders.push_back(std::move(collider));
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  body.updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  sync_carried_colliders(out);
  return out;
}

void sync_carried_colliders(LinkColliders& colliders) {
  for (const auto& [collider, body_collider] : colliders.carried) {
    collider->setWorldTransform(body_collider->getWorldTransform());
    collider->setInterpolationWorldTransform(body_collider->getInterpolationWorldTransform());
  }
}

}  // namespace palpate::sim
