#include "multibody_kernels.hpp"

namespace palpate::sim {
namespace {

/// The world transform of Bullet link `bullet_link` (−1: the base).
btTransform body_world_transform(const btMultiBody& body, int bullet_link) {
  return bullet_link < 0 ? body.getBaseWorldTransform() : body.getLink(bullet_link).m_cachedWorldTransform;
}

}  // namespace

MultibodyKernels::MultibodyKernels(const BulletMultibody& multibody)
    : n_(multibody.body->getNumDofs()),
      generalized_in_(6 + n_, 0.0),
      generalized_out_(6 + n_, 0.0) {
  T_body_link_.reserve(multibody.T_link_body.size());
  for (const Eigen::Isometry3d& T_link_body : multibody.T_link_body) T_body_link_.push_back(T_link_body.inverse());
  // Size Bullet's scratch arrays once: later resizes to the same size keep
  // their storage.
  btMultiBody& body = *multibody.body;
  update_kinematics(body);
  refresh_articulated_inertia(body);
  body.calcAccelerationDeltasMultiDof(generalized_in_.data(), generalized_out_.data(), scratch_r_, scratch_v_);
  body.fillContactJacobianMultiDof(body.getNumLinks() - 1, btVector3(0, 0, 0), btVector3(0, 0, 1),
                                   generalized_out_.data(), scratch_r_, scratch_v_, scratch_m_);
}

void MultibodyKernels::update_kinematics(btMultiBody& body) { body.forwardKinematics(world_to_local_, local_origin_); }

void MultibodyKernels::refresh_articulated_inertia(btMultiBody& body) {
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r_, scratch_v_, scratch_m_,
                                                            /*isConstraintPass=*/false,
                                                            /*jointFeedbackInWorldSpace=*/false,
                                                            /*jointFeedbackInJointFrame=*/false);
}

Eigen::Isometry3d MultibodyKernels::link_pose(const btMultiBody& body, int link) const {
  return to_eigen(body_world_transform(body, link - 1)) * T_body_link_[link];
}

void MultibodyKernels::gravity_torques(const btMultiBody& body, const Eigen::Vector3d& gravity_world,
                                       Eigen::Ref<Eigen::VectorXd> tau) const {
  tau.setZero();
  const btVector3 g = to_bullet(gravity_world);
  for (int bullet_link = 0; bullet_link < body.getNumLinks(); ++bullet_link) {
    const btMultibodyLink& link = body.getLink(bullet_link);
    if (link.m_mass <= 0.0) continue;
    // The Bullet body frame's origin is the link's centre of mass.
    body.fillContactJacobianMultiDof(bullet_link, link.m_cachedWorldTransform.getOrigin(), g, generalized_out_.data(),
                                     scratch_r_, scratch_v_, scratch_m_);
    tau -= link.m_mass * Eigen::Map<const Eigen::VectorXd>(generalized_out_.data() + 6, n_);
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

void MultibodyKernels::point_jacobian(const btMultiBody& body, int link, const Eigen::Vector3d& p_world,
                                      Eigen::Ref<Eigen::Matrix3Xd> J) const {
  if (link == 0) {
    J.setZero();
    return;
  }
  const btVector3 point = to_bullet(p_world);
  static const btVector3 axes[3] = {btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)};
  for (int row = 0; row < 3; ++row) {
    body.fillContactJacobianMultiDof(link - 1, point, axes[row], generalized_out_.data(), scratch_r_, scratch_v_,
                                     scratch_m_);
    J.row(row) = Eigen::Map<const Eigen::RowVectorXd>(generalized_out_.data() + 6, n_);
  }
}

}  // namespace palpate::sim
