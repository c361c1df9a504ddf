#include "bullet_multibody.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>

namespace palpate::sim {
namespace {

/// The Bullet body frame of a link in its URDF frame: at the centre of mass,
/// along the principal axes of inertia (identity rotation when the tensor is
/// already diagonal, so simple links keep their axes); the link frame itself
/// for a massless link.
struct BodyFrame {
  Eigen::Isometry3d T_link_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();
};

BodyFrame body_frame(const LinkInertia& inertia) {
  BodyFrame frame;
  if (inertia.mass_kg <= 0.0) return frame;
  frame.T_link_body.translation() = inertia.com_link_m;
  const Eigen::Matrix3d& I = inertia.inertia_link_kg_m2;
  if (I.isDiagonal(0.0)) {
    frame.principal_inertia = I.diagonal();
    return frame;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I);
  Eigen::Matrix3d R = solver.eigenvectors();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  frame.T_link_body.linear() = R;
  frame.principal_inertia = solver.eigenvalues();
  return frame;
}

}  // namespace

Eigen::VectorXd clamped_zero_posture(const RobotModel& model) {
  Eigen::VectorXd q(model.num_dofs());
  for (int d = 0; d < model.num_dofs(); ++d) {
    const JointInfo& joint = model.dof_joint(d);
    q[d] = std::clamp(0.0, joint.lower_rad, joint.upper_rad);
  }
  return q;
}

BulletMultibody build_multibody(const RobotModel& model, const Eigen::Isometry3d& T_world_base,
                                const Eigen::VectorXd& q0) {
  const int num_links = model.num_links();
  std::vector<BodyFrame> frames;
  frames.reserve(num_links);
  for (const LinkInfo& link : model.links) frames.push_back(body_frame(link.inertia));

  BulletMultibody out;
  out.T_link_body.reserve(num_links);
  for (const BodyFrame& frame : frames) out.T_link_body.push_back(frame.T_link_body);

  const LinkInfo& root = model.links[0];
  out.body = std::make_unique<btMultiBody>(num_links - 1, root.inertia.mass_kg, to_bullet(frames[0].principal_inertia),
                                           /*fixedBase=*/true, /*canSleep=*/false);
  btMultiBody& mb = *out.body;
  mb.setBaseWorldTransform(to_bullet(T_world_base * frames[0].T_link_body));

  for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
    const JointInfo& joint = model.joints[j];
    const int child = joint.child_link;
    const int parent = joint.parent_link;
    const Eigen::Isometry3d& T_parentlink_parentbody = frames[parent].T_link_body;
    const Eigen::Isometry3d& T_childlink_childbody = frames[child].T_link_body;
    // Parent body → child body at q = 0; Bullet wants its inverse rotation.
    const Eigen::Isometry3d T_parentbody_childbody =
        T_parentlink_parentbody.inverse() * joint.T_parent_child_zero * T_childlink_childbody;
    const Eigen::Quaterniond rot_parent_to_child(T_parentbody_childbody.linear().transpose());
    // The pivot is the child link's origin (on the joint axis).
    const Eigen::Vector3d parent_com_to_pivot =
        (T_parentlink_parentbody.inverse() * joint.T_parent_child_zero).translation();
    const Eigen::Vector3d pivot_to_child_com =
        T_childlink_childbody.linear().transpose() * T_childlink_childbody.translation();
    const double mass = model.links[child].inertia.mass_kg;
    const btVector3 inertia = to_bullet(frames[child].principal_inertia);
    if (joint.type == JointType::revolute) {
      const Eigen::Vector3d axis_body = T_childlink_childbody.linear().transpose() * joint.axis;
      mb.setupRevolute(child - 1, mass, inertia, parent - 1, to_bullet(rot_parent_to_child), to_bullet(axis_body),
                       to_bullet(parent_com_to_pivot), to_bullet(pivot_to_child_com),
                       /*disableParentCollision=*/true);
    } else {
      mb.setupFixed(child - 1, mass, inertia, parent - 1, to_bullet(rot_parent_to_child),
                    to_bullet(parent_com_to_pivot), to_bullet(pivot_to_child_com));
    }
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setHasSelfCollision(false);
  mb.setUseGyroTerm(true);

  out.dof_bullet_link.resize(model.num_dofs());
  for (int d = 0; d < model.num_dofs(); ++d) {
    const int bullet_link = model.dof_joint(d).child_link - 1;
    out.dof_bullet_link[d] = bullet_link;
    // Bullet assigns DOF offsets in link order, as the model numbers q.
    if (mb.getLink(bullet_link).m_dofOffset != d) throw std::logic_error("Bullet DOF order differs from the model's");
    mb.setJointPos(bullet_link, q0[d]);
    mb.setJointVel(bullet_link, 0.0);
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  mb.forwardKinematics(world_to_local, local_origin);
  return out;
}

}  // namespace palpate::sim
