#include "multibody_kernels.hpp"

#include <stdexcept>

namespace palpate::sim {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

/// The world transform of Bullet link `bullet_link` (−1: the base).
btTransform body_world_transform(const btMultiBody& body, int bullet_link) {
  return bullet_link < 0 ? body.getBaseWorldTransform() : body.getLink(bullet_link).m_cachedWorldTransform;
}

}  // namespace

MultibodyKernels::MultibodyKernels(const BulletMultibody& multibody)
    : n_(multibody.body->getNumDofs()),
      generalized_in_(6 + n_, 0.0),
      generalized_out_(6 + n_, 0.0),
      composite_inertia_(multibody.body->getNumLinks()),
      motion_axis_(multibody.body->getNumLinks()),
      subtree_mass_(multibody.body->getNumLinks()),
      subtree_moment_(multibody.body->getNumLinks()),
      axis_world_(multibody.body->getNumLinks(), Eigen::Vector3d::Zero()),
      axis_point_world_(multibody.body->getNumLinks(), Eigen::Vector3d::Zero()),
      bullet_link_(multibody.bullet_link) {
  T_body_link_.reserve(multibody.T_link_body.size());
  for (const Eigen::Isometry3d& T_link_body : multibody.T_link_body) T_body_link_.push_back(T_link_body.inverse());
  btMultiBody& body = *multibody.body;
  for (int link = 0; link < body.getNumLinks(); ++link)
    // build_multibody folds the fixed joints into their parents' bodies.
    if (body.getLink(link).m_jointType != btMultibodyLink::eRevolute)
      throw std::logic_error("MultibodyKernels: only revolute joints are supported");
  // Size Bullet's scratch arrays once: later resizes to the same size keep
  // their storage.
  update_kinematics(body);
  refresh_articulated_inertia(body);
  body.calcAccelerationDeltasMultiDof(generalized_in_.data(), generalized_out_.data(), scratch_r_, scratch_v_);
}

void MultibodyKernels::update_kinematics(btMultiBody& body) {
  body.forwardKinematics(world_to_local_, local_origin_);
  for (int i = 0; i < body.getNumLinks(); ++i) {
    const btMultibodyLink& link = body.getLink(i);
    // The body frame's origin is the COM; m_dVector runs from the joint to it.
    const btMatrix3x3& R = link.m_cachedWorldTransform.getBasis();
    axis_world_[i] = to_eigen(R * link.getAxisTop(0));
    axis_point_world_[i] = to_eigen(link.m_cachedWorldTransform.getOrigin() - R * link.m_dVector);
  }
}

void MultibodyKernels::refresh_articulated_inertia(btMultiBody& body) {
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r_, scratch_v_, scratch_m_,
                                                            /*isConstraintPass=*/false,
                                                            /*jointFeedbackInWorldSpace=*/false,
                                                            /*jointFeedbackInJointFrame=*/false);
}

Eigen::Isometry3d MultibodyKernels::link_pose(const btMultiBody& body, int link) const {
  return to_eigen(body_world_transform(body, bullet_link_[link])) * T_body_link_[link];
}

void MultibodyKernels::gravity_torques(const btMultiBody& body, const Eigen::Vector3d& gravity_world,
                                       Eigen::Ref<Eigen::VectorXd> tau) const {
  tau.setZero();
  const int num_links = body.getNumLinks();
  for (int i = 0; i < num_links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    subtree_mass_[i] = link.m_mass;
    subtree_moment_[i] = link.m_mass * to_eigen(link.m_cachedWorldTransform.getOrigin());
  }
  // Bullet numbers parents before children: accumulate from the leaves.
  for (int i = num_links - 1; i >= 0; --i)
    if (const int parent = body.getLink(i).m_parent; parent >= 0) {
      subtree_mass_[parent] += subtree_mass_[i];
      subtree_moment_[parent] += subtree_moment_[i];
    }
  for (int i = 0; i < num_links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    tau[link.m_dofOffset] =
        -gravity_world.dot(axis_world_[i].cross(subtree_moment_[i] - subtree_mass_[i] * axis_point_world_[i]));
  }
}

