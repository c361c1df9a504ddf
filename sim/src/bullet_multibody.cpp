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

/// Which model link's body carries each link: itself for the root and the
/// revolute links, its parent's carrier for a fixed link; and the link's
/// frame in its carrier's frame.
struct Carriers {
  std::vector<int> carrier;
  std::vector<Eigen::Isometry3d> T_carrier_link;
};

Carriers find_carriers(const RobotModel& model) {
  Carriers out;
  out.carrier.assign(model.num_links(), 0);
  out.T_carrier_link.assign(model.num_links(), Eigen::Isometry3d::Identity());
  // Parents come before their children (RobotModel's invariant).
  for (const JointInfo& joint : model.joints) {
    const int child = joint.child_link;
    if (joint.type == JointType::revolute) {
      out.carrier[child] = child;
      continue;
    }
    out.carrier[child] = out.carrier[joint.parent_link];
    out.T_carrier_link[child] = out.T_carrier_link[joint.parent_link] * joint.T_parent_child_zero;
  }
  return out;
}

/// The mass properties of each carrier with its folded links, in the
/// carrier's link frame (zero for links that carry nothing but themselves
/// and are massless, and for folded links).
std::vector<LinkInertia> carried_inertias(const RobotModel& model, const Carriers& carriers) {
  std::vector<LinkInertia> out(model.num_links());
  std::vector<Eigen::Vector3d> moment(model.num_links(), Eigen::Vector3d::Zero());
  for (int link = 0; link < model.num_links(); ++link) {
    const LinkInertia& own = model.links[link].inertia;
    const int c = carriers.carrier[link];
    out[c].mass_kg += own.mass_kg;
    moment[c] += own.mass_kg * (carriers.T_carrier_link[link] * own.com_link_m);
  }
  for (int c = 0; c < model.num_links(); ++c)
    if (out[c].mass_kg > 0.0) out[c].com_link_m = moment[c] / out[c].mass_kg;
  // Each part's inertia turned into the carrier's axes and moved to the
  // common centre of mass (parallel axes).
  for (int link = 0; link < model.num_links(); ++link) {
    const LinkInertia& own = model.links[link].inertia;
    if (own.mass_kg <= 0.0) continue;
    const int c = carriers.carrier[link];
    const Eigen::Matrix3d& R = carriers.T_carrier_link[link].linear();
    const Eigen::Vector3d d = carriers.T_carrier_link[link] * own.com_link_m - out[c].com_link_m;
    out[c].inertia_link_kg_m2 += R * own.inertia_link_kg_m2 * R.transpose() +
                                 own.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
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
  const Carriers carriers = find_carriers(model);
  const std::vector<LinkInertia> inertias = carried_inertias(model, carriers);
  // Per carrier: its body frame in its link frame, and its Bullet link.
  std::vector<BodyFrame> frames(num_links);
  std::vector<int> bullet_index(num_links, -1);
  int num_bodies = 0;
  for (int link = 0; link < num_links; ++link) {
    if (carriers.carrier[link] != link) continue;
    frames[link] = body_frame(inertias[link]);
    if (link > 0) bullet_index[link] = num_bodies++;
  }

  BulletMultibody out;
  out.bullet_link.reserve(num_links);
  out.T_link_body.reserve(num_links);
  for (int link = 0; link < num_links; ++link) {
    const int c = carriers.carrier[link];
    out.bullet_link.push_back(bullet_index[c]);
    out.T_link_body.push_back(carriers.T_carrier_link[link].inverse() * frames[c].T_link_body);
  }

  out.body = std::make_unique<btMultiBody>(num_bodies, inertias[0].mass_kg, to_bullet(frames[0].principal_inertia),
                                           /*fixedBase=*/true, /*canSleep=*/false);
  btMultiBody& mb = *out.body;
  mb.setBaseWorldTransform(to_bullet(T_world_base * frames[0].T_link_body));

  for (const JointInfo& joint : model.joints) {
    if (joint.type != JointType::revolute) continue;
    const int child = joint.child_link;
    const int parent = carriers.carrier[joint.parent_link];
    // The joint's frame at q = 0 in the parent carrier's link frame.
    const Eigen::Isometry3d T_parent_joint = carriers.T_carrier_link[joint.parent_link] * joint.T_parent_child_zero;
    const Eigen::Isometry3d& T_parentlink_parentbody = frames[parent].T_link_body;
    const Eigen::Isometry3d& T_childlink_childbody = frames[child].T_link_body;
    // Parent body → child body at q = 0; Bullet wants its inverse rotation.
    const Eigen::Isometry3d T_parentbody_childbody =
        T_parentlink_parentbody.inverse() * T_parent_joint * T_childlink_childbody;
    const Eigen::Quaterniond rot_parent_to_child(T_parentbody_childbody.linear().transpose());
    // The pivot is the child link's origin (on the joint axis).
    const Eigen::Vector3d parent_com_to_pivot = (T_parentlink_parentbody.inverse() * T_parent_joint).translation();
    const Eigen::Vector3d pivot_to_child_com =
        T_childlink_childbody.linear().transpose() * T_childlink_childbody.translation();
    const Eigen::Vector3d axis_body = T_childlink_childbody.linear().transpose() * joint.axis;
    mb.setupRevolute(bullet_index[child], inertias[child].mass_kg, to_bullet(frames[child].principal_inertia),
                     bullet_index[parent], to_bullet(rot_parent_to_child), to_bullet(axis_body),
                     to_bullet(parent_com_to_pivot), to_bullet(pivot_to_child_com),
                     /*disableParentCollision=*/true);
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setHasSelfCollision(false);
  mb.setUseGyroTerm(true);

  out.dof_bullet_link.resize(model.num_dofs());
  for (int d = 0; d < model.num_dofs(); ++d) {
    const int bullet_link = out.bullet_link[model.dof_joint(d).child_link];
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
