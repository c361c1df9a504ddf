#pragma once
// Collision objects for the links of a multibody, private to sim/. Each link
// with shapes gets one btMultiBodyLinkCollider whose compound shape holds
// the link's primitives placed in the frame of the Bullet body that carries
// the link; its user index is the model link. A body that carries several
// links (bullet_multibody.hpp folds fixed links) keeps a collider per link,
// so that each link keeps its own contact manifolds and is sensed alone.
// Bullet moves one collider per body (its m_collider); the others follow it
// through sync_carried_colliders.

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <utility>
#include <vector>

#include "bullet_multibody.hpp"
#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

struct LinkColliders {
  /// The compounds and their children (a compound does not own its children).
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  /// The colliders Bullet does not move, each with the one of its body it follows.
  std::vector<std::pair<btMultiBodyLinkCollider*, const btMultiBodyLinkCollider*>> carried;
};

/// Places every carried collider where its body's collider is (after a
/// step, or after the body's colliders were placed).
void sync_carried_colliders(LinkColliders& colliders);

struct ColliderOptions {
  double margin_m = 1e-3;
  double friction_coefficient = 1.0;
  double contact_processing_threshold_m = 1e-4;
  /// The links' contact stiffness (N/m; 0: rigid) and damping (N·s/m).
  double stiffness_N_m = 0.0;
  double damping_N_s_m = 0.0;
};

/// Creates the colliders, attaches them to the multibody's links and places
/// them at the multibody's current pose. Adding them to a world is the caller's.
[[nodiscard]] LinkColliders build_colliders(const RobotModel& model, BulletMultibody& multibody,
                                            const ColliderOptions& options);

}  // namespace palpate::sim