void MultibodyKernels::apply_inverse_mass(const btMultiBody& body, const Eigen::Ref<const Eigen::VectorXd>& f,
                                          Eigen::Ref<Eigen::VectorXd> out) const {
  std::fill(generalized_in_.begin(), generalized_in_.begin() + 6, 0.0);
  Eigen::Map<Eigen::VectorXd>(generalized_in_.data() + 6, n_) = f;
  body.calcAccelerationDeltasMultiDof(generalized_in_.data(), generalized_out_.data(), scratch_r_, scratch_v_);
  out = Eigen::Map<const Eigen::VectorXd>(generalized_out_.data() + 6, n_);
}

void MultibodyKernels::inverse_mass_matrix(const btMultiBody& body, Eigen::Ref<Eigen::MatrixXd> M_inv) const {
  std::fill(generalized_in_.begin(), generalized_in_.end(), 0.0);
  for (int d = 0; d < n_; ++d) {
    generalized_in_[6 + d] = 1.0;
    body.calcAccelerationDeltasMultiDof(generalized_in_.data(), generalized_out_.data(), scratch_r_, scratch_v_);
    M_inv.col(d) = Eigen::Map<const Eigen::VectorXd>(generalized_out_.data() + 6, n_);
    generalized_in_[6 + d] = 0.0;
  }
}

void MultibodyKernels::mass_matrix(const btMultiBody& body, Eigen::Ref<Eigen::MatrixXd> M) const {
  const int num_links = body.getNumLinks();
  // Each link's spatial inertia about the world origin: with c its centre of
  // mass, [I_c + m [c]×[c]×ᵀ, m [c]×; m [c]×ᵀ, m 1].
  for (int i = 0; i < num_links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const Eigen::Isometry3d T_world_body = to_eigen(link.m_cachedWorldTransform);
    const Eigen::Matrix3d& R = T_world_body.linear();
    const Eigen::Vector3d c = T_world_body.translation();
    const Eigen::Matrix3d C = skew(c);
    const double m = link.m_mass;
    Matrix6d& I = composite_inertia_[i];
    I.topLeftCorner<3, 3>() = R * to_eigen(link.m_inertiaLocal).asDiagonal() * R.transpose() + m * C * C.transpose();
    I.topRightCorner<3, 3>() = m * C;
    I.bottomLeftCorner<3, 3>() = m * C.transpose();
    I.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
    // ω = a q̇, and the velocity of the body point at the origin is p × a q̇.
    motion_axis_[i] << axis_world_[i], axis_point_world_[i].cross(axis_world_[i]);
  }
  // Bullet numbers parents before children: accumulate from the leaves.
  for (int i = num_links - 1; i >= 0; --i)
    if (const int parent = body.getLink(i).m_parent; parent >= 0) composite_inertia_[parent] += composite_inertia_[i];
  M.setZero();  // non-ancestors do not couple
  for (int i = 0; i < num_links; ++i) {
    const btMultibodyLink& link = body.getLink(i);
    const Vector6d force = composite_inertia_[i] * motion_axis_[i];
    const int d = link.m_dofOffset;
    M(d, d) = motion_axis_[i].dot(force);
    for (int ancestor = link.m_parent; ancestor >= 0; ancestor = body.getLink(ancestor).m_parent) {
      M(body.getLink(ancestor).m_dofOffset, d) = motion_axis_[ancestor].dot(force);
    }
  }
  // Ancestors have smaller DOF offsets: the upper triangle is filled.
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();
}

void MultibodyKernels::point_jacobian(const btMultiBody& body, int link, const Eigen::Vector3d& p_world,
                                      Eigen::Ref<Eigen::Matrix3Xd> J) const {
  J.setZero();
  // A link carried by the fixed base (Bullet −1) moves with no joint.
  for (int i = bullet_link_[link]; i >= 0; i = body.getLink(i).m_parent) {
    J.col(body.getLink(i).m_dofOffset) = axis_world_[i].cross(p_world - axis_point_world_[i]);
  }
}

}  // namespace palpate::sim
