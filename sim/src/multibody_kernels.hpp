#pragma once
// The dynamics a controller needs, computed from a btMultiBody alone (Debian
// ships no InverseDynamics headers), private to sim/. Every Bullet link is a
// revolute one (build_multibody folds the fixed joints; the constructor
// checks). Scratch space is sized once at construction, so no call
// allocates.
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
  /// τ = −Σᵢ mᵢ J_com,iᵀ g, from each joint's subtree mass and first mass
  /// moment: τ_j = −gᵀ(a_j × (Σᵢ mᵢ cᵢ − m_sub p_j)), O(n) (Bullet's
  /// contact Jacobian, one call per link, took 8 µs for 23 DOF).
  void gravity_torques(const btMultiBody& body, const Eigen::Vector3d& gravity_world,
                       Eigen::Ref<Eigen::VectorXd> tau) const;
  /// out = M⁻¹ f (Bullet's acceleration deltas: exactly M⁻¹ f, with no bias terms).
  void apply_inverse_mass(const btMultiBody& body, const Eigen::Ref<const Eigen::VectorXd>& f,
                          Eigen::Ref<Eigen::VectorXd> out) const;
  void inverse_mass_matrix(const btMultiBody& body, Eigen::Ref<Eigen::MatrixXd> M_inv) const;
  /// The joint-space mass matrix M (n × n, kg·m² for revolute joints) at the
  /// link transforms of the last forward kinematics, by the composite-rigid-
  /// body algorithm in the world frame: O(n · depth) 6-vector products, where
  /// n M⁻¹ products and an inversion cost about 30 µs for 23 DOF.
  void mass_matrix(const btMultiBody& body, Eigen::Ref<Eigen::MatrixXd> M) const;
  /// The 3 × n Jacobian of the world point p_world fixed to model link `link`:
  /// column j is a_j × (p − p_j) for the revolute joints j on the link's path
  /// to the root (axis a_j through p_j), zero elsewhere.
  void point_jacobian(const btMultiBody& body, int link, const Eigen::Vector3d& p_world,
                      Eigen::Ref<Eigen::Matrix3Xd> J) const;

 private:
  int n_ = 0;
  // Per model link: its frame in the body that carries it, and that body's Bullet link.
  std::vector<Eigen::Isometry3d> T_body_link_;
  // Bullet vectors are 6 + n long, base first.
  mutable std::vector<btScalar> generalized_in_;
  mutable std::vector<btScalar> generalized_out_;
  mutable btAlignedObjectArray<btScalar> scratch_r_;
  mutable btAlignedObjectArray<btVector3> scratch_v_;
  mutable btAlignedObjectArray<btMatrix3x3> scratch_m_;
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  using Vector6d = Eigen::Matrix<double, 6, 1>;
  // Per Bullet link: composite spatial inertia and joint motion axis, world
  // frame about the world origin, (angular; linear).
  mutable std::vector<Matrix6d, Eigen::aligned_allocator<Matrix6d>> composite_inertia_;
  mutable std::vector<Vector6d, Eigen::aligned_allocator<Vector6d>> motion_axis_;
  // Per Bullet link: subtree mass (kg) and first mass moment Σ m c (kg·m, world).
  mutable std::vector<double> subtree_mass_;
  mutable std::vector<Eigen::Vector3d> subtree_moment_;

  // Per Bullet link, at the last update_kinematics: the joint axis a and a
  // point p on it, world frame.
  // Cached because a controller tick asks for some 30 point Jacobians.
  std::vector<Eigen::Vector3d> axis_world_;
  std::vector<Eigen::Vector3d> axis_point_world_;
  std::vector<int> bullet_link_;
  btAlignedObjectArray<btQuaternion> world_to_local_;
  btAlignedObjectArray<btVector3> local_origin_;
};

}  // namespace palpate::sim
