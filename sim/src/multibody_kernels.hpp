#pragma once
// The dynamics a controller needs, computed from a btMultiBody alone (Debian
// ships no InverseDynamics headers), private to sim/. Scratch space is sized
// once at construction, so no call allocates.
//
// Each function needs the multibody's current q in its caches: forward
// kinematics for poses and Jacobians, and refresh_articulated_inertia for
// the M⁻¹ products (without it the cache still holds the previous step's q).

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "bullet_multibody.hpp"

namespace palpate::sim {

class MultibodyKernels {
 public:
  explicit MultibodyKernels(const BulletMultibody& multibody);

  /// Forward kinematics of the body's current q (link world transforms).
  void update_kinematics(btMultiBody& body);
  /// Articulated-body inertias at the body's current q: one articulated-body
  /// pass with dt = 0, which changes no velocity.
  void refresh_articulated_inertia(btMultiBody& body);

  /// T_world_link of model link `link`.
  [[nodiscard]] Eigen::Isometry3d link_pose(const btMultiBody& body, int link) const;
  /// τ = −Σᵢ mᵢ J_com,iᵀ g: one Jacobian row per link, since the contact
  /// Jacobian is linear in its direction (gᵀJ in a single call).
  void gravity_torques(const btMultiBody& body, const Eigen::Vector3d& gravity_world,
                       Eigen::Ref<Eigen::VectorXd> tau) const;
  /// out = M⁻¹ f (Bullet's acceleration deltas: exactly M⁻¹ f, with no bias terms).
  void apply_inverse_mass(const btMultiBody& body, const Eigen::Ref<const Eigen::VectorXd>& f,
                          Eigen::Ref<Eigen::VectorXd> out) const;
  void inverse_mass_matrix(const btMultiBody& body, Eigen::Ref<Eigen::MatrixXd> M_inv) const;
  void point_jacobian(const btMultiBody& body, int link, const Eigen::Vector3d& p_world,
                      Eigen::Ref<Eigen::Matrix3Xd> J) const;

 private:
  int n_ = 0;
  std::vector<Eigen::Isometry3d> T_body_link_;
  // Bullet vectors are 6 + n long, base first.
  mutable std::vector<btScalar> generalized_in_;
  mutable std::vector<btScalar> generalized_out_;
  mutable btAlignedObjectArray<btScalar> scratch_r_;
  mutable btAlignedObjectArray<btVector3> scratch_v_;
  mutable btAlignedObjectArray<btMatrix3x3> scratch_m_;
  btAlignedObjectArray<btQuaternion> world_to_local_;
  btAlignedObjectArray<btVector3> local_origin_;
};

}  // namespace palpate::sim
